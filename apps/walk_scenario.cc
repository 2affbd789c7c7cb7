#include "apps/walk_scenario.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "apps/cli.h"
#include "apps/fault_options.h"
#include "apps/output_folder.h"
#include "apps/plot.h"
#include "apps/replay_page.h"
#include "diagrams/controller_config_file.h"
#include "diagrams/fault_summary.h"
#include "diagrams/push_recovery.h"
#include "diagrams/walk_run.h"
#include "plants/disturbance_spec.h"
#include "systems/estimators/observer_registry.h"
#include "systems/framework/data_path.h"
#include "systems/framework/graphviz.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

void WritePlots(const std::string& log, const std::string& out) {
  const std::pair<const char*, std::vector<std::string>> plots[] = {
      {"velocity", {"base_vx,base_vy,base_vz"}},
      {"attitude", {"roll,pitch", "yaw"}},
      {"height", {"base_z"}},
      {"contact_forces", {"grf_left_x,grf_left_y,grf_left_z", "grf_right_x,grf_right_y,grf_right_z"}},
      {"disturbance", {"dist_fx,dist_fy,dist_fz"}},
  };
  for (const auto& [name, panels] : plots) {
    const std::string png = out + "/" + name + ".png";
    if (Plot(log, png, panels, std::string("walk: ") + name)) std::cout << "wrote " << png << "\n";
  }
}

// summary.json, with two more fields when the run has force pulses along x or y (pushes; what
// `braver sweep push-map` reads): push_recovery_s, the largest AnalyzePush recovery time over
// them (s after the push ends; -1 if one never recovered or the robot fell), and push_peak_dv
// (m/s, the largest velocity change along a push's axis).
std::string SummaryJson(const WalkOptions& o, const WalkResult& r) {
  std::string json = WalkRunSummaryJson(o, r.loop, r.log_context(), r.summary);
  double recovery = 0.0, peak = 0.0;
  bool pushed = false;
  for (const auto& d : o.disturbances) {
    if (d.kind() != DisturbanceSpec::Kind::kForce || d.shape() != DisturbanceSpec::Shape::kPulse || d.axis() == 2) continue;
    const PushRecovery p = AnalyzePush(*r.loop.log, r.log_context(), "xy"[d.axis()], d.start(), d.duration(),
                                       d.axis() == 0 ? o.speed : o.lateral_speed);
    recovery = (recovery < 0 || p.recovery_s < 0 || r.summary.fell) ? -1.0 : std::max(recovery, p.recovery_s);
    peak = std::max(peak, p.peak_dv);
    pushed = true;
  }
  if (!pushed) return json;
  char fields[128];
  std::snprintf(fields, sizeof fields, ",\n  \"push_recovery_s\": %.6g,\n  \"push_peak_dv\": %.6g\n}\n", recovery, peak);
  return json.substr(0, json.rfind('}') - 1) + fields;
}


// The flags of `run walk`: WalkOptions fields bound directly, the rest as given (turned into
// WalkOptions by ApplyWalkFlags).
struct WalkFlags {
  WalkOptions o;
  std::string out = "out/walk", urdf, config, graph, speed_profile;
  std::string spec;  // --spec: a text spec wires the loop instead of the flags
  std::vector<std::string> disturbances, loads;
  unsigned long seed = 1;
  bool plot = false, validate = false, realtime = false;
  std::string estimator = "proposed", maf = "on", compensation = "off", state_source = "truth", observers = "proposed";
  std::string observer_state = "estimated";
  double gm_cutoff_hz = 10.0;
  int rt_priority = 0;
  FaultFlags faults;
};

// The commanded motion, the disturbances and props, and the outputs.
void AddMotionOptions(CLI::App& app, WalkFlags* f) {
  WalkOptions& o = f->o;
  app.add_option("--speed", o.speed, "commanded forward speed, m/s")->capture_default_str()->check(CLI::Range(kMinWalkSpeed, kMaxWalkSpeed));
  app.add_option("--speed-profile", f->speed_profile, "commanded forward speed over time, t0:v0,t1:v1,... (s:m/s, linear between, held outside; replaces --speed)");
  app.add_option("--lateral-speed", o.lateral_speed, "commanded lateral speed, m/s")->capture_default_str()->check(CLI::Range(-0.5, 0.5));
  app.add_option("--yaw-rate", o.yaw_rate, "commanded yaw rate, rad/s (turning by foot placement and abad: BRAVER has no hip yaw)")
      ->capture_default_str()->check(CLI::Range(-kMaxYawRate, kMaxYawRate));
  app.add_option("--duration", o.duration_s, "simulated time, s")->capture_default_str()->check(CLI::Range(0.01, 3600.0));
  app.add_option("--out", f->out, "output folder")->capture_default_str();
  app.add_option("--disturbance", f->disturbances, std::string("disturbance, repeatable: ") + DisturbanceSpec::Grammar());
  app.add_option("--load", f->loads, std::string("prop, repeatable: ") + LoadGrammar());
  app.add_option("--qp-solver", o.qp_solver, "torque QP backend: dense | ipopt")->capture_default_str()->check(CLI::IsMember({"dense", "ipopt"}));
  app.add_option("--urdf", f->urdf, "robot model (default: plants/models/braver.urdf)");
  app.add_option("--seed", f->seed, "seed of every random source (sensor noise)")->capture_default_str();
  app.add_flag("--plot", f->plot, "also write PNG plots");
  app.add_option("--graph", f->graph, "draw the diagram these flags wire (.svg, .png or .dot) and exit without running it");
  app.add_flag("--validate", f->validate, "check every flag and value (and the --config file) and exit 0 without running");
  app.add_option("--spec", f->spec, "run the loop a text spec wires (diagrams/specs/walk*.yaml: the paper's wirings) instead of "
                                    "the one these flags wire; with --duration, --out, --plot, --graph, --validate, --realtime only");
}

// With --spec the spec wires the loop: a flag that would wire it otherwise is an error.
void CheckSpecFlags(const CLI::App& app) {
  const std::set<std::string> allowed = {"--spec", "--duration", "--out", "--plot", "--graph", "--validate", "--realtime", "--rt-priority", "--help"};
  for (const CLI::Option* opt : app.get_options()) {
    if (opt->count() == 0 || opt->get_lnames().empty()) continue;
    const std::string flag = "--" + opt->get_lnames().front();
    if (!allowed.count(flag)) {
      throw InputError(flag + " does not apply with --spec: the spec wires the loop (edit it, or write a spec that extends it: "
                       "docs/framework.md); allowed with --spec: --duration, --out, --plot, --graph, --validate, --realtime, --rt-priority");
    }
  }
}

// The loop of --spec (a shipped spec by its file name alone: walk_gm10.yaml); the commanded
// motion it wires goes into `o` for the summary. InputError when --duration outlasts its log.
WalkLoop SpecLoop(const CLI::App& app, std::string spec, WalkOptions* o) {
  CheckSpecFlags(app);
  if (!std::filesystem::exists(spec) && std::filesystem::exists(DataPath("diagrams/specs/" + spec))) spec = DataPath("diagrams/specs/" + spec);
  WalkLoop loop = WalkLoopFromSpec(spec);
  const Eigen::Vector3d v = SpecVelocityCommand(loop);
  o->speed = v.x(), o->lateral_speed = v.y(), o->yaw_rate = v.z();
  const double held_s = static_cast<double>(loop.log->capacity_rows() - 2) * o->log_period_s;
  if (o->duration_s > held_s + 1e-9) {
    throw InputError("--duration " + std::to_string(o->duration_s) + " s is longer than the spec's log holds (" + std::to_string(held_s) +
                     " s): raise its log's max_duration");
  }
  return loop;
}

// The estimator the trunk planner reads, the observers run side by side, and the state they see.
void AddObserverOptions(CLI::App& app, const ObserverRegistry& registry, WalkFlags* f) {
  app.add_option("--estimator", f->estimator, "the observer whose estimate feeds the trunk planner (an observer spec: " + registry.Forms() + ")")
      ->capture_default_str();
  app.add_option("--gm-cutoff", f->gm_cutoff_hz, "with --estimator gm: its cut-off, Hz (the same as --estimator gm:HZ)")->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--maf", f->maf, "the moving-average filter (eq. 18) of the proposed estimator: on | off")->capture_default_str()->check(CLI::IsMember({"on", "off"}));
  app.add_option("--compensation", f->compensation, "feed the estimate to the trunk planner (eq. 21): on | off")->capture_default_str()->check(CLI::IsMember({"on", "off"}));
  app.add_option("--observer-state", f->observer_state, "the state the disturbance observers' model is evaluated at: estimated (IMU + leg odometry, proprioceptive) | controller (whatever --state gives)")->capture_default_str()->check(CLI::IsMember({"estimated", "controller"}));
  app.add_option("--state", f->state_source, "what the controller reads: truth | estimated (IMU + leg odometry)")->capture_default_str()->check(CLI::IsMember({"truth", "estimated"}));
  app.add_option("--observers", f->observers, "observers run side by side and logged, comma-separated specs (" + registry.Forms() +
                                                  "), e.g. proposed,lowlag,gm:100,gm:10,gm:0.1; the observers:\n" + registry.Describe())->capture_default_str();
  app.add_option("--gyro-noise", f->o.imu.gyro_noise_stddev[0], "gyro noise standard deviation, rad/s (all axes; paper eq. 32: 1)")->check(CLI::NonNegativeNumber);
}

// The engine, the faults, the controller config and real-time pacing.
void AddRunOptions(CLI::App& app, WalkFlags* f) {
  AddEngineOption(app, &f->o.plant.engine);
  AddFaultOptions(app, &f->faults);
  app.add_option("--config", f->config, "controller configuration YAML over the shipped defaults (diagrams/config/controller.yaml)");
  app.add_flag("--realtime", f->realtime, "pace the 500 Hz controller tick against the wall clock (latency, jitter and deadline misses in summary.json)");
  app.add_option("--rt-priority", f->rt_priority, "with --realtime: SCHED_FIFO priority 1-99 and locked memory when the system permits (0: normal scheduling)")
      ->capture_default_str()->check(CLI::Range(0, 99));
}

// The parsed flags into f->o; InputError on a bad combination, spec, file or observer name.
void ApplyWalkFlags(const ObserverRegistry& registry, WalkFlags* f) {
  WalkOptions& o = f->o;
  if (f->rt_priority > 0 && !f->realtime) throw InputError("--rt-priority applies to a paced run: add --realtime");
  o.disturbances = DisturbanceSpec::ParseAll(f->disturbances);
  if (!f->speed_profile.empty()) o.speed_profile = ParseSpeedProfile(f->speed_profile, kMinWalkSpeed, kMaxWalkSpeed);
  for (const auto& l : f->loads) ApplyLoadSpec(l, &o.plant);
  if (!f->urdf.empty()) o.plant.urdf_path = f->urdf;
  ApplyFaultFlags(f->faults, f->seed, &o);
  if (!f->config.empty()) LoadControllerConfig(f->config, &o.controller);
  o.estimator = EstimatorSpec(f->estimator, f->gm_cutoff_hz);
  registry.Parse(o.estimator);  // InputError on a bad name
  o.moving_average = f->maf == "on";
  o.compensation = f->compensation == "on";
  o.estimated_state = f->state_source == "estimated";
  o.observers_on_controller_state = f->observer_state == "controller";
  o.imu.gyro_noise_stddev.setConstant(o.imu.gyro_noise_stddev[0]);
  o.imu.seed = f->seed;
  o.observers = SplitList(f->observers);
  for (const auto& obs : o.observers) registry.Parse(obs);  // InputError on a bad name
}

// `spec_loop`: the loop of --spec (empty: the one the flags wire).
void DrawWalkGraph(const WalkOptions& o, const std::string& graph, WalkLoop spec_loop) {
  CheckWritableFile(graph);
  const WalkLoop loop = spec_loop.diagram ? std::move(spec_loop) : BuildWalkLoop(o);
  WriteGraph(*loop.diagram, graph);
  std::cout << "wrote " << graph << " (" << loop.diagram->schedule().leaves.size() << " blocks)\n";
}

// DIR/estimates.png: each logged observer's force x, y and torque x against the truth.
void PlotEstimates(const std::string& log, const std::string& out, const std::vector<std::string>& observer_names) {
  std::string f = "f_ext_true_x", fy = "f_ext_true_y", tx = "tau_ext_true_x";
  for (const auto& n : observer_names) {
    f += ",f_ext_" + n + "_x";
    fy += ",f_ext_" + n + "_y";
    tx += ",tau_ext_" + n + "_x";
  }
  if (Plot(log, out + "/estimates.png", {f, fy, tx}, "estimates against the truth")) std::cout << "wrote " << out << "/estimates.png\n";
}

// Runs the walk (the loop of --spec when `spec_loop` has one) and writes DIR/log.csv,
// summary.json, replay.html (and the plots); the exit code.
int RunAndWrite(const WalkFlags& f, WalkLoop spec_loop, WalkRun* run) {
  const WalkOptions& o = f.o;
  const std::string& out = f.out;
  PrepareOutputFolder(out);
  RealtimeOptions ro;
  ro.rt_priority = f.rt_priority;
  WalkResult r = !spec_loop.diagram ? RunWalk(o, FallLimits{}, f.realtime ? &ro : nullptr)
                                    : RunWalkLoop(std::move(spec_loop), o, FallLimits{}, f.realtime ? &ro : nullptr);
  const std::string log = out + "/log.csv";
  r.loop.log->WriteCsv(r.log_context(), log);
  const std::string summary = SummaryJson(o, r);
  std::ofstream(out + "/summary.json") << summary;
  std::cout << "replay: " << ReplayPage::WriteForRun(out, o.plant.urdf_path) << " (open it in a browser)\n";
  std::cout << "wrote " << log << " and " << out << "/summary.json"
            << (r.summary.fell ? " (the robot fell: " + r.summary.reason + ")" : "")
            << (r.summary.diverged ? " (the simulation diverged: " + r.summary.reason + ")" : "") << "\n";
  if (r.summary.realtime) std::cout << DescribeRealtimeStats(*r.summary.realtime) << std::flush;
  if (f.plot) {
    WritePlots(log, out);
    PlotEstimates(log, out, r.loop.observer_names);
  }
  const int status = r.summary.diverged ? 5 : r.summary.fell ? 3 : 0;
  if (run) *run = {std::move(r), summary};
  return status;
}

}  // namespace

int WalkScenario(const std::vector<std::string>& args) { return WalkScenarioRun(args, nullptr); }

int WalkScenarioRun(const std::vector<std::string>& args, WalkRun* run) {
  CLI::App app("The closed loop of the paper's Fig. 2: BRAVER walking at a commanded speed under the "
               "whole-body controller, with the IMU, encoders, base state estimator and disturbance observers "
               "(compensation off unless --compensation on).", "run walk");
  const ObserverRegistry& registry = Observers();
  WalkFlags f;
  AddMotionOptions(app, &f);
  AddObserverOptions(app, registry, &f);
  AddRunOptions(app, &f);
  if (int rc = Parse(app, args); rc >= 0) return rc;
  ApplyWalkFlags(registry, &f);
  WalkLoop spec_loop = f.spec.empty() ? WalkLoop{} : SpecLoop(app, f.spec, &f.o);
  if (f.validate) return 0;
  if (!f.graph.empty()) {
    DrawWalkGraph(f.o, f.graph, std::move(spec_loop));
    return 0;
  }
  return RunAndWrite(f, std::move(spec_loop), run);
}

int WalkDemo(const std::vector<std::string>& args) {
  // The demo's settings; a flag the caller gives replaces the demo's (all --disturbance flags
  // together), e.g. `braver demo --out DIR --duration 4`.
  const std::vector<std::pair<std::string, std::string>> defaults = {
      {"--speed", "0.1"}, {"--duration", "12"}, {"--out", "out/demo"}, {"--plot", ""},
      {"--disturbance", "force:x:pulse:amp=60:start=6:duration=0.1"}, {"--disturbance", "force:y:sine:amp=5:period=2:start=2"}};
  auto given = [&](const std::string& flag) {
    for (const auto& x : args)
      if (x == flag || x.rfind(flag + "=", 0) == 0) return true;
    return false;
  };
  std::vector<std::string> a;
  for (const auto& [flag, value] : defaults) {
    if (given(flag)) continue;
    a.push_back(flag);
    if (!value.empty()) a.push_back(value);
  }
  a.insert(a.end(), args.begin(), args.end());
  std::string out = "out/demo";
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] == "--out" && i + 1 < a.size()) out = a[i + 1];
    if (a[i].rfind("--out=", 0) == 0) out = a[i].substr(6);
  }
  std::cout << "braver demo: the replay page will be " << out << "/replay.html (written when the run ends)\n";
  std::cout << "braver demo: BRAVER walking at 0.1 m/s for 12 s under a 5 N lateral sine force, pushed forward "
               "with 60 N for 0.1 s at t = 6 s\n";
  return WalkScenario(a);
}

}  // namespace braver
