#pragma once
// The paper's hardware experiments (Sec. V) in simulation: the same walk with a load four
// times, disturbance compensation off, with the GM observer, with the proposed estimator and
// with the low-lag estimator (low_lag_estimator.h; beyond the paper):
//   drag (Sec. V-A, Fig. 8): a 7 kg cart on a 0.5 m rope behind the torso;
//   box  (Sec. V-B, Fig. 10): a 2 kg box on the torso for 10 s.
// Per variant, over t >= t0: the RMS of pitch and roll (deg; the paper's Fig. 8 figure of
// merit is the pitch RMSE about 0), the mean true external force and torque at the CoM
// (f_ext_true, tau_ext_true, world) and the RMSE of the compensating estimate against them
// (x/y/z force in N and torque in N m, each axis). Every variant logs the same columns.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "diagrams/walk_run.h"

namespace braver {

struct CompensationComparisonOptions {
  WalkOptions walk;            // the load, speed, duration; observers, estimator and compensation are set per variant
  double gm_cutoff_hz = 10.0;  // the GM observer's cut-off
  double t0_s = 3.0;           // s, statistics after this (the rope is taut, the gait settled)
};

struct CompensationVariant {
  std::string name;  // off, gm10 (the cut-off), proposed, lowlag
  bool fell = false;
  double pitch_rms_deg = 0.0, roll_rms_deg = 0.0;
  std::array<double, 6> wrench_true_mean{};     // N, N m: f_ext_true_x..z, tau_ext_true_x..z
  std::array<double, 6> estimate_rmse{};        // N, N m: of the compensating estimate (off: of the proposed one, logged)
  WalkSummary summary;
};

// Runs the four variants; `on_log` (optional) is called with each variant's name and result
// before the next run (to write its log).
std::vector<CompensationVariant> CompareCompensation(
    const CompensationComparisonOptions& options,
    const std::function<void(const std::string&, const WalkResult&)>& on_log = {});

}  // namespace braver
