#include "systems/controllers/whole_body_planner.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "systems/controllers/spd_inverse.h"
#include "systems/controllers/task_hierarchy.h"
#include "systems/controllers/trunk_planner.h"

namespace braver {

int FillTasks(const RobotModel& m, const GaitState& g, const BodyReference& body, const SwingReference& swing,
              const TaskGains& k, Task tasks[4]) {
  const Eigen::Matrix<double, 12, 1> v = m.v();
  // 1. Stance feet.
  int rows = 0;
  for (int i = 0; i < kNumLegs; ++i) rows += g.stance[i] ? 3 : 0;
  tasks[0].Resize(rows);
  int r = 0;
  for (int i = 0; i < kNumLegs; ++i) {
    if (!g.stance[i]) continue;
    tasks[0].J.middleRows(r, 3) = m.foot_jacobian(i);
    tasks[0].Jdot_v.segment(r, 3) = m.foot_jacobian_dot_v(i);
    r += 3;
  }
  // 2. Body orientation.
  tasks[1].Resize(3);
  tasks[1].J.leftCols<3>().setIdentity();
  const Eigen::Vector3d w = v.head<3>();
  tasks[1].error = RotationError(body.rotation, m.torso_rotation());
  tasks[1].xd = body.omega;
  tasks[1].xdd = k.kp_rot.cwiseProduct(tasks[1].error) + k.kd_rot.cwiseProduct(body.omega - w);
  // 3. CoM position.
  tasks[2].Resize(3);
  tasks[2].J = m.com_jacobian();
  tasks[2].error = body.com - m.com_position();
  tasks[2].xd = body.com_vel;
  tasks[2].xdd = k.kp_com.cwiseProduct(tasks[2].error) + k.kd_com.cwiseProduct(body.com_vel - m.com_velocity());
  if (!body.com_acc.isZero(0.0)) tasks[2].xdd += body.com_acc;  // the start's sway (trunk_planner.h)
  // 4. Swing feet, gains scheduled on the commanded speed (exactly kp_swing, kd_swing for u = 0).
  const double u = SwingGainBlend(k, body.com_vel.head<2>().norm());
  Eigen::Vector3d kp = k.kp_swing, kd = k.kd_swing;
  if (u > 0.0) {
    kp += u * (k.kp_swing_fast - k.kp_swing);
    kd += u * (k.kd_swing_fast - k.kd_swing);
  }
  rows = 0;
  for (int i = 0; i < kNumLegs; ++i) rows += g.stance[i] ? 0 : 3;
  if (rows == 0) return 3;
  tasks[3].Resize(rows);
  r = 0;
  for (int i = 0; i < kNumLegs; ++i) {
    if (g.stance[i]) continue;
    const Eigen::Vector3d p = m.foot_position(i);
    const Eigen::Vector3d pd = m.foot_jacobian(i) * v;
    tasks[3].J.middleRows(r, 3) = m.foot_jacobian(i);
    tasks[3].Jdot_v.segment(r, 3) = m.foot_jacobian_dot_v(i);
    tasks[3].error.segment(r, 3) = swing.p[i] - p;
    tasks[3].xd.segment(r, 3) = swing.v[i];
    tasks[3].xdd.segment(r, 3) =
        swing.a[i] + kp.cwiseProduct(swing.p[i] - p) + kd.cwiseProduct(swing.v[i] - pd);
    r += 3;
  }
  return 4;
}

double SwingGainBlend(const TaskGains& k, double speed) {
  return std::clamp((speed - k.swing_fast_from) / (k.swing_fast_to - k.swing_fast_from), 0.0, 1.0);
}

void CheckSwingSchedule(const TaskGains& k) {
  const auto str = [](double x) {
    std::ostringstream o;
    o << x;
    return o.str();
  };
  for (int i = 0; i < 3; ++i) {
    if (!(k.kp_swing_fast(i) >= 0.0 && std::isfinite(k.kp_swing_fast(i)))) {
      throw InputError("kp_swing_fast must be finite and >= 0 (1/s^2), got " + str(k.kp_swing_fast(i)) + " (entry " + std::to_string(i) + ")");
    }
    if (!(k.kd_swing_fast(i) >= 0.0 && std::isfinite(k.kd_swing_fast(i)))) {
      throw InputError("kd_swing_fast must be finite and >= 0 (1/s), got " + str(k.kd_swing_fast(i)) + " (entry " + std::to_string(i) + ")");
    }
  }
  if (!(k.swing_fast_from >= 0.0 && std::isfinite(k.swing_fast_from))) {
    throw InputError("swing_fast_from must be finite and >= 0 m/s, got " + str(k.swing_fast_from));
  }
  if (!(k.swing_fast_to > k.swing_fast_from && std::isfinite(k.swing_fast_to))) {
    throw InputError("swing_fast_to must be finite and > swing_fast_from (" + str(k.swing_fast_from) + " m/s), got " + str(k.swing_fast_to));
  }
}

WholeBodyPlanner::WholeBodyPlanner(std::string name, const TaskGains& gains, double period_s)
    : System(std::move(name)), gains_(gains) {
  CheckSwingSchedule(gains);
  DeclarePeriod(period_s);
  model_ = DeclareInput<ModelView>("model");
  gait_ = DeclareInput<GaitState>("gait");
  body_ = DeclareInput<BodyReference>("body");
  swing_ = DeclareInput<SwingReference>("swing");
  qdd_ = DeclareOutput<Vector12d>("qdd", "rad/s^2", &WholeBodyPlanner::CalcQdd, AllInputs(*this));
}

void WholeBodyPlanner::CalcQdd(const Context& ctx, Vector12d* out) const {
  const RobotModel& m = *ctx.input(model_).model;
  Task tasks[4];
  const int n = FillTasks(m, ctx.input(gait_), ctx.input(body_), ctx.input(swing_), gains_, tasks);
  const Matrix12d M = m.mass_matrix();
  Matrix12d Minv;
  if (ControllerReferencePath() || !SpdInverse<12>(M, &Minv)) Minv = M.llt().solve(Matrix12d::Identity());
  const Vector12d qdd = TaskHierarchy::Accelerations(tasks, n, Minv, gains_.damping);
  *out = qdd;
}

}  // namespace braver
