#include "diagrams/walk_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "diagrams/block_library.h"
#include "diagrams/walk_telemetry.h"
#include "systems/framework/diagram_spec.h"
#include "systems/framework/input_error.h"
#include "systems/primitives/constant.h"

namespace braver {

void AddFallDetector(Simulator& sim, const BraverPlant& plant, const FallLimits& limits) {
  // Checked before the fall: a diverged plant's state may be anything.
  sim.AddStopCondition(
      "diverged",
      [&plant](const DiagramContext& c) -> std::optional<std::string> {
        const std::string& why = plant.Divergence(c.Of(plant));
        if (why.empty()) return std::nullopt;
        return why;
      },
      4);
  sim.AddStopCondition(
      "fell",
      [&plant, limits, terrain = Terrain(plant.config().terrain)](const DiagramContext& c) -> std::optional<std::string> {
        const RobotState& s = c.Get(plant.state());
        if (!s.q.allFinite() || !s.v.allFinite()) return std::string("the state is not finite");
        const Eigen::Vector3d rpy = RollPitchYaw(s.q[3], s.q[4], s.q[5], s.q[6]);
        char buf[160];
        const double ground = terrain.flat() ? 0.0 : terrain.HeightAt(s.q[0], s.q[1]);
        if (s.q[2] - ground < limits.min_height) {
          std::snprintf(buf, sizeof buf, "torso too low: z = %.3f m above the ground < %.3f m", s.q[2] - ground, limits.min_height);
          return std::string(buf);
        }
        if (std::abs(rpy[0]) > limits.max_tilt || std::abs(rpy[1]) > limits.max_tilt) {
          std::snprintf(buf, sizeof buf, "torso tilted: roll %.2f, pitch %.2f rad (limit %.2f)", rpy[0], rpy[1], limits.max_tilt);
          return std::string(buf);
        }
        return std::nullopt;
      },
      4);
}

WalkSummary SummarizeWalkRun(const WalkLoop& loop, const Simulator& sim, const SimResult& res,
                             double commanded_speed, double wall) {
  WalkSummary summary = SummarizeWalk(*loop.log, sim.context().Of(*loop.log), commanded_speed);
  summary.diverged = res.stopped && res.reason.rfind("diverged", 0) == 0;
  summary.fell = res.stopped && !summary.diverged;
  summary.fall_time_s = res.stopped ? res.time : -1.0;
  summary.reason = res.reason;
  summary.duration_s = res.time;
  const JointCommand& cmd = sim.context().Get(loop.command);
  summary.qp_failures = cmd.qp_failures + cmd.trunk_qp_failures;
  summary.wall_time_s = wall;
  summary.realtime_factor = wall > 0 ? res.time / wall : 0.0;
  return summary;
}

WalkResult RunWalk(const WalkOptions& o, const FallLimits& limits, const RealtimeOptions* realtime) {
  return RunWalkLoop(BuildWalkLoop(o), o, limits, realtime);
}

WalkLoop WalkLoopFromSpec(const std::string& path) {
  WalkLoop loop;
  loop.diagram = BuildDiagramFromSpecFile(path, MakeBlockLibrary());
  auto find = [&](const char* name, const char* what) {
    const System* s = loop.diagram->FindChild(name);
    if (!s) throw InputError(path + ": a walk spec needs a system '" + std::string(name) + "' (" + what + ")");
    return s;
  };
  loop.plant = dynamic_cast<const BraverPlant*>(find("plant", "the BraverPlant"));
  loop.log = dynamic_cast<const LogSink*>(find("log", "the LogSink"));
  loop.controller = find("controller", "the controller diagram");
  if (!loop.plant || !loop.log) throw InputError(path + ": its 'plant' must be a BraverPlant and its 'log' a LogSink");
  if (!dynamic_cast<const Constant<3>*>(find("velocity_command", "a Constant of size 3: vx, vy, yaw rate")))
    throw InputError(path + ": its 'velocity_command' must be a Constant of size 3 (vx m/s, vy m/s, yaw rate rad/s)");
  loop.tau = loop.controller->GetOutput<Eigen::Matrix<double, 6, 1>>("tau");
  loop.command = loop.controller->GetOutput<JointCommand>("joint_command");
  loop.model = std::make_unique<RobotModel>(loop.plant->model());
  for (const auto& c : loop.log->columns()) {
    const auto x = c.rfind("_x");
    if (c.rfind("f_ext_", 0) == 0 && x == c.size() - 2 && c != "f_ext_true_x") loop.observer_names.push_back(c.substr(6, x - 6));
  }
  return loop;
}

Eigen::Vector3d SpecVelocityCommand(const WalkLoop& loop) {
  return static_cast<const Constant<3>&>(*loop.diagram->FindChild("velocity_command")).value();
}

WalkResult RunWalkLoop(WalkLoop loop, const WalkOptions& o, const FallLimits& limits, const RealtimeOptions* realtime) {
  WalkResult r;
  r.loop = std::move(loop);
  r.sim = std::make_unique<Simulator>(*r.loop.diagram);
  AddFallDetector(*r.sim, *r.loop.plant, limits);
  const auto start = std::chrono::steady_clock::now();
  SimResult res;
  if (realtime) {
    RealtimeOptions ro = *realtime;
    ro.period_s = o.controller.period_s;
    RealtimePacer pacer(*r.sim, ro, o.duration_s);
    res = pacer.AdvanceTo(o.duration_s);
    r.summary.realtime = pacer.stats();
  } else {
    res = r.sim->AdvanceTo(o.duration_s);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::optional<RealtimeStats> paced = r.summary.realtime;
  r.summary = SummarizeWalkRun(r.loop, *r.sim, res, CommandedDistance(o, res.time) / std::max(res.time, 1e-9), wall);
  r.summary.engine = PlantEngineName(o.plant.engine);
  r.summary.realtime = paced;
  return r;
}

double CommandedDistance(const WalkOptions& o, double t_end) {
  const auto& k = o.speed_profile;
  if (k.empty()) return o.speed * t_end;
  double d = k.front().y() * std::min(t_end, k.front().x());  // held before the first knot
  for (std::size_t i = 1; i < k.size() && k[i - 1].x() < t_end; ++i) {
    const double t1 = std::min(t_end, k[i].x()), dt = k[i].x() - k[i - 1].x();
    const double v1 = k[i - 1].y() + (k[i].y() - k[i - 1].y()) * (t1 - k[i - 1].x()) / dt;
    d += 0.5 * (k[i - 1].y() + v1) * (t1 - k[i - 1].x());  // trapezoid, exact for a linear piece
  }
  if (t_end > k.back().x()) d += k.back().y() * (t_end - std::max(k.back().x(), 0.0));
  return d;
}

std::vector<Eigen::Vector2d> ParseSpeedProfile(const std::string& text, double v_min, double v_max) {
  std::vector<Eigen::Vector2d> knots;
  std::stringstream ss(text);
  std::string item;
  const std::string form = " (expected t0:v0,t1:v1,... in s and m/s, e.g. 0:0,2:0.5,10:0.5)";
  while (std::getline(ss, item, ',')) {
    const auto colon = item.find(':');
    char* end_t = nullptr;
    char* end_v = nullptr;
    const double t = colon == std::string::npos ? NAN : std::strtod(item.c_str(), &end_t);
    const double v = colon == std::string::npos ? NAN : std::strtod(item.c_str() + colon + 1, &end_v);
    if (colon == std::string::npos || end_t != item.c_str() + colon || *end_v != '\0' || !std::isfinite(t) || !std::isfinite(v)) {
      throw InputError("--speed-profile: bad entry '" + item + "'" + form);
    }
    if (t < 0.0 || (!knots.empty() && !(t > knots.back().x()))) {
      throw InputError("--speed-profile: times must be >= 0 and increase strictly, got '" + item + "'" + form);
    }
    if (v < v_min || v > v_max) {
      std::ostringstream m;
      m << "--speed-profile: speed " << v << " m/s in '" << item << "' is outside the range that walks, [" << v_min << ", " << v_max << "] m/s";
      throw InputError(m.str());
    }
    knots.emplace_back(t, v);
  }
  if (knots.empty()) throw InputError("--speed-profile: empty" + form);
  return knots;
}

}  // namespace braver
