#pragma once
// One subcommand of `braver`: its name, one line of help, and its entry point taking the
// arguments after the name. Each returns the process exit status (see app.h).
#include <string>
#include <vector>

namespace braver {

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const std::vector<std::string>& args);
};

}  // namespace braver
