#pragma once
// JointFeedback: the joint-level output stage of eqs. 30-31,
//   tau* = tau^cmd + Kp^f (q^d - q) + Kd^f (q_dot^d - q_dot),  tau_min <= tau* <= tau_max,
// with per-leg gains for stance and swing legs (a stance leg is mostly torque controlled, a
// swing leg mostly position controlled) and the joint effort limits of the URDF. Non-finite
// inputs never reach the output: the last finite tau* is held and counted.
//
// Ports: inputs command JointCommand (tau^cmd), reference JointReference (q^d, q_dot^d),
//        state RobotState (q, q_dot), gait GaitState; output tau Vector<6> (N m).
#include <string>

#include "systems/controllers/controller_types.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

struct JointFeedbackConfig {
  Eigen::Vector3d kp_stance{20.0, 20.0, 20.0};  // N m/rad (abad, hip, knee)
  Eigen::Vector3d kd_stance{0.8, 0.8, 0.8};     // N m s/rad
  Eigen::Vector3d kp_swing{60.0, 60.0, 60.0};
  // N m s/rad. Low on purpose: a swing foot that meets the ground early is pinned by the stiff
  // contact, and with 1.5 the sampled D term (2 ms) chattered at +-40 N m between ticks and
  // bounced the robot into the air after large push-recovery steps.
  Eigen::Vector3d kd_swing{0.5, 0.5, 0.5};
};

class JointFeedback final : public System {
 public:
  JointFeedback(std::string name, const JointFeedbackConfig& config, const Vector6d& effort_limits, double period_s);
  std::string kind() const override { return "JointFeedback"; }
  InputPort<JointCommand> command() const { return command_; }
  InputPort<JointReference> reference() const { return reference_; }
  InputPort<RobotState> state() const { return state_; }
  InputPort<GaitState> gait() const { return gait_; }
  OutputPort<Vector6d> tau() const { return tau_; }
  OutputPort<double> faults() const { return faults_; }
  void Update(Context& ctx) const override;

 private:
  struct Memory {
    Vector6d last = Vector6d::Zero();
    double faults = 0;
  };
  void CalcTau(const Context& ctx, Vector6d* out) const;
  void CalcFaults(const Context& ctx, double* out) const;

  JointFeedbackConfig config_;
  Vector6d limits_;
  InputPort<JointCommand> command_;
  InputPort<JointReference> reference_;
  InputPort<RobotState> state_;
  InputPort<GaitState> gait_;
  OutputPort<Vector6d> tau_;
  OutputPort<double> faults_;
  StateIndex<Memory> memory_;
};

}  // namespace braver
