#pragma once
// JointPdHold: a joint-space PD that holds a fixed posture (the drop test's stance hold; no
// gravity compensation, no contact model: the plain servo of a position-controlled actuator).
//
//   tau_i = clamp(Kp_i (q_ref,i - q_i) - Kd_i qd_i, -tau_max,i, +tau_max,i)
//
// with q, qd the measured joint angles and rates (JointSample, from the joint encoders).
// Default gains (60 N m/rad, 1 N m s/rad) are chosen for BRAVER sampled at 2 ms: with the feet on
// the ground Kd = 2 N m s/rad already makes the light shanks oscillate at this rate (the sampled
// derivative term nears its stability limit) and Kd = 4 is unstable.
//
// Ports:
//   input  joints  JointSample  measured q (rad), qd (rad/s), q order
//   output tau     Vector<6>    joint torques (N m), q order; direct feedthrough from `joints`
// Parameters (JointPdHoldConfig): q_ref (rad), kp (N m/rad), kd (N m s/rad), tau_max (N m), period (s).
#include <string>

#include <Eigen/Core>

#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/sensors/joint_sample.h"

namespace braver {

struct JointPdHoldConfig {
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  // braver.md's nominal stance: abad 0, hip -0.7, knee 1.3 rad on both legs.
  Vector6 q_ref = (Vector6() << 0.0, -0.7, 1.3, 0.0, -0.7, 1.3).finished();
  Vector6 kp = Vector6::Constant(60.0);      // N m/rad
  Vector6 kd = Vector6::Constant(1.0);       // N m s/rad
  Vector6 tau_max = Vector6::Constant(40.0);  // N m (BRAVER's effort limit)
  double period_s = 2e-3;                    // s
};

class JointPdHold final : public System {
 public:
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  // Throws InputError naming the parameter if one is out of range.
  JointPdHold(std::string name, const JointPdHoldConfig& config = JointPdHoldConfig());
  std::string kind() const override { return "JointPdHold"; }
  const JointPdHoldConfig& config() const { return config_; }

  InputPort<JointSample> joints() const { return joints_; }
  OutputPort<Vector6> tau() const { return tau_; }

 private:
  void CalcTau(const Context& ctx, Vector6* tau) const;

  JointPdHoldConfig config_;
  InputPort<JointSample> joints_;
  OutputPort<Vector6> tau_;
};

}  // namespace braver
