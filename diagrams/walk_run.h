#pragma once
// RunWalk: builds the walking loop, runs it with the divergence detector (the plant's
// Divergence(): a non-finite input or state, a failed integrator step; summary.diverged) and the
// fall detector (torso origin below min_height above the terrain or |roll|, |pitch| above max_tilt; summary.fell),
// and summarizes it. Used by the apps and the closed-loop tests. With `realtime`, the 500 Hz
// samples are paced against the wall clock (RealtimePacer; summary.realtime holds latency,
// jitter and misses).
#include <string>
#include <vector>

#include "diagrams/walk_loop.h"
#include "diagrams/walk_summary.h"
#include "systems/framework/realtime_pacer.h"
#include "systems/framework/simulator.h"

namespace braver {

struct FallLimits {
  double min_height = 0.20;  // m, torso origin
  double max_tilt = 0.8;     // rad, |roll| or |pitch|
};

struct WalkResult {
  WalkLoop loop;
  std::unique_ptr<Simulator> sim;
  WalkSummary summary;
  const Context& log_context() const { return sim->context().Of(*loop.log); }
};

WalkResult RunWalk(const WalkOptions& options, const FallLimits& limits = {}, const RealtimeOptions* realtime = nullptr);

// RunWalk on a loop built elsewhere (from a text spec): `options` gives the duration, the
// controller period (pacing), the commanded speed or profile (the summary's drift) and the engine.
WalkResult RunWalkLoop(WalkLoop loop, const WalkOptions& options, const FallLimits& limits = {},
                       const RealtimeOptions* realtime = nullptr);

// A walking loop from a text spec (diagrams/specs/walk*.yaml: `braver run walk --spec FILE`). Its
// systems are found by name: `plant` (BraverPlant), `controller` (outputs tau and joint_command),
// `log` (LogSink), `velocity_command` (Constant<3>: vx, vy m/s, yaw rate rad/s); an InputError
// names the one that is missing or of another kind. `observer_names` are read from the log's
// f_ext_<name>_x columns.
WalkLoop WalkLoopFromSpec(const std::string& path);
// The command of a spec's velocity_command block: (vx, vy, yaw rate).
Eigen::Vector3d SpecVelocityCommand(const WalkLoop& loop);

// The pieces of RunWalk, for callers that step the loop themselves (the Python module):
// the divergence and fall detectors as stop conditions "diverged" and "fell" (checked every 4
// base steps), and the summary of
// a run that ended with `result` after `wall_s` seconds of wall time.
void AddFallDetector(Simulator& sim, const BraverPlant& plant, const FallLimits& limits = {});
WalkSummary SummarizeWalkRun(const WalkLoop& loop, const Simulator& sim, const SimResult& result,
                             double commanded_speed, double wall_s);

// The forward speeds (m/s) that walk 20 s from a standing start under a step command, with the
// controller's command rate limit (CommandRateLimiter: 0.3 m/s^2, 0.3 m/s at once) and the swing
// gains scheduled on the commanded speed (TaskGains::kp_swing_fast, whole_body_planner.h).
// Measured: every 0.1 m/s from -1.2 to 1.2 walks on Simbody, -1.2 to 1.1 on MuJoCo (1.2 fell at
// 4.5 s there; README `run walk`); without the swing schedule 0.9 fell at 3.7 s (the swing lagged
// and touched down short). Every command's --speed and --speed-profile accept this range only.
constexpr double kMinWalkSpeed = -1.1, kMaxWalkSpeed = 1.1;

// The yaw rates (rad/s) `--yaw-rate` accepts (measured: 3 rad/s either way walks 20 s at 0 and
// +-0.1 m/s, mean rate within 0.2 % of the command; larger rates were not tried).
constexpr double kMaxYawRate = 3.0;

// The commanded forward distance (m) over [0, t_end]: speed t_end, or the integral of the
// piecewise-linear speed_profile (held before its first and after its last knot).
double CommandedDistance(const WalkOptions& options, double t_end);

// "t0:v0,t1:v1,..." (s, m/s; times strictly increasing, >= 0) -> knots for
// WalkOptions::speed_profile; every speed must lie in [v_min, v_max]. InputError naming the
// entry otherwise.
std::vector<Eigen::Vector2d> ParseSpeedProfile(const std::string& text, double v_min, double v_max);

}  // namespace braver
