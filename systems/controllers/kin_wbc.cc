#include "systems/controllers/kin_wbc.h"

#include "systems/controllers/task_hierarchy.h"

namespace braver {

KinWbc::KinWbc(std::string name, const TaskGains& gains, double max_step_rad, double period_s)
    : System(std::move(name)), gains_(gains), max_step_(max_step_rad) {
  if (!(max_step_rad > 0.0)) throw InputError("KinWBC: max_step must be > 0 rad");
  DeclarePeriod(period_s);
  model_ = DeclareInput<ModelView>("model");
  gait_ = DeclareInput<GaitState>("gait");
  body_ = DeclareInput<BodyReference>("body");
  swing_ = DeclareInput<SwingReference>("swing");
  reference_ = DeclareOutput<JointReference>("reference", "rad", &KinWbc::CalcReference, AllInputs(*this));
}

void KinWbc::CalcReference(const Context& ctx, JointReference* out) const {
  const RobotModel& m = *ctx.input(model_).model;
  Task tasks[4];
  const int n = FillTasks(m, ctx.input(gait_), ctx.input(body_), ctx.input(swing_), gains_, tasks);
  Vector12d dq, qdot;
  TaskHierarchy::Kinematics(tasks, n, gains_.damping, &dq, &qdot);
  const Eigen::Matrix<double, 13, 1> q = m.q();
  out->q = q.tail<6>() + dq.tail<6>().cwiseMax(-max_step_).cwiseMin(max_step_);
  out->qd = qdot.tail<6>();
}

}  // namespace braver
