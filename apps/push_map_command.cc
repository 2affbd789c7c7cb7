#include "apps/push_map_command.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "apps/cli.h"
#include "apps/output_folder.h"
#include "apps/sweep_command.h"
#include "diagrams/controller_config_file.h"
#include "sweeps/child_process.h"
#include "sweeps/flat_json.h"
#include "sweeps/manifest.h"
#include "systems/framework/data_path.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

struct Cell {
  double survived = 0.0, recovered = 0.0;  // largest impulse, N s (0: none)
};

std::string Num(double x) { return AxisNumber(x); }

// The gait the points walk: the shipped controller config, or the file a --walk-arg passes as
// `--config FILE` / `--config=FILE` (its errors name the file and key, exit 2).
GaitConfig WalkGait(const std::vector<std::string>& walk_args) {
  ControllerConfig config;
  for (size_t i = 0; i < walk_args.size(); ++i) {
    std::string file;
    if (walk_args[i] == "--config" && i + 1 < walk_args.size()) file = walk_args[i + 1];
    else if (walk_args[i].rfind("--config=", 0) == 0) file = walk_args[i].substr(9);
    if (!file.empty()) LoadControllerConfig(file, &config);
  }
  return config.gait;
}


// The command's flags; push_at, cycle < 0: from the gait config.
struct PushMapFlags {
  SweepCli sweep;
  int directions = 8, phases = 8;
  std::string impulses = "2,4,6,8,10";
  double speed = 0.1, push_at = -1.0, cycle = -1.0, after = 3.0;
  std::vector<std::string> walk_args;
};

void AddPushMapOptions(CLI::App& app, PushMapFlags* f) {
  AddSweepOptions(app, &f->sweep);
  app.add_option("--directions", f->directions, "push directions, evenly spaced from 0 deg (forward, +x) counter-clockwise")
      ->capture_default_str()->check(CLI::Range(1, 360));
  app.add_option("--impulses", f->impulses, "push impulses, N s, comma-separated (force = impulse / 0.1 s)")->capture_default_str();
  app.add_option("--phases", f->phases, "push start times per gait cycle")->capture_default_str()->check(CLI::Range(1, 100));
  app.add_option("--speed", f->speed, "commanded forward speed, m/s")->capture_default_str();
  app.add_option("--push-at", f->push_at,
                 "start of the phase-0 push, s (default: the first gait cycle boundary at or after 4 s, from the "
                 "controller config's gait.start_s and cycle_s: 4.3 s with the shipped gait)")
      ->check(CLI::Range(1.0, 600.0));
  app.add_option("--cycle", f->cycle, "the gait cycle the phases divide, s (default: the controller config's gait.cycle_s)")
      ->check(CLI::PositiveNumber);
  app.add_option("--after", f->after, "simulated time after the latest push ends, s (recovery is judged on a 1 s hold)")
      ->capture_default_str()->check(CLI::Range(1.0, 60.0));
  app.add_option("--walk-arg", f->walk_args, "one more `run walk` argument for every point, repeatable, e.g. --walk-arg=--compensation --walk-arg=on");
}

std::vector<double> ParseImpulses(const std::string& impulses) {
  std::vector<double> js;
  for (const auto& s : SplitList(impulses)) {
    char* end = nullptr;
    const double j = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || *end != '\0' || !(j > 0) || !std::isfinite(j))
      throw InputError("--impulses: '" + s + "' is not a positive number of N s; e.g. --impulses 2,4,6");
    js.push_back(j);
  }
  if (js.empty()) throw InputError("--impulses needs at least one impulse, e.g. --impulses 2,4,6");
  return js;
}

// Fills push_at and cycle from the gait when not given: the first cycle boundary at or after 4 s.
void ResolvePushTiming(PushMapFlags* f) {
  if (f->push_at >= 0 && f->cycle >= 0) return;
  const GaitConfig gait = WalkGait(f->walk_args);
  if (f->cycle < 0) f->cycle = gait.cycle_s;
  if (f->push_at < 0) f->push_at = gait.start_s + std::ceil((4.0 - gait.start_s) / gait.cycle_s - 1e-9) * gait.cycle_s;
}

constexpr double kPulseS = 0.1;  // every push lasts 0.1 s

// One point: `run walk` with a push of impulse j along `rad` starting at phase k of the cycle.
SweepPoint PushPoint(const PushMapFlags& f, int index, double deg, double rad, double j, int k, double duration) {
  SweepPoint p;
  p.index = index;
  p.axis_values = {{"direction_deg", Num(deg)}, {"impulse_ns", Num(j)}, {"phase", Num(static_cast<double>(k) / f.phases)}};
  p.args = {"run", "walk", "--speed", Num(f.speed), "--duration", Num(duration)};
  const std::string start = Num(f.push_at + f.cycle * k / f.phases);
  const double fx = j / kPulseS * std::cos(rad), fy = j / kPulseS * std::sin(rad);
  for (const auto& [axis, force] : {std::pair{"x", fx}, std::pair{"y", fy}}) {
    if (std::abs(force) < 1e-9 * j / kPulseS) continue;
    p.args.push_back("--disturbance");
    p.args.push_back(std::string("force:") + axis + ":pulse:amp=" + Num(force) + ":start=" + start + ":duration=" + Num(kPulseS));
  }
  p.args.insert(p.args.end(), f.walk_args.begin(), f.walk_args.end());
  p.Seal();
  return p;
}

// Every direction x impulse x phase, the phase fastest.
SweepPlan PushMapPlan(const PushMapFlags& f, const std::vector<double>& js) {
  const double duration = f.push_at + f.cycle + kPulseS + f.after;
  SweepPlan plan;
  plan.scenario = "walk";
  plan.axis_names = {"direction_deg", "impulse_ns", "phase"};
  for (int d = 0; d < f.directions; ++d) {
    const double deg = 360.0 * d / f.directions, rad = deg * M_PI / 180.0;
    for (double j : js)
      for (int k = 0; k < f.phases; ++k)
        plan.points.push_back(PushPoint(f, static_cast<int>(plan.points.size()), deg, rad, j, k, duration));
  }
  return plan;
}

using Envelope = std::map<std::pair<std::string, std::string>, Cell>;  // (direction, phase) -> cell

// Reads every point's outcome and summary; writes DIR/push_map.csv and returns the envelope: per
// direction and phase, the largest impulse survived / recovered from.
Envelope ReadOutcomes(const SweepPlan& plan, const std::string& out) {
  const Manifest manifest(out);
  Envelope env;
  std::ofstream points(out + "/push_map.csv");
  points << "direction_deg,impulse_ns,phase,survived,recovery_s,peak_dv_mps\n";
  for (const auto& p : plan.points) {
    const auto o = manifest.Recorded(p);
    std::map<std::string, std::string> s;
    for (auto& [k, v] : ReadFlatJson(manifest.RunDir(p) + "/summary.json")) s[k] = v;
    const bool survived = o && o->status() == PointOutcome::Status::kOk;
    const double rec = s.count("push_recovery_s") ? std::atof(s["push_recovery_s"].c_str()) : -1.0;
    const double j = std::atof(p.axis_values[1].second.c_str());
    Cell& cell = env[{p.axis_values[0].second, p.axis_values[2].second}];
    if (survived) cell.survived = std::max(cell.survived, j);
    if (survived && rec >= 0) cell.recovered = std::max(cell.recovered, j);
    points << p.axis_values[0].second << "," << p.axis_values[1].second << "," << p.axis_values[2].second << ","
           << (survived ? 1 : 0) << "," << (survived ? Num(rec) : "") << "," << s["push_peak_dv"] << "\n";
  }
  return env;
}

// Writes DIR/envelope.csv and DIR/envelope.md; returns the markdown table.
std::string WriteEnvelope(const PushMapFlags& f, Envelope& env) {
  const std::string& out = f.sweep.out;
  std::ofstream csv(out + "/envelope.csv");
  csv << "direction_deg,phase,max_impulse_survived_ns,max_impulse_recovered_ns\n";
  std::ostringstream md;
  md << "Push-recovery envelope: the largest impulse (N s, 0.1 s pushes) survived, per direction and gait phase; "
        "in brackets the largest recovered from (1 s hold within tolerance). Walking at "
     << f.speed << " m/s; impulses " << f.impulses << "\n\n| direction (deg) |";
  for (int k = 0; k < f.phases; ++k) md << " phase " << Num(static_cast<double>(k) / f.phases) << " |";
  md << " min |\n|---|";
  for (int k = 0; k <= f.phases; ++k) md << "---|";
  md << "\n";
  for (int d = 0; d < f.directions; ++d) {
    const std::string deg = Num(360.0 * d / f.directions);
    md << "| " << deg << " |";
    double lo = 1e300;
    for (int k = 0; k < f.phases; ++k) {
      const std::string ph = Num(static_cast<double>(k) / f.phases);
      const Cell cell = env[{deg, ph}];
      csv << deg << "," << ph << "," << Num(cell.survived) << "," << Num(cell.recovered) << "\n";
      md << " " << Num(cell.survived) << " (" << Num(cell.recovered) << ") |";
      lo = std::min(lo, cell.survived);
    }
    md << " " << Num(lo) << " |\n";
  }
  std::ofstream(out + "/envelope.md") << md.str();
  return md.str();
}

void DrawPushMap(const std::string& out) {
  const ChildProcess::Captured drawn = ChildProcess::Capture({"/usr/bin/python3", DataPath("scripts/plot_push_map.py"), out});
  if (drawn.exit_status == 0) std::cout << "wrote " << out << "/envelope.png and heatmap_*.png\n";
  else std::cerr << drawn.output << "braver sweep push-map: could not draw the plots (needs /usr/bin/python3 with matplotlib: ./scripts/setup)\n";
}

}  // namespace

int PushMapCommand(const std::vector<std::string>& args) {
  CLI::App app("The push-recovery map: 0.1 s pushes while walking at every direction x impulse x gait phase, "
               "run as a sweep (any backend); survival and recovery time per point, the envelope (largest impulse "
               "survived per direction and phase) in DIR/envelope.csv|md|png and a heatmap per direction.",
               "sweep push-map");
  PushMapFlags f;
  AddPushMapOptions(app, &f);
  if (int rc = Parse(app, args); rc >= 0) return rc;
  const std::vector<double> js = ParseImpulses(f.impulses);
  ResolvePushTiming(&f);
  const SweepPlan plan = PushMapPlan(f, js);
  SweepReport report;
  const int rc = RunSweepPlan(plan, f.sweep, &report);
  if (f.sweep.dry_run) return rc;
  Envelope env = ReadOutcomes(plan, f.sweep.out);
  const std::string md = WriteEnvelope(f, env);
  std::cout << md << "\nwrote " << f.sweep.out << "/envelope.csv, envelope.md and push_map.csv\n";
  DrawPushMap(f.sweep.out);
  return rc;
}

}  // namespace braver
