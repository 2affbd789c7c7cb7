#pragma once
// ResultsWriter: the sweep's tables, one row per point in sweep order.
//   <dir>/results.csv: point (index), id, one column per axis, status (ok | fell | failed |
//     pending), exit_status, then every field of the runs' summary.json (the union over the
//     points, in first-seen order; "" where a run has none; a field named like an axis, e.g. the
//     `engine` of an --engine axis, is headed `summary.<field>`), point_wall_s (s, the process's wall
//     time as the sweep measured it), run_dir (relative to <dir>), error (failed points: how it
//     ended and the tail of its stderr, lines joined by " | ").
//   <dir>/results.md: the counts and a table of the first 50 points.
// Cells holding a comma, a quote or a line break are quoted as RFC 4180 says.
#include <optional>
#include <string>
#include <vector>

#include "sweeps/point_outcome.h"
#include "sweeps/sweep_plan.h"

namespace braver {

class ResultsWriter {
 public:
  // outcomes[i] belongs to plan.points[i] (nullopt: not run). Throws std::runtime_error.
  static void Write(const std::string& dir, const SweepPlan& plan, const std::vector<std::optional<PointOutcome>>& outcomes);
  static std::string CsvCell(const std::string& s);
};

}  // namespace braver
