#pragma once
// SwingTrajectory: the swing-foot reference p^d, p_dot^d, p_ddot^d of Fig. 2, from lift-off
// p0 to the (latest) touch-down target p1 over the swing duration T_sw, with s in [0, 1] the
// swing progress and b(s) = 10 s^3 - 15 s^4 + 6 s^5 the quintic blend (zero velocity and
// acceleration at both ends):
//   horizontal: p_xy = p0 + (p1 - p0) b(min(s / l, 1))      l in (0, 1]: the horizontal lead
//   vertical, two quintic pieces through the apex z_a = max(z0, z1) + h:
//     s < 1/2:  z = z0 + (z_a - z0) b(2 s)        s >= 1/2:  z = z_a + (z1 - z_a) b(2 s - 1)
// Velocities and accelerations are the time derivatives (ds/dt = 1 / T_sw). The target p1 may
// move during the swing (foot placement uses the latest state); the curve follows it.
// Horizontal lead (long steps): the foot reaches p1 horizontally at s = l and comes down over
// it. With l = 1 (the paper's plain quintic) a long, fast swing lags its reference and touches
// down early, short of its target: at 0.8 m/s (steps of 0.4 m in 0.18 s, foot speeds above
// 4 m/s) it touched the ground at 76 % of the swing, 5-11 cm short, and the walk fell in 2.1 s.
// l falls linearly with the horizontal distance D = |p1 - p0|_xy:
//   l = 1 - (1 - lead_min) clamp((D - lead_from) / (lead_to - lead_from), 0, 1)
// so short steps (walking at <= 0.3 m/s: D <= 0.12 m) keep the plain quintic. Off by default
// (lead_min 1): measured with lead_min 0.7-0.85, it lets a 10 N forward load from t = 0 start
// uncompensated at 0 m/s and a 1.0 m/s ramp walk (0.8 falls without it), but the faster
// horizontal swing (accelerations / l^2) shakes the underactuated stance: the -10 N backward and
// lateral loads from t = 0 under compensation then fall at 0.8-1.1 s (without the lead they walk).
//
// Ports: inputs gait GaitState, targets FootTargets; output reference SwingReference.
// Parameters: lift height h (m), SwingLeadConfig.
#include <string>

#include "systems/controllers/controller_types.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

struct SwingLeadConfig {
  double lead_min = 1.0;   // (-), the lead l of the longest steps, in (0, 1]; 1: off (the default)
  double lead_from = 0.12; // m, steps up to this horizontal distance keep l = 1
  double lead_to = 0.24;   // m, steps from this distance on get l = lead_min
};

class SwingTrajectory final : public System {
 public:
  SwingTrajectory(std::string name, double lift_height_m, double period_s, const SwingLeadConfig& lead = {});
  std::string kind() const override { return "SwingTrajectory"; }
  InputPort<GaitState> gait() const { return gait_; }
  InputPort<FootTargets> targets() const { return targets_; }
  OutputPort<SwingReference> reference() const { return reference_; }
  // One leg's reference at swing progress s in [0, 1] of a swing lasting T (s), horizontal lead l.
  static void Evaluate(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double h, double s, double T,
                       Eigen::Vector3d* p, Eigen::Vector3d* v, Eigen::Vector3d* a, double lead = 1.0);
  // The lead l for a step of horizontal distance D (m).
  static double Lead(const SwingLeadConfig& c, double distance_m);

 private:
  void CalcReference(const Context& ctx, SwingReference* out) const;
  double h_;
  SwingLeadConfig lead_;
  InputPort<GaitState> gait_;
  InputPort<FootTargets> targets_;
  OutputPort<SwingReference> reference_;
};

}  // namespace braver
