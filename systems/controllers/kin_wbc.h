#pragma once
// KinWBC: the joint references q^d and q_dot^d of eq. 31 by prioritized kinematic inverse
// kinematics over the same tasks as the WholeBodyPlanner (stance feet, orientation, CoM, swing
// foot), with damped pseudo-inverses:
//   N_0 = I;  for each task i:  J_pre = J_i N_{i-1}
//     dq_i    = dq_{i-1} + J_pre^+ (e_i   - J_i dq_{i-1})      (e_i: task position error; 0 for contacts)
//     qdot_i  = qdot_{i-1} + J_pre^+ (xd_i - J_i qdot_{i-1})   (xd_i: task velocity; 0 for contacts)
//     N_i     = N_{i-1} (I - J_pre^+ J_pre)
//   q^d = q_joints + dq_joints,  q_dot^d = qdot_joints
// (the joint rows of the 12-vectors). The position correction is clamped to max_step rad per
// joint so that a large task error cannot command a jump.
//
// Ports: inputs model ModelView, gait GaitState, body BodyReference, swing SwingReference;
//        output reference JointReference.
#include <string>

#include "systems/controllers/whole_body_planner.h"

namespace braver {

class KinWbc final : public System {
 public:
  KinWbc(std::string name, const TaskGains& gains, double max_step_rad, double period_s);
  std::string kind() const override { return "KinWBC"; }
  InputPort<ModelView> model() const { return model_; }
  InputPort<GaitState> gait() const { return gait_; }
  InputPort<BodyReference> body() const { return body_; }
  InputPort<SwingReference> swing() const { return swing_; }
  OutputPort<JointReference> reference() const { return reference_; }

 private:
  void CalcReference(const Context& ctx, JointReference* out) const;
  TaskGains gains_;
  double max_step_;
  InputPort<ModelView> model_;
  InputPort<GaitState> gait_;
  InputPort<BodyReference> body_;
  InputPort<SwingReference> swing_;
  OutputPort<JointReference> reference_;
};

}  // namespace braver
