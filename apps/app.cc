#include "apps/app.h"

#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "apps/command.h"
#include "apps/compare_logs_command.h"
#include "apps/graph_command.h"
#include "apps/model_command.h"
#include "apps/reproduce_command.h"
#include "apps/rt_check_command.h"
#include "apps/run_command.h"
#include "apps/sweep_command.h"
#include "apps/version.h"
#include "apps/view_command.h"
#include "apps/walk_scenario.h"
#include "diagrams/block_library.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

int DemoCommand(const std::vector<std::string>& args) { return WalkDemo(args); }

int BlocksCommand(const std::vector<std::string>&) {
  const BlockRegistry library = MakeBlockLibrary();
  for (const auto& [type, entry] : library.entries()) std::cout << type << "\n    " << entry.first << "\n";
  return 0;
}

int ScriptOnly(const std::vector<std::string>&) {
  std::cerr << "braver: 'test', 'bench' and 'fuzz' are run by the ./braver script at the repository root\n";
  return 2;
}

const std::vector<Command>& Commands() {
  static const std::vector<Command> c = {
      {"demo", "run the main demo and say where its log and plots went", DemoCommand},
      {"run", "run a scenario: braver run SCENARIO --out DIR [options] (braver run --help lists them)", RunCommand},
      {"graph", "draw a diagram: braver graph NAME|SPEC.yaml -o FILE.svg|.png|.dot", GraphCommand},
      {"view", "the replay page of run folders: braver view DIR... [-o FILE.html] (3D robot, timeline, plots)", ViewCommand},
      {"blocks", "list the block types a diagram spec can use", BlocksCommand},
      {"model", "print the robot model at one state as JSON: braver model --random SEED|--state FILE --json", ModelCommand},
      {"sweep", "run many points as processes: braver sweep FILE.yaml --out DIR [--jobs N] [--backend local|parallel|slurm]; braver sweep push-map", SweepCommand},
      {"reproduce", "the paper reproduced: every experiment, then DIR/report.html and report.md (braver reproduce --help)", ReproduceCommand},
      {"reproduce-part", "one part of reproduce (run by its pool)", ReproducePartCommand},
      {"rt-check", "the machine's real-time floor: an empty 500 Hz loop paced like run walk --realtime: braver rt-check [--seconds 60] [--rt-priority N] [--work-us W]", RtCheckCommand},
      {"compare-logs", "two logs column by column: braver compare-logs A.csv B.csv [--tol 1e-9] (exit 1 if they differ)", CompareLogsCommand},
      {"test", "build and run the whole test suite (ctest); --sanitize: under ASan and UBSan", ScriptOnly},
      {"bench", "run the benchmarks: braver bench [NAME] [Google Benchmark flags]", ScriptOnly},
      {"fuzz", "fuzz the parsers with libFuzzer: braver fuzz [TARGET...] [--seconds N] [--runs N] [--ci]", ScriptOnly},
  };
  return c;
}

std::string CommandNames() {
  std::string s;
  for (const auto& c : Commands()) s += (s.empty() ? "" : ", ") + std::string(c.name);
  return s;
}

void PrintHelp(std::ostream& o) {
  o << "braver: the disturbance estimator and whole-body controller of the BRAVER biped paper, in simulation\n\n"
       "usage: ./braver COMMAND [options]   (./braver COMMAND --help for its options)\n\ncommands:\n";
  for (const auto& c : Commands()) o << "  " << c.name << std::string(std::max<size_t>(1, 16 - std::min<size_t>(16, std::string(c.name).size())), ' ') << c.summary << "\n";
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
  for (const auto& c : Commands()) {
    if (args[0] != c.name) continue;
    try {
      return c.run(std::vector<std::string>(args.begin() + 1, args.end()));
    } catch (const InputError& e) {
      std::cerr << "braver " << c.name << ": " << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "braver " << c.name << ": internal error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "braver: unknown command '" << args[0] << "'; valid commands: " << CommandNames() << "\n";
  return 2;
}

}  // namespace braver
