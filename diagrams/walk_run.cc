#include "diagrams/walk_run.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "diagrams/walk_telemetry.h"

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
      [&plant, limits](const DiagramContext& c) -> std::optional<std::string> {
        const RobotState& s = c.Get(plant.state());
        if (!s.q.allFinite() || !s.v.allFinite()) return std::string("the state is not finite");
        const Eigen::Vector3d rpy = RollPitchYaw(s.q[3], s.q[4], s.q[5], s.q[6]);
        char buf[160];
        if (s.q[2] < limits.min_height) {
          std::snprintf(buf, sizeof buf, "torso too low: z = %.3f m < %.3f m", s.q[2], limits.min_height);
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
  WalkResult r;
  r.loop = BuildWalkLoop(o);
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
  r.summary = SummarizeWalkRun(r.loop, *r.sim, res, o.speed, wall);
  r.summary.engine = PlantEngineName(o.plant.engine);
  r.summary.realtime = paced;
  return r;
}

}  // namespace braver
