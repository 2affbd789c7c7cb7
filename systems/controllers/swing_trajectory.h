#pragma once
// SwingTrajectory: the swing-foot reference p^d, p_dot^d, p_ddot^d of Fig. 2, from lift-off
// p0 to the (latest) touch-down target p1 over the swing duration T_sw, with s in [0, 1] the
// swing progress and b(s) = 10 s^3 - 15 s^4 + 6 s^5 the quintic blend (zero velocity and
// acceleration at both ends):
//   horizontal: p_xy = p0 + (p1 - p0) b(s)
//   vertical, two quintic pieces through the apex z_a = max(z0, z1) + h:
//     s < 1/2:  z = z0 + (z_a - z0) b(2 s)        s >= 1/2:  z = z_a + (z1 - z_a) b(2 s - 1)
// Velocities and accelerations are the time derivatives (ds/dt = 1 / T_sw). The target p1 may
// move during the swing (foot placement uses the latest state); the curve follows it.
//
// Ports: inputs gait GaitState, targets FootTargets; output reference SwingReference.
// Parameter: lift height h (m).
#include <string>

#include "systems/controllers/controller_types.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

class SwingTrajectory final : public System {
 public:
  SwingTrajectory(std::string name, double lift_height_m, double period_s);
  std::string kind() const override { return "SwingTrajectory"; }
  InputPort<GaitState> gait() const { return gait_; }
  InputPort<FootTargets> targets() const { return targets_; }
  OutputPort<SwingReference> reference() const { return reference_; }
  // One leg's reference at swing progress s in [0, 1] of a swing lasting T (s).
  static void Evaluate(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double h, double s, double T,
                       Eigen::Vector3d* p, Eigen::Vector3d* v, Eigen::Vector3d* a);

 private:
  void CalcReference(const Context& ctx, SwingReference* out) const;
  double h_;
  InputPort<GaitState> gait_;
  InputPort<FootTargets> targets_;
  OutputPort<SwingReference> reference_;
};

}  // namespace braver
