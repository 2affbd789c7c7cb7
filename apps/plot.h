#pragma once
// Plot: draws panels of log columns into a PNG with scripts/plot_log.py (Debian's matplotlib for
// /usr/bin/python3). Returns false and prints why when plotting is not possible; a missing
// plot never fails a run.
#include <string>
#include <vector>

namespace braver {
bool Plot(const std::string& log_csv, const std::string& png, const std::vector<std::string>& panels,
          const std::string& title);
}
