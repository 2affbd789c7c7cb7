#pragma once
// `braver compare-logs A.csv B.csv [--tol T]`: two log.csv files compared column by column
// (LogDiff). Prints the columns that differ by more than T relative (default 1e-9: "results
// unchanged", issue 18) with their largest difference and where, and the structural differences.
// Exit 0 if equal to T, 1 if they differ, 2 for a missing or malformed file or a bad --tol.
#include <string>
#include <vector>

namespace braver {

int CompareLogsCommand(const std::vector<std::string>& args);

}  // namespace braver
