#pragma once
// SweepPoint: one run of a sweep. `args` are the arguments of `braver` for the run without the
// two the sweep adds per point (`--config <run dir>/config.yaml` when `config` is not empty, and
// `--out <run dir>`), e.g. {"run", "walk", "--duration", "1", "--speed", "0.1"}. `config` holds
// controller-config keys (dotted, e.g. foot_placement.k_v) and their values for this point.
//
// key: the point's exact arguments, the identity the manifest resumes by (args and config
// joined with separators that cannot occur in a shell word given on a command line);
// id: 16 hex digits of the 64-bit FNV-1a hash of the key, the name of its run folder.
#include <string>
#include <utility>
#include <vector>

namespace braver {

struct SweepPoint {
  int index = 0;                                                 // 0-based position in the sweep
  std::vector<std::pair<std::string, std::string>> axis_values;  // axis name -> value (text)
  std::vector<std::string> args;
  std::vector<std::pair<std::string, std::string>> config;       // dotted key -> value (YAML scalar)
  std::string key;
  std::string id;

  // Sets key and id from args and config.
  void Seal();
  // "speed=0.1, amp=20" (for messages).
  std::string Label() const;
};

// The shortest decimal text of x that has at most 12 significant digits ("0.1", "3.3", "20").
std::string AxisNumber(double x);

}  // namespace braver
