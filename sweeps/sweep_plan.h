#pragma once
// SweepPlan: the points of a sweep, in order, and what they share: the `braver run` scenario,
// the names of the axes (the columns results.csv starts with) and, when some axis is a
// controller-config key, the config file the per-point config files start from ("" = the
// shipped defaults).
#include <string>
#include <vector>

#include "sweeps/sweep_point.h"

namespace braver {

struct SweepPlan {
  std::string scenario;                 // walk, drop, observers
  std::vector<std::string> axis_names;  // in the order of the sweep file
  std::string base_config;              // path or ""
  // Summary fields results.md shows after each point's status (the sweep file's `table:`);
  // empty: none. With a table every point is shown (otherwise the first 50).
  std::vector<std::string> table_columns;
  std::vector<SweepPoint> points;
};

}  // namespace braver
