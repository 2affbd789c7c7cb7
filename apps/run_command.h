#pragma once
// `braver run filter-demo`; the other scenarios of `braver run` are in their own files and all
// are listed in builtin_commands.cc.
#include <string>
#include <vector>

namespace braver {
// The filter demo: DIR/log.csv and DIR/filters.png. Used by `run filter-demo` and `demo`.
int RunFilterDemo(const std::vector<std::string>& args, const std::string& default_out);
}
