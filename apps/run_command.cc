#include "apps/run_command.h"

#include <chrono>
#include <iostream>

#include "apps/cli.h"
#include "apps/compare_engines.h"
#include "apps/drop_scenario.h"
#include "apps/load_experiments.h"
#include "apps/observers_scenario.h"
#include "apps/output_folder.h"
#include "apps/plot.h"
#include "apps/walk_scenario.h"
#include "diagrams/filter_demo.h"
#include "systems/framework/input_error.h"
#include "systems/framework/simulator.h"

namespace braver {
namespace {

struct Scenario {
  const char* name;
  const char* summary;
  int (*run)(const std::vector<std::string>& args);
};

int FilterDemoScenario(const std::vector<std::string>& args) { return RunFilterDemo(args, "out/filter-demo"); }

const std::vector<Scenario>& Scenarios() {
  static const std::vector<Scenario> s = {
      {"filter-demo", "sine -> noise -> low-pass (eq. 4) -> moving average (eq. 18): DIR/log.csv, DIR/filters.png",
       FilterDemoScenario},
      {"walk", "BRAVER walking under the whole-body controller: DIR/log.csv, DIR/summary.json (exit 3 if it fell, 5 if the physics diverged)",
       WalkScenario},
      {"drop", "BRAVER on a vertical gantry dropped 2 cm onto the ground, joint PD stance hold: DIR/log.csv, DIR/summary.json",
       DropScenario},
      {"observers", "the paper's observer comparison (Table I): repeated noisy walks, MSE and Var per observer: DIR/table.csv, DIR/table.md",
       ObserversScenario},
      {"drag", "the paper's Sec. V-A: dragging a 7 kg cart, compensation off / GM / proposed: DIR/table.md, DIR/<variant>/log.csv",
       DragScenario},
      {"box", "the paper's Sec. V-B: a 2 kg box on the torso for 10 s, compensation off / GM / proposed: DIR/table.md, DIR/<variant>/log.csv",
       BoxScenario},
      {"compare-engines", "the same walk on Simbody and on MuJoCo side by side: DIR/table.md, DIR/compare.png, DIR/simbody|mujoco/",
       CompareEnginesScenario},
  };
  return s;
}

std::string ScenarioNames() {
  std::string n;
  for (const auto& s : Scenarios()) n += (n.empty() ? "" : ", ") + std::string(s.name);
  return n;
}

}  // namespace

int RunFilterDemo(const std::vector<std::string>& args, const std::string& default_out) {
  CLI::App app("The filter demo: a 0.5 Hz sine with seeded Gaussian noise through the paper's low-pass "
               "(eq. 4) and moving-average (eq. 18) filters, logged at 500 Hz.", "run filter-demo");
  std::string out = default_out;
  FilterDemoOptions o;
  app.add_option("--out", out, "output folder")->capture_default_str();
  app.add_option("--seed", o.seed, "noise seed (same seed, same log)")->capture_default_str();
  app.add_option("--duration", o.duration_s, "simulated time, s")->capture_default_str()->check(CLI::Range(0.01, 3600.0));
  app.add_option("--cutoff", o.cutoff_hz, "low-pass cut-off, Hz")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--window", o.window, "moving-average window, samples at 500 Hz")->capture_default_str()->check(CLI::Range(1, 100000));
  if (int rc = Parse(app, args); rc >= 0) return rc;
  PrepareOutputFolder(out);
  FilterDemo demo = BuildFilterDemo(o);
  Simulator sim(*demo.diagram);
  sim.AdvanceTo(o.duration_s);
  const std::string log = out + "/log.csv";
  demo.log->WriteCsv(sim.context().Of(*demo.log), log);
  std::cout << "wrote " << log << " (" << demo.log->num_rows(sim.context().Of(*demo.log)) << " rows, seed "
            << o.seed << ")\n";
  if (Plot(log, out + "/filters.png", {"noisy,clean", "clean,lowpass,moving_average"}, "filter demo"))
    std::cout << "wrote " << out << "/filters.png\n";
  return 0;
}

int RunCommand(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << "usage: braver run SCENARIO [options]   (braver run SCENARIO --help for its options)\n\nscenarios:\n";
    for (const auto& s : Scenarios()) std::cout << "  " << s.name << "\n      " << s.summary << "\n";
    return args.empty() ? 2 : 0;
  }
  for (const auto& s : Scenarios()) {
    if (args[0] == s.name) return s.run(std::vector<std::string>(args.begin() + 1, args.end()));
  }
  throw InputError("unknown scenario '" + args[0] + "'; valid scenarios: " + ScenarioNames());
}

}  // namespace braver
