#include "apps/compare_logs_command.h"

#include <cmath>
#include <iostream>

#include "apps/cli.h"
#include "apps/log_diff.h"
#include "apps/log_table.h"
#include "systems/framework/input_error.h"

namespace braver {

int CompareLogsCommand(const std::vector<std::string>& args) {
  CLI::App app("Two logs (log.csv) compared column by column: the columns whose largest difference relative to "
               "max(|a|, |b|, 1) exceeds --tol, with where it occurs; columns or rows in only one log. Exit 0 if "
               "equal, 1 if not.", "compare-logs");
  std::string a, b;
  double tol = 1e-9;
  app.add_option("first", a, "the first log.csv")->required();
  app.add_option("second", b, "the second log.csv")->required();
  app.add_option("--tol", tol, "relative tolerance (default 1e-9)");
  if (int rc = Parse(app, args); rc >= 0) return rc;
  if (!(tol >= 0.0) || !std::isfinite(tol)) throw InputError("--tol must be a finite number >= 0, got " + std::to_string(tol));
  const LogDiff diff(LogTable::Read(a), LogTable::Read(b));
  std::cout << diff.Report(tol);
  return diff.Equal(tol) ? 0 : 1;
}

}  // namespace braver
