#include "apps/plot.h"

#include <iostream>

#include "sweeps/child_process.h"
#include "systems/framework/data_path.h"

namespace braver {

bool Plot(const std::string& log_csv, const std::string& png, const std::vector<std::string>& panels,
          const std::string& title) {
  std::vector<std::string> argv = {"/usr/bin/python3", DataPath("scripts/plot_log.py"), log_csv, png};
  argv.insert(argv.end(), panels.begin(), panels.end());
  argv.insert(argv.end(), {"--title", title});
  const ChildProcess::Captured r = ChildProcess::Capture(argv);
  if (r.exit_status != 0) {
    std::cerr << r.output << "braver: could not draw " << png << " (needs /usr/bin/python3 with matplotlib: ./scripts/setup)\n";
    return false;
  }
  return true;
}

}  // namespace braver
