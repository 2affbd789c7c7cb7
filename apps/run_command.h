#pragma once
// `braver run SCENARIO ...`: runs one simulation scenario and writes its outputs to --out.
#include <string>
#include <vector>

namespace braver {
int RunCommand(const std::vector<std::string>& args);
// The filter demo: DIR/log.csv and DIR/filters.png. Used by `run filter-demo` and `demo`.
int RunFilterDemo(const std::vector<std::string>& args, const std::string& default_out);
}
