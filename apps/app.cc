#include "apps/app.h"

#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "apps/command_registry.h"
#include "apps/version.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

void PrintHelp(std::ostream& o) {
  o << "braver: the disturbance estimator and whole-body controller of the BRAVER biped paper, in simulation\n\n"
       "usage: ./braver COMMAND [options]   (./braver COMMAND --help for its options)\n\ncommands:\n";
  for (const CommandEntry* c : Commands().Children("")) {
    o << "  " << c->path << std::string(std::max<size_t>(1, 16 - std::min<size_t>(16, c->path.size())), ' ') << c->summary << "\n";
  }
  o << "\n  --version       print the version, the commit and the data folder\n";
  o << "\nexit status: 0 done, 1 internal error, 2 bad arguments or input, 3 the robot fell, 5 the simulation diverged\n";
}

}  // namespace

int RunApp(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    PrintHelp(std::cerr);
    return 2;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    PrintHelp(std::cout);
    return 0;
  }
  if (args[0] == "--version" || args[0] == "version") {
    try {
      std::cout << VersionText();
    } catch (const InputError& e) {
      std::cerr << "braver: " << e.what() << "\n";
      return 2;
    }
    return 0;
  }
  std::size_t used = 0;
  if (!Commands().Match(args, &used)) {
    std::cerr << "braver: unknown command '" << args[0] << "'; valid commands: " << Commands().ChildNames("") << "\n";
    return 2;
  }
  try {
    return Commands().Call(args);
  } catch (const InputError& e) {
    std::cerr << "braver " << args[0] << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "braver " << args[0] << ": internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace braver
