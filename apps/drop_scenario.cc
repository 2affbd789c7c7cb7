#include "apps/drop_scenario.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "apps/cli.h"
#include "apps/output_folder.h"
#include "apps/plot.h"
#include "apps/replay_page.h"
#include "diagrams/plant_diagram.h"
#include "systems/framework/input_error.h"
#include "systems/framework/simulator.h"

namespace braver {

int DropScenario(const std::vector<std::string>& args) {
  CLI::App app("BRAVER on a vertical gantry (free in z; orientation and x, y held) dropped from a little above "
               "standing onto the ground, the legs held in the nominal stance (abad 0, hip -0.7, knee 1.3 rad) by a "
               "joint PD on the encoder readings. Writes DIR/log.csv and DIR/summary.json (the sum of the true "
               "contact forces over the last 0.5 s against m g).",
               "run drop");
  std::string out = "out/drop";
  DropOptions o;
  double kp = o.hold.kp[0], kd = o.hold.kd[0];
  bool plot = false;
  app.add_option("--out", out, "output folder")->capture_default_str();
  app.add_option("--duration", o.duration_s, "simulated time, s")->capture_default_str()->check(CLI::Range(0.01, 3600.0));
  app.add_option("--urdf", o.urdf_path, "robot model (default: plants/models/braver.urdf)");
  app.add_option("--clearance", o.clearance_m, "initial height of the lowest foot above the ground, m")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--kp", kp, "PD stiffness, N m/rad (every joint)")->capture_default_str()->check(CLI::Range(0.0, 1e4));
  app.add_option("--kd", kd, "PD damping, N m s/rad (every joint)")->capture_default_str()->check(CLI::Range(0.0, 1e3));
  app.add_flag("--plot", plot, "also write DIR/drop.png");
  bool validate = false;
  app.add_flag("--validate", validate, "check every flag and value and exit 0 without running");
  AddEngineOption(app, &o.engine);
  if (int rc = Parse(app, args); rc >= 0) return rc;
  if (validate) return 0;
  o.hold.kp.setConstant(kp);
  o.hold.kd.setConstant(kd);
  PrepareOutputFolder(out);

  PlantDiagramOptions po = DropPlantOptions(o);
  PlantDiagram d = BuildPlantDiagram(po);
  Simulator sim(*d.diagram);
  const BraverPlant& plant = *d.plant;
  // The robot fell: the torso origin below 30 % of its initial height (the legs gave way), or a
  // state that is not finite.
  const double min_height = 0.3 * po.plant.initial_torso_height;
  sim.AddStopCondition("fell", [&plant, min_height](const DiagramContext& c) -> std::optional<std::string> {
    const RobotState& s = c.Get(plant.state());
    if (!s.q.allFinite() || !s.v.allFinite()) return std::string("the state is not finite");
    if (s.q[2] < min_height) {
      char buf[120];
      std::snprintf(buf, sizeof buf, "torso origin at %.3f m, below %.3f m", s.q[2], min_height);
      return std::string(buf);
    }
    return std::nullopt;
  });
  const auto start = std::chrono::steady_clock::now();
  const SimResult r = sim.AdvanceTo(o.duration_s);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const Context& log_ctx = sim.context().Of(*d.log);
  const double g = po.plant.gravity ? po.plant.gravity_magnitude : 0.0;
  DropSummary s = SummarizeDrop(*d.log, log_ctx, plant.initial_state().mass, g);
  s.engine = PlantEngineName(po.plant.engine);
  s.wall_time_s = wall;
  s.realtime_factor = wall > 0 ? r.time / wall : 0.0;
  s.fell = r.stopped;
  s.reason = r.reason;
  const std::string log = out + "/log.csv";
  d.log->WriteCsv(log_ctx, log);
  CheckWritableFile(out + "/summary.json");
  std::ofstream(out + "/summary.json") << ToJson(s);
  char line[256];
  std::snprintf(line, sizeof line,
                "drop: sum of contact forces %.3f N vs m g %.3f N (relative error %.2e), final torso height %.4f m, %s",
                s.contact_force_sum_n.z(), s.weight_n, s.relative_error, s.final_torso_height_m,
                s.settled ? "settled" : "NOT settled");
  std::cout << "replay: " << ReplayPage::WriteForRun(out, o.urdf_path) << " (open it in a browser)\n";
  std::cout << line << "\nwrote " << log << " and " << out << "/summary.json\n";
  if (plot && Plot(log, out + "/drop.png", {"base_z", "grf_left_z,grf_right_z", "imu_fz"}, "drop"))
    std::cout << "wrote " << out << "/drop.png\n";
  if (r.stopped) {
    std::cerr << "braver run drop: stopped at t = " << r.time << " s: " << r.reason << "\n";
    return 3;
  }
  return 0;
}

}  // namespace braver
