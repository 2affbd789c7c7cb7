#include "apps/builtin_commands.h"

#include <iostream>

#include "apps/compare_engines.h"
#include "apps/compare_logs_command.h"
#include "apps/drop_scenario.h"
#include "apps/graph_command.h"
#include "apps/load_experiments.h"
#include "apps/model_command.h"
#include "apps/observers_scenario.h"
#include "apps/push_map_command.h"
#include "apps/reproduce_command.h"
#include "apps/rt_check_command.h"
#include "apps/run_command.h"
#include "apps/sweep_command.h"
#include "apps/view_command.h"
#include "apps/walk_scenario.h"
#include "diagrams/block_library.h"

namespace braver {
namespace {

int BlocksCommand(const std::vector<std::string>&) {
  const BlockRegistry library = MakeBlockLibrary();
  for (const auto& [type, entry] : library.entries()) std::cout << type << "\n    " << entry.first << "\n";
  return 0;
}

int ScriptOnly(const std::vector<std::string>&) {
  std::cerr << "braver: 'test', 'bench' and 'fuzz' are run by the ./braver script at the repository root\n";
  return 2;
}

}  // namespace

void RegisterBuiltinCommands(CommandRegistry& r) {
  r.Add({"demo", "run the main demo and say where its log and plots went", WalkDemo});
  r.Add({.path = "run", .summary = "run a scenario: braver run SCENARIO --out DIR [options] (braver run --help lists them)", .child_kind = "scenario"});
  r.Add({"run filter-demo", "sine -> noise -> low-pass (eq. 4) -> moving average (eq. 18): DIR/log.csv, DIR/filters.png",
         [](const std::vector<std::string>& args) { return RunFilterDemo(args, "out/filter-demo"); }});
  r.Add({.path = "run walk",
         .summary = "BRAVER walking under the whole-body controller: DIR/log.csv, DIR/summary.json (exit 3 if it fell, 5 if the physics diverged)",
         .run = WalkScenario,
         .sweepable = true});
  r.Add({.path = "run drop",
         .summary = "BRAVER on a vertical gantry dropped 2 cm onto the ground, joint PD stance hold: DIR/log.csv, DIR/summary.json",
         .run = DropScenario,
         .sweepable = true});
  r.Add({.path = "run observers",
         .summary = "the paper's observer comparison (Table I): repeated noisy walks, MSE and Var per observer: DIR/table.csv, DIR/table.md",
         .run = ObserversScenario,
         .sweepable = true});
  r.Add({"run drag", "the paper's Sec. V-A: dragging a 7 kg cart, compensation off / GM / proposed: DIR/table.md, DIR/<variant>/log.csv",
         DragScenario});
  r.Add({"run box", "the paper's Sec. V-B: a 2 kg box on the torso for 10 s, compensation off / GM / proposed: DIR/table.md, DIR/<variant>/log.csv",
         BoxScenario});
  r.Add({"run compare-engines", "the same walk on Simbody and on MuJoCo side by side: DIR/table.md, DIR/compare.png, DIR/simbody|mujoco/",
         CompareEnginesScenario});
  r.Add({"graph", "draw a diagram: braver graph NAME|SPEC.yaml -o FILE.svg|.png|.dot", GraphCommand});
  r.Add({"view", "the replay page of run folders: braver view DIR... [-o FILE.html] (3D robot, timeline, plots)", ViewCommand});
  r.Add({"blocks", "list the block types a diagram spec can use", BlocksCommand});
  r.Add({"model", "print the robot model at one state as JSON: braver model --random SEED|--state FILE --json", ModelCommand});
  r.Add({"sweep", "run many points as processes: braver sweep FILE.yaml --out DIR [--jobs N] [--backend local|parallel|slurm]; braver sweep push-map",
         SweepCommand});
  r.Add({"sweep push-map", "the push-recovery map: impulse x gait phase x direction walks, their envelope and plot (braver sweep push-map --help)",
         PushMapCommand});
  r.Add({"reproduce", "the paper reproduced: every experiment, then DIR/report.html and report.md (braver reproduce --help)", ReproduceCommand});
  r.Add({"reproduce-part", "one part of reproduce (run by its pool)", ReproducePartCommand});
  r.Add({"rt-check", "the machine's real-time floor: an empty 500 Hz loop paced like run walk --realtime: braver rt-check [--seconds 60] [--rt-priority N] [--work-us W]",
         RtCheckCommand});
  r.Add({"compare-logs", "two logs column by column: braver compare-logs A.csv B.csv [--tol 1e-9] (exit 1 if they differ)", CompareLogsCommand});
  r.Add({"test", "build and run the whole test suite (ctest); --sanitize: under ASan and UBSan", ScriptOnly});
  r.Add({"bench", "run the benchmarks: braver bench [NAME] [Google Benchmark flags]", ScriptOnly});
  r.Add({"fuzz", "fuzz the parsers with libFuzzer: braver fuzz [TARGET...] [--seconds N] [--runs N] [--ci]", ScriptOnly});
}

}  // namespace braver
