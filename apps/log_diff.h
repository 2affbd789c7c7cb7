#pragma once
// LogDiff: two logs (LogTable, the log.csv format) compared column by column, for checking that
// a change left results unchanged (issue 18: equal to 1e-9 in every column) or saying which
// columns moved and by how much. Columns are matched by name; a column in only one log, a
// different unit or a different row count is a structural difference (never "equal").
// Per common column: the largest |a - b| over the rows, the row and time (first column of log
// a) where it occurs, and the largest |a - b| / max(|a|, |b|, 1) (relative to the size of the
// values, absolute below 1). NaN equals NaN; NaN against a number, or infinities that differ,
// count as an infinite difference.
#include <limits>
#include <string>
#include <vector>

#include "apps/log_table.h"

namespace braver {

class LogDiff {
 public:
  struct Column {
    std::string name;
    double max_abs = 0.0;  // largest |a - b|, in the column's unit
    double max_rel = 0.0;  // largest |a - b| / max(|a|, |b|, 1)
    long row = -1;         // where max_abs is reached (-1: never differs)
    double time = 0.0;     // the first column of log a at that row (s)
  };

  LogDiff(const LogTable& a, const LogTable& b);

  // Every common column in a's order, differing or not.
  const std::vector<Column>& columns() const { return columns_; }
  // Structural differences, one sentence each (columns only in one log, units, row counts).
  const std::vector<std::string>& structure() const { return structure_; }
  // True if there are no structural differences and every column's max_rel is <= tolerance.
  bool Equal(double tolerance) const;
  // A Markdown table of the columns whose max_rel exceeds `tolerance` (largest first) and the
  // structural differences; "equal to <tolerance> in all N columns" when there are none.
  std::string Report(double tolerance) const;

 private:
  std::vector<Column> columns_;
  std::vector<std::string> structure_;
};

}  // namespace braver
