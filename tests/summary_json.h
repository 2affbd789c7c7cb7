#pragma once
// summary.json (ToJson(WalkSummary), one field per line) without its two wall-clock lines,
// wall_time_s and realtime_factor: what must be byte-identical between two runs of one command.
#include <sstream>
#include <string>

namespace braver::test {

inline std::string WithoutWallClock(const std::string& json) {
  std::istringstream in(json);
  std::string out;
  for (std::string line; std::getline(in, line);)
    if (line.find("\"wall_time_s\"") == std::string::npos && line.find("\"realtime_factor\"") == std::string::npos) out += line + "\n";
  return out;
}

}  // namespace braver::test
