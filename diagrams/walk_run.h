#pragma once
// RunWalk: builds the walking loop, runs it with the divergence detector (the plant's
// Divergence(): a non-finite input or state, a failed integrator step; summary.diverged) and the
// fall detector (torso origin below min_height or |roll|, |pitch| above max_tilt; summary.fell),
// and summarizes it. Used by the apps and the closed-loop tests. With `realtime`, the 500 Hz
// samples are paced against the wall clock (RealtimePacer; summary.realtime holds latency,
// jitter and misses).
#include <string>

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

// The pieces of RunWalk, for callers that step the loop themselves (the Python module):
// the divergence and fall detectors as stop conditions "diverged" and "fell" (checked every 4
// base steps), and the summary of
// a run that ended with `result` after `wall_s` seconds of wall time.
void AddFallDetector(Simulator& sim, const BraverPlant& plant, const FallLimits& limits = {});
WalkSummary SummarizeWalkRun(const WalkLoop& loop, const Simulator& sim, const SimResult& result,
                             double commanded_speed, double wall_s);

}  // namespace braver
