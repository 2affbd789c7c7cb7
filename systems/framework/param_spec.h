#pragma once
// ParamSpec: one parameter of a registered thing (an observer, an experiment, a robot, a
// benchmark scenario): its name, unit, default, allowed range and one line of documentation.
// Registries list their entries' parameters from it (CLI help, `braver blocks`, the docs), and
// every range check goes through Check(), so that every configuration error in every layer reads
//   "<owner>: parameter '<name>' = <value> <unit> is out of range <range>: <doc>".
#include <limits>
#include <string>
#include <vector>

namespace braver {

struct ParamSpec {
  std::string name{};  // e.g. "cutoff_hz"
  std::string unit{};  // SI unit, e.g. "Hz"; "" for a pure number
  double default_value = 0.0;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  std::string doc{};   // one line
  bool min_exclusive = false;  // true: value > min (e.g. a cut-off must be > 0)

  // "(0, inf) Hz", "[1, 99]".
  std::string Range() const;
  // InputError in the one format above unless `value` is finite and inside the range.
  void Check(double value, const std::string& owner) const;
  // Parses `text` as a number ("10", "0.1", "1e2") and checks it; an InputError naming `owner`
  // and this parameter when it is not a number or out of range.
  double Parse(const std::string& text, const std::string& owner) const;
  // "cutoff_hz (Hz, default 10, range (0, inf)): cut-off of the observer's first-order filter".
  std::string Describe() const;
};

// Each parameter of `params` described on its own line, indented by `indent`.
std::string DescribeParams(const std::vector<ParamSpec>& params, const std::string& indent = "  ");

}  // namespace braver
