#include "apps/version.h"

#include "braver_version_info.h"
#include "systems/framework/data_path.h"

namespace braver {

std::string VersionText() {
  return std::string("braver ") + BRAVER_VERSION + "\ncommit: " + BRAVER_COMMIT + "\ndata: " + DataDir() + "\n";
}

}  // namespace braver
