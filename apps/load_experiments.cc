#include "apps/load_experiments.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "apps/cli.h"
#include "apps/output_folder.h"
#include "apps/replay_page.h"
#include "diagrams/compensation_comparison.h"
#include "diagrams/walk_run.h"
#include "diagrams/walk_summary.h"
#include "plants/disturbance_spec.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

int LoadExperiment(const std::vector<std::string>& args, const std::string& name, const std::string& title,
                   const std::string& default_load, double default_speed, double default_duration) {
  CLI::App app(title, "run " + name);
  CompensationComparisonOptions o;
  o.walk.speed = default_speed;
  o.walk.duration_s = default_duration;
  std::string out = "out/" + name;
  std::vector<std::string> loads = {default_load};
  app.add_option("--out", out, "output folder")->capture_default_str();
  app.add_option("--load", loads, std::string("the load, repeatable: ") + LoadGrammar())->capture_default_str();
  app.add_option("--speed", o.walk.speed, "commanded forward speed, m/s")->capture_default_str()->check(CLI::Range(kMinWalkSpeed, kMaxWalkSpeed));
  app.add_option("--duration", o.walk.duration_s, "simulated time of each variant, s")->capture_default_str()->check(CLI::Range(1.0, 600.0));
  app.add_option("--gm-cutoff", o.gm_cutoff_hz, "cut-off of the GM observer, Hz")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--from", o.t0_s, "statistics after this time, s")->capture_default_str()->check(CLI::NonNegativeNumber);
  AddEngineOption(app, &o.walk.plant.engine);
  if (int rc = Parse(app, args); rc >= 0) return rc;
  for (const auto& l : loads) ApplyLoadSpec(l, &o.walk.plant);
  if (!(o.t0_s < o.walk.duration_s)) throw InputError("--from must be before the end of the run (--duration)");
  PrepareOutputFolder(out);
  const auto variants = CompareCompensation(o, [&](const std::string& v, const WalkResult& r) {
    const std::string dir = out + "/" + v;
    PrepareOutputFolder(dir);
    r.loop.log->WriteCsv(r.log_context(), dir + "/log.csv");
    std::ofstream(dir + "/summary.json") << ToJson(r.summary);
    ReplayPage::WriteForRun(dir, o.walk.plant.urdf_path);
  });
  ReplayPage compare;
  for (const auto& v : variants) compare.AddRun(out + "/" + v.name, v.name, o.walk.plant.urdf_path);
  compare.Write(out + "/replay.html");
  std::cout << "replay: " << out << "/replay.html (the variants side by side; each variant's own in its folder)\n";
  std::ostringstream md;
  md << title << "\nLoad";
  for (const auto& l : loads) md << " " << l;
  md << ", " << o.walk.speed << " m/s for " << o.walk.duration_s << " s, statistics after " << o.t0_s << " s.\n\n";
  md << "| compensation | fell | pitch RMS (deg) | roll RMS (deg) | true f_ext mean x, y, z (N) | estimate RMSE f x, y, z (N) | true tau_ext mean x, y, z (N m) | estimate RMSE tau x, y, z (N m) |\n";
  md << "|---|---|---|---|---|---|---|---|\n";
  char line[512];
  bool fell = false;
  for (const auto& v : variants) {
    const auto& m = v.wrench_true_mean;
    const auto& e = v.estimate_rmse;
    std::snprintf(line, sizeof line,
                  "| %s | %s | %.3f | %.3f | %.2f, %.2f, %.2f | %.2f, %.2f, %.2f | %.3f, %.3f, %.3f | %.3f, %.3f, %.3f |\n",
                  v.name.c_str(), v.fell ? "yes" : "no", v.pitch_rms_deg, v.roll_rms_deg, m[0], m[1], m[2], e[0], e[1], e[2], m[3],
                  m[4], m[5], e[3], e[4], e[5]);
    md << line;
    fell = fell || v.fell;
  }
  md << "\n(off: the estimate columns are the proposed estimator's, logged but not fed back.)\n";
  std::ofstream(out + "/table.md") << md.str();
  std::cout << md.str() << "\nwrote " << out << "/table.md and " << out << "/{off,gm...,proposed,lowlag}/log.csv\n";
  return fell ? 3 : 0;
}

}  // namespace

int DragScenario(const std::vector<std::string>& args) {
  return LoadExperiment(args, "drag",
                        "Dragging a load (paper Sec. V-A, Fig. 8): a cart on a rope behind the torso, compensation off, by the GM "
                        "observer, by the proposed estimator and by the low-lag one.",
                        "cart", 0.1, 20.0);
}

int BoxScenario(const std::vector<std::string>& args) {
  return LoadExperiment(args, "box",
                        "A box on the head (paper Sec. V-B, Fig. 10): a 2 kg box on the torso from 5 s for 10 s, compensation "
                        "off, by the GM observer, by the proposed estimator and by the low-lag one.",
                        "box", 0.05, 20.0);
}

}  // namespace braver
