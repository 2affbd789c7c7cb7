#include "systems/framework/data_path.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "systems/framework/input_error.h"

#ifndef BRAVER_SOURCE_DIR
#error "BRAVER_SOURCE_DIR must be defined for data_path.cc (systems/framework/CMakeLists.txt)"
#endif

namespace braver {
namespace {

namespace fs = std::filesystem;

std::string InstalledDataDir() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return {};
  buf[n] = '\0';
  std::error_code ec;
  const fs::path share = fs::path(buf).parent_path().parent_path() / "share" / "braver";
  if (fs::is_regular_file(share / "plants" / "models" / "braver.urdf", ec)) return share.string();
  return {};
}

std::string FindDataDir() {
  if (const char* env = std::getenv("BRAVER_DATA_DIR"); env != nullptr && *env != '\0') {
    std::error_code ec;
    if (!fs::is_directory(env, ec)) {
      throw InputError(std::string("BRAVER_DATA_DIR='") + env +
                       "' is not a folder: point it at the braver data folder (the one holding "
                       "plants/models/braver.urdf) or unset it");
    }
    std::string d = env;
    while (d.size() > 1 && d.back() == '/') d.pop_back();
    return d;
  }
  if (std::string installed = InstalledDataDir(); !installed.empty()) return installed;
  return BRAVER_SOURCE_DIR;
}

}  // namespace

// Looked up at each call (a getenv, a readlink and a stat): callers read data files at start-up
// only, and a test or a long-lived process may change BRAVER_DATA_DIR.
std::string DataDir() { return FindDataDir(); }

std::string DataPath(const std::string& relative) { return DataDir() + "/" + relative; }

}  // namespace braver
