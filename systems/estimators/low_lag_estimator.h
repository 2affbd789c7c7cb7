#pragma once
// BuildLowLagEstimator: the proposed estimator's front end (eqs. 2-17, estimator_front_end.h)
// with a last stage that removes the gait-periodic interaction noise without eq. 18's delay:
//
//   model, tau, gait, imu -> front end -> f_ext_raw   -> GaitNoiseCanceller (force)  -> f_ext
//                                      -> tau_ext_raw -> GaitNoiseCanceller (torque) -> tau_ext
//   gait -> both cancellers;  f_ext, tau_ext -> WrenchMux -> wrench (W_ext of eq. 21)
//
// The same exported ports as BuildDisturbanceEstimator (proposed_estimator.h), so a wiring swaps
// one for the other; observer name "lowlag" in the walk.
//
// The front end differs from the proposed estimator's in one setting: its interaction-force
// estimator keeps every leg's force (ContactPolicy::kAllLegs) instead of zeroing a planned
// swing leg's unless it pushes up with more than 15 N (kPlannedOrLoaded, the default). That
// threshold drops the support of a foot that touches down early or lifts off late while it is
// below 15 N: walking at 0.3 m/s without disturbance, the summed estimated ground force is then
// 0.62 N short of the true one on average (per leg -5.9 N over the last 20th of swing, +1.0 N
// over the first 20th after lift-off), which eq. 10 turns into a constant +0.5 N vertical
// (and -0.15 N forward, +0.04 N m pitch) bias of f_ext, in both estimators and on both engines
// (Simbody +0.52 N, MuJoCo +0.47 N) and at every speed (0 m/s: +0.50 N). A constant bias is
// not periodic, so no gait-phase stage can remove it, and it alone broke the 0.3 N noise floor.
// With every leg kept the mean is within 0.05 N and 0.01 N m of zero (a swing foot's estimate
// is ~0 when the model is right: interaction_force_estimator.h). The proposed estimator keeps
// the paper's per-supporting-leg policy (its figures are the paper's reproduction).
//
// The smoothing follows the gyro noise the front end is configured with (kf.gyro_noise, the
// Kalman filter's sigma_omega, which the walk raises to --gyro-noise): per axis i,
//   T_s,i = min(T, max(T0_i, T1 sqrt(sigma_omega / (1 rad/s))))
// The sqrt: the estimate's error is a lag term ~ (f T_s)^2 (a disturbance of frequency f through
// a window of T_s) plus the Kalman filter's differentiated gyro noise averaged over the window,
// ~ sigma^2 / T_s^2 (an average of a derivative is a difference over T_s); their sum is least at
// T_s ~ sigma^(1/2). T1 = 0.20 s is where the Table I run (torque:x:sine:amp=2.5:period=2,
// eq. 32 noise of 1 rad/s, 10 seeds, `braver run observers --observers proposed,lowlag`) has its
// least MSE: 0.59 (N m)^2 at 0.20 s; 0.62 at 0.18 s, 0.61 at 0.22 s, 0.72 at 0.15 s, 0.66 at
// 0.25 s, 0.79 at 0.30 s, 1.19 at 0.40 s (the moving average: 1.61). At the default
// sigma_omega = 0.01 rad/s the floors T0 hold: 0.04 s (20 samples) on x, y and on the torque,
// 0.10 s on the vertical force, whose touch-down noise between 5 and 20 Hz does not repeat
// exactly from cycle to cycle (its RMS about the mean at 0.5 m/s: 0.52 N with 0.04 s, 0.25 N
// with 0.10 s). Longer floors cost compensation: `braver run drag` pitch RMS (at mu = 0.05) 0.862 deg with
// 0.04 s, 0.858 with 0.06 s, 0.895 with 0.08 s, 1.199 with 0.12 s (the fed-back lag feeds a
// pitch oscillation); shorter ones do not help it (0.856 with 0.01-0.02 s) and raise the floor.
//
// The learning rate mu = 0.3 (the table's time constant T / mu = 1.3 s) with the innovation
// clipped to 3 sigma (gait_noise_canceller.h). Unclipped, a table that learns faster echoes a
// one-off disturbance more: a 60 N, 0.1 s push enters it at mu times its detrended size and is
// subtracted one cycle later, the estimate's minimum 0.35-0.55 s after the push start -5.3 N at
// mu = 0.05 and -14.9 N at mu = 0.3; clipped at mu = 0.3: -1.7 N. The faster table learns the
// cart's gait-periodic pull in `braver run drag`: pitch RMS (deg) at 0.1 / 0.05 / 0.15 m/s
// 0.845 / 0.876 / 0.817 with mu = 0.3 clipped, 0.846 / 0.875 / 0.817 unclipped, 0.862 / 0.886 /
// 0.824 at mu = 0.05 (mu = 0.15: 0.852 at 0.1 m/s), the proposed estimator 0.849 / 1.505 / 0.821.
// The cost: the noise floor 0.14 N (0.10 N unclipped, 0.14 N at mu = 0.05), the Fig. 5 sines
// 0.53 N / 0.17 N m (0.52 / 0.16 at 0.05), eq. 32 MSE 0.615 (N m)^2 (3 seeds; 0.590 at 0.05).
//
// Method chosen, and the alternatives measured (offline, on the raw estimates f_ext_raw and
// tau_ext_raw of `run walk --maf off` logs, the same walks; RMSE after 2 s of the noiseless
// Fig. 5 sines, 10 N force / 2.5 N m torque; the vertical force's RMS about its mean at
// 0.5 m/s without disturbance; the 60 N push's centroid delay; the eq. 32 torque MSE; these
// comparisons were made with the planned-or-loaded front end, before the change above):
//  - chosen: a gait-phase-indexed table of the periodic component, learnt over cycles (detrended
//    by one cycle's centred mean, so that a slow disturbance does not enter it) and subtracted,
//    after a short moving average whose length follows the gyro noise: then 0.57 N / 0.18 N m,
//    vertical 0.25 N, push +0.007 s, eq. 32 MSE 1.50 (N m)^2 (10 seeds; 1.61 for eq. 18). With
//    every leg kept, T1 = 0.20 s and mu = 0.3 clipped (closed loop, `braver run walk` / `run
//    observers`): 0.53 N / 0.17 N m, push +0.016 s, eq. 32 MSE 0.615 (N m)^2 (3 seeds).
//  - a Kalman filter with the disturbance as a random walk plus 10 or 20 oscillators at the
//    gait harmonics (steady-state gain): its random walk makes the disturbance path a
//    first-order low-pass, so it trades lag against noise like one: 1.13 N / 0.32 N m with a
//    0.38 N (10 harmonics) or 0.25 N (20) vertical floor and a +0.024 s push, or 0.71 N with a
//    1.09 N floor, or a 0.15 N floor at 2.65 N with the push +0.114 s late; under eq. 32 noise
//    3.09 (N m)^2 at each of three tunings (3 seeds), 1.9 x eq. 18's.
//  - a comb notch (the same subtraction indexed by sample delay N = T / dt, a fixed rate, no
//    start-up mean, no detrend), after the same 0.04 s average: 0.67 N / 0.20 N m with a 0.67 N
//    vertical floor at rate 0.05, 0.91 N / 0.28 N m and 0.38 N at rate 0.2 (the chosen stage
//    with 0.04 s: 0.52 N).
//  - a first-order low-pass alone: it leaves the periodic noise, 0.88 N / 0.30 N m at 10 Hz with
//    a 1.39 N vertical floor (0.91 N at 5 Hz).
#include <Eigen/Core>
#include <memory>
#include <string>

#include "systems/estimators/estimator_front_end.h"
#include "systems/estimators/gait_noise_canceller.h"
#include "systems/framework/diagram.h"

namespace braver {

struct LowLagEstimatorConfig : EstimatorFrontEndConfig {
  LowLagEstimatorConfig() { forces.contact = ContactPolicy::kAllLegs; }  // every leg's force (above)
  double gait_cycle_s = 0.4;  // T, s: the gait cycle (GaitConfig::cycle_s of the controller)
  Eigen::Vector3d force_smoothing_s{0.04, 0.04, 0.10};   // T0 per axis (x, y, z), s
  Eigen::Vector3d torque_smoothing_s{0.04, 0.04, 0.04};  // T0 per axis, s
  double noise_smoothing_s = 0.20;  // T1, s: the smoothing at sigma_omega = 1 rad/s
  double learning_rate = 0.3;       // mu: the tables' forgetting rate per cycle (T / mu = 1.3 s)
  double clip = 3.0;                // C: the tables' innovations clipped to +-C sigma (0: off)
};

// T_s per axis from the rule above (floors, T1 and kf.gyro_noise of `config`).
Eigen::Vector3d LowLagSmoothing(const Eigen::Vector3d& floors, const LowLagEstimatorConfig& config);
// The configurations of the two GaitNoiseCanceller blocks (force, torque) the diagram uses.
struct LowLagStageConfigs {
  GaitNoiseCancellerConfig force, torque;
};
LowLagStageConfigs LowLagStage(const LowLagEstimatorConfig& config);

// Exported ports: those of BuildDisturbanceEstimator (f_ext, tau_ext, wrench, f_ext_raw,
// tau_ext_raw, forces, contact, omega_dot, omega and the health outputs; inputs model, tau, gait,
// imu). InputError from the blocks for a bad configuration (naming the block and parameter).
std::unique_ptr<Diagram> BuildLowLagEstimator(const LowLagEstimatorConfig& config = {},
                                              const std::string& name = "low_lag_estimator");

}  // namespace braver
