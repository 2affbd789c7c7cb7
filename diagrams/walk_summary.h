#pragma once
// WalkSummary: the figures of a walking run, computed from its log (columns of walk_loop.h),
// and its JSON form (DIR/summary.json). Figures after `settle_s` ignore the start-up transient.
#include <optional>
#include <string>

#include "systems/framework/context.h"
#include "systems/framework/log_sink.h"
#include "systems/framework/realtime_pacer.h"

namespace braver {

struct WalkSummary {
  std::string engine = "simbody";  // the plant's physics engine: simbody | mujoco
  bool fell = false;
  double fall_time_s = -1.0;     // s, -1 if it did not fall
  bool diverged = false;         // the physics diverged (the reason says when and what)
  std::string reason;            // why the run ended early ("" if it completed)
  double duration_s = 0.0;       // simulated time, s
  double mean_speed_x = 0.0;     // m/s, (x(end) - x(settle)) / (t(end) - settle)
  double lateral_drift_m = 0.0;  // m, |y(end) - y(0)|
  double drift_x_m = 0.0;        // m, |x(end) - x(0) - commanded distance|
  double yaw_drift_rad = 0.0;    // rad, |yaw(end) - yaw(0)|
  double max_abs_roll = 0.0;     // rad, after settle
  double max_abs_pitch = 0.0;    // rad, after settle
  double height_min = 0.0;       // m, torso origin height after settle
  double height_max = 0.0;
  double height_initial = 0.0;   // m, at t = 0
  int qp_failures = 0;
  double wall_time_s = 0.0;
  double realtime_factor = 0.0;  // simulated s per wall s
  std::optional<RealtimeStats> realtime;  // run walk --realtime: the pacing figures
};

WalkSummary SummarizeWalk(const LogSink& log, const Context& ctx, double commanded_speed, double settle_s = 1.0);
std::string ToJson(const WalkSummary& s);

}  // namespace braver
