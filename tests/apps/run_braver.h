#pragma once
// RunBraver (tests/apps): the command-line program called in process with `args` (no "braver").
#include <string>
#include <vector>

#include "apps/app.h"

namespace braver::app_testing {

inline int RunBraver(std::vector<std::string> args) {
  args.insert(args.begin(), "braver");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return RunApp(static_cast<int>(argv.size()), argv.data());
}

}  // namespace braver::app_testing
