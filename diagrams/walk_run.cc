#include "diagrams/walk_run.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "diagrams/walk_telemetry.h"

namespace braver {

WalkResult RunWalk(const WalkOptions& o, const FallLimits& limits) {
  WalkResult r;
  r.loop = BuildWalkLoop(o);
  r.sim = std::make_unique<Simulator>(*r.loop.diagram);
  const BraverPlant& plant = *r.loop.plant;
  r.sim->AddStopCondition(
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
  const auto start = std::chrono::steady_clock::now();
  const SimResult res = r.sim->AdvanceTo(o.duration_s);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.summary = SummarizeWalk(*r.loop.log, r.log_context(), o.speed);
  r.summary.engine = PlantEngineName(o.plant.engine);
  r.summary.fell = res.stopped;
  r.summary.fall_time_s = res.stopped ? res.time : -1.0;
  r.summary.reason = res.reason;
  r.summary.duration_s = res.time;
  const JointCommand& cmd = r.sim->context().Get(r.loop.command);
  r.summary.qp_failures = cmd.qp_failures + cmd.trunk_qp_failures;
  r.summary.wall_time_s = wall;
  r.summary.realtime_factor = wall > 0 ? res.time / wall : 0.0;
  return r;
}

}  // namespace braver
