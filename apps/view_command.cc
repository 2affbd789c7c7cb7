#include "apps/view_command.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "apps/cli.h"
#include "apps/output_folder.h"
#include "apps/replay_page.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

namespace fs = std::filesystem;

// The run folders a command-line folder stands for: itself when it holds log.csv, else its
// sub-folders that hold one (sorted by name), else itself (AddRun then names the missing log).
std::vector<std::string> RunFolders(const std::string& dir) {
  if (fs::is_regular_file(fs::path(dir) / "log.csv") || !fs::is_directory(dir)) return {dir};
  std::vector<std::string> subs;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory() && fs::is_regular_file(e.path() / "log.csv")) subs.push_back(e.path().string());
  std::sort(subs.begin(), subs.end());
  return subs.empty() ? std::vector<std::string>{dir} : subs;
}

}  // namespace

int ViewCommand(const std::vector<std::string>& args) {
  CLI::App app("The replay page of run folders: the 3D robot from its URDF, the timeline and the plots of the log, "
               "the summary; one self-contained HTML file that opens from file://. Several folders (or a folder whose "
               "sub-folders hold runs, as run drag writes) give one page comparing them.", "view");
  std::vector<std::string> dirs;
  std::string out, urdf;
  app.add_option("dirs", dirs, "run folders (each with log.csv, and summary.json when there is one)")->required();
  app.add_option("-o,--out", out, "the page to write (default: DIR/replay.html, or the folders' parent's replay.html)");
  app.add_option("--urdf", urdf, "the robot model the runs used (default: plants/models/braver.urdf)");
  if (int rc = Parse(app, args); rc >= 0) return rc;
  std::vector<std::string> runs;
  for (const auto& d : dirs) {
    const auto f = RunFolders(d);
    runs.insert(runs.end(), f.begin(), f.end());
  }
  ReplayPage page;
  for (const auto& r : runs) page.AddRun(r, ReplayPage::RunName(r), urdf);
  if (out.empty()) {
    const fs::path first = fs::path(runs.front()).lexically_normal();
    const fs::path base = runs.size() == 1 ? first : (first.has_filename() ? first : first.parent_path()).parent_path();
    out = (base / "replay.html").string();
  }
  CheckWritableFile(out);
  page.Write(out);
  std::cout << "wrote " << out << " (" << runs.size() << (runs.size() == 1 ? " run" : " runs") << "; open it in a browser)\n";
  return 0;
}

}  // namespace braver
