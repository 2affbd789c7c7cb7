#include "apps/walk_scenario.h"

#include <fstream>
#include <iostream>

#include "apps/cli.h"
#include "apps/output_folder.h"
#include "apps/plot.h"
#include "diagrams/controller_config_file.h"
#include "diagrams/walk_run.h"
#include "plants/disturbance_spec.h"
#include "systems/framework/input_error.h"

namespace braver {

int WalkScenario(const std::vector<std::string>& args) {
  CLI::App app("The closed loop of the paper's Fig. 2: BRAVER walking at a commanded speed under the "
               "whole-body controller (true state, no disturbance compensation yet).", "run walk");
  WalkOptions o;
  std::string out = "out/walk", urdf, config;
  std::vector<std::string> disturbances, loads;
  unsigned long seed = 1;
  bool plot = false;
  app.add_option("--speed", o.speed, "commanded forward speed, m/s")->capture_default_str()->check(CLI::Range(-1.0, 1.5));
  app.add_option("--lateral-speed", o.lateral_speed, "commanded lateral speed, m/s")->capture_default_str()->check(CLI::Range(-0.5, 0.5));
  app.add_option("--duration", o.duration_s, "simulated time, s")->capture_default_str()->check(CLI::Range(0.01, 3600.0));
  app.add_option("--out", out, "output folder")->capture_default_str();
  app.add_option("--disturbance", disturbances, std::string("disturbance, repeatable: ") + DisturbanceSpec::Grammar());
  app.add_option("--load", loads, std::string("prop, repeatable: ") + LoadGrammar());
  app.add_option("--qp-solver", o.qp_solver, "torque QP backend: dense | ipopt")->capture_default_str()->check(CLI::IsMember({"dense", "ipopt"}));
  app.add_option("--urdf", urdf, "robot model (default: plants/models/braver.urdf)");
  app.add_option("--seed", seed, "seed of every random source (sensor noise)")->capture_default_str();
  app.add_flag("--plot", plot, "also write PNG plots");
  app.add_option("--config", config, "controller configuration YAML over the shipped defaults (diagrams/config/controller.yaml)");
  if (int rc = Parse(app, args); rc >= 0) return rc;
  o.disturbances = DisturbanceSpec::ParseAll(disturbances);
  for (const auto& l : loads) ApplyLoadSpec(l, &o.plant);
  if (!urdf.empty()) o.plant.urdf_path = urdf;
  if (!config.empty()) LoadControllerConfig(config, &o.controller);
  PrepareOutputFolder(out);
  WalkResult r = RunWalk(o);
  const std::string log = out + "/log.csv";
  r.loop.log->WriteCsv(r.log_context(), log);
  std::ofstream(out + "/summary.json") << ToJson(r.summary);
  std::cout << "wrote " << log << " and " << out << "/summary.json"
            << (r.summary.fell ? " (the robot fell: " + r.summary.reason + ")" : "") << "\n";
  if (plot) {
    Plot(log, out + "/walk.png", {"base_vx,base_vy", "roll,pitch,yaw", "base_z", "grf_left_z,grf_right_z"}, "walk");
    std::cout << "wrote " << out << "/walk.png\n";
  }
  return r.summary.fell ? 3 : 0;
}

}  // namespace braver
