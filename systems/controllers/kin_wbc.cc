#include "systems/controllers/kin_wbc.h"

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
  Vector12d dq = Vector12d::Zero(), qdot = Vector12d::Zero();
  Matrix12d N = Matrix12d::Identity();
  TaskInverse Jinv;
  for (int i = 0; i < n; ++i) {
    const Task& t = tasks[i];
    if (t.J.rows() == 0) continue;
    const TaskJacobian Jpre = t.J * N;
    DampedPseudoInverse(Jpre, gains_.damping, &Jinv);
    const TaskVector e = i == 0 ? TaskVector(TaskVector::Zero(t.J.rows())) : t.error;
    const TaskVector xd = i == 0 ? TaskVector(TaskVector::Zero(t.J.rows())) : t.xd;
    dq += Jinv * (e - t.J * dq);
    qdot += Jinv * (xd - t.J * qdot);
    TruncatedPseudoInverse(Jpre, 1e-9, &Jinv);  // exact projector for N
    N = N * (Matrix12d::Identity() - Jinv * Jpre);
  }
  const Eigen::Matrix<double, 13, 1> q = m.q();
  out->q = q.tail<6>() + dq.tail<6>().cwiseMax(-max_step_).cwiseMin(max_step_);
  out->qd = qdot.tail<6>();
}

}  // namespace braver
