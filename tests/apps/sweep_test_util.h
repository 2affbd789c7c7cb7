#pragma once
// Helpers of the sweep tests: the braver executable next to the test binaries, running it as a
// process, reading results.csv, and the 8-point sweep of short walks the tests share.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sweeps/child_process.h"

namespace braver::sweep_test {

// build/tests/<test> -> build/apps/braver.
inline std::string Braver() {
  return (std::filesystem::read_symlink("/proc/self/exe").parent_path().parent_path() / "apps" / "braver").string();
}

inline ChildProcess::Captured RunBraver(std::vector<std::string> args) {
  args.insert(args.begin(), Braver());
  return ChildProcess::Capture(args);
}

inline std::string Fresh(const std::string& name) {
  const std::string d = (std::filesystem::path(testing::TempDir()) / name).lexically_normal().string();
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline std::string ReadFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// 2 speeds x 2 foot-placement gains (a config key) x 2 lateral pushes (a templated flag):
// 8 walks of 1 s.
inline std::string EightPointSweep(const std::string& dir) {
  const std::string path = dir + "/eight.yaml";
  std::ofstream(path) << "scenario: walk\n"
                         "flags:\n  --duration: 1\n  --disturbance: \"force:y:step:amp={amp}:start=0.5\"\n"
                         "axes:\n  - {flag: --speed, values: [0, 0.1]}\n"
                         "  - {config: foot_placement.k_v, values: [0.1, 0.14]}\n"
                         "  - {name: amp, values: [3, 6]}\n";
  return path;
}

// results.csv as rows of column -> cell (cells without quotes, as the sweep writes them here).
using Row = std::map<std::string, std::string>;
inline std::vector<Row> ReadResults(const std::string& dir) {
  std::ifstream f(dir + "/results.csv");
  std::vector<std::string> header;
  std::vector<Row> rows;
  for (std::string line; std::getline(f, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    if (line.back() == ',') cells.push_back("");
    if (header.empty()) {
      header = cells;
      continue;
    }
    Row r;
    for (size_t i = 0; i < header.size() && i < cells.size(); ++i) r[header[i]] = cells[i];
    rows.push_back(r);
  }
  return rows;
}

// Every column but the wall times (which differ from run to run).
inline void ExpectSameResults(const std::vector<Row>& a, const std::vector<Row>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    for (const auto& [k, v] : a[i]) {
      if (k == "wall_time_s" || k == "realtime_factor" || k == "point_wall_s") continue;
      ASSERT_TRUE(b[i].count(k)) << k;
      EXPECT_EQ(v, b[i].at(k)) << "point " << i << ", column " << k;
    }
  }
}

}  // namespace braver::sweep_test
