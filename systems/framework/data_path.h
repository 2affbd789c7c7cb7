#pragma once
// DataPath: where the project's data files (the URDF, the controller config, the diagram specs,
// the plotting script) are found at run time, so that a built tree, an installed copy and a
// copied binary all find them without a source-tree path compiled into every file.
//
// DataDir() is, in order of precedence:
//   1. $BRAVER_DATA_DIR, when set and non-empty (an error if it is not a folder);
//   2. <folder of the running executable>/../share/braver, when it holds plants/models/braver.urdf
//      (the layout `cmake --install` writes);
//   3. the source tree the binary was built from (a build tree run in place).
// The layout below DataDir() mirrors the source tree: plants/models/braver.urdf,
// diagrams/config/controller.yaml, diagrams/specs/*.yaml, scripts/plot_log.py.
#include <string>

namespace braver {

// The data folder, without a trailing slash.
std::string DataDir();

// DataDir() + "/" + relative (relative uses '/' and has no leading slash).
std::string DataPath(const std::string& relative);

}  // namespace braver
