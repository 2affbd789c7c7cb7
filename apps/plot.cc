#include "apps/plot.h"

#include <cstdlib>
#include <iostream>
#include "systems/framework/data_path.h"

namespace braver {

static std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

bool Plot(const std::string& log_csv, const std::string& png, const std::vector<std::string>& panels,
          const std::string& title) {
  std::string cmd = "/usr/bin/python3 " + Quote(DataPath("scripts/plot_log.py")) + " " +
                    Quote(log_csv) + " " + Quote(png);
  for (const auto& p : panels) cmd += " " + Quote(p);
  cmd += " --title " + Quote(title);
  if (std::system(cmd.c_str()) != 0) {
    std::cerr << "braver: could not draw " << png << " (needs /usr/bin/python3 with matplotlib: ./scripts/setup)\n";
    return false;
  }
  return true;
}

}  // namespace braver
