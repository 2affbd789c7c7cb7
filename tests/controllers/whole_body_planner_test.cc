#include "systems/controllers/whole_body_planner.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <memory>

#include "systems/controllers/trunk_planner.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/controllers/controller_test_util.h"

namespace braver {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;
using test::kPeriod;
using test::ValueSource;

constexpr int kLeft = 0, kRight = 1;

// A random-ish walking state: tilted, turning, moving, joints away from the nominal stance.
RobotState WalkingState(const Vector6d& joints = (Vector6d() << 0.05, -0.6, 1.2, -0.08, -0.85, 1.45).finished()) {
  Vector12d v;
  v << 0.2, -0.3, 0.1,    // omega, world
      0.25, -0.05, 0.08,  // torso origin velocity
      0.4, -1.2, 0.9, -0.3, 0.8, -1.1;
  return test::MakeState(joints, test::Rpy(0.04, -0.06, 0.3), v, Vector2d(0.1, -0.05));
}

GaitState SingleSupport(int swing, double progress = 0.4) {
  GaitState g;
  g.walking = true;
  g.stance[swing] = false;
  g.swing_progress[swing] = progress;
  g.stance_progress[swing] = 1.0;
  g.stance_progress[1 - swing] = 0.5;
  return g;
}

struct Harness {
  RobotState state;
  GaitState gait;
  BodyReference body;
  SwingReference swing;
  TaskGains gains;
  RobotModel model{test::BraverUrdf()};
  std::unique_ptr<Diagram> diagram;
  std::unique_ptr<Simulator> sim;
  WholeBodyPlanner* wbp = nullptr;

  explicit Harness(const RobotState& s, const TaskGains& g = {}) : state(s), gains(g) {
    test::UpdateModel(&model, state);
    // References near the current state (a feasible, moderate command).
    body.com = model.com_position() + Vector3d(0.01, -0.005, 0.008);
    body.com_vel = Vector3d(0.2, 0.0, 0.0);
    body.rotation = Eigen::AngleAxisd(0.32, Vector3d::UnitZ()).toRotationMatrix();
    body.omega = Vector3d(0, 0, 0.1);
    for (int i = 0; i < 2; ++i) {
      swing.p[i] = model.foot_position(i) + Vector3d(0.01, 0.0, 0.012);
      swing.v[i] = Vector3d(0.5, 0.0, 0.2);
      swing.a[i] = Vector3d(-2.0, 0.5, 3.0);
    }
    DiagramBuilder b("d");
    auto& xs = b.Add<ValueSource<RobotState>>("state", &state);
    auto& gs = b.Add<ValueSource<GaitState>>("gait", &gait);
    auto& bs = b.Add<ValueSource<BodyReference>>("body", &body);
    auto& ss = b.Add<ValueSource<SwingReference>>("swing", &swing);
    auto& rm = b.Add<RobotModelBlock>("model", test::Prototype(), kPeriod);
    wbp = &b.Add<WholeBodyPlanner>("wbp", gains, kPeriod);
    b.Connect(xs.y(), rm.state());
    b.Connect(rm.model(), wbp->model());
    b.Connect(gs.y(), wbp->gait());
    b.Connect(bs.y(), wbp->body());
    b.Connect(ss.y(), wbp->swing());
    diagram = b.Build();
    sim = std::make_unique<Simulator>(*diagram);
  }
  Vector12d Qdd() {
    test::UpdateModel(&model, state);
    sim->Initialize();
    return sim->context().Get(wbp->qdd());
  }
  Vector12d v() const { return state.v; }

  // The commanded task accelerations, from the documented task definitions.
  Vector3d OrientationCommand() const {
    const Eigen::AngleAxisd e(Matrix3d(body.rotation * model.torso_rotation().transpose()));
    return gains.kp_rot.cwiseProduct(e.angle() * e.axis()) + gains.kd_rot.cwiseProduct(body.omega - state.v.head<3>());
  }
  Vector3d ComCommand() const {
    return gains.kp_com.cwiseProduct(body.com - model.com_position()) +
           gains.kd_com.cwiseProduct(body.com_vel - model.com_velocity());
  }
  Vector3d SwingCommand(int i) const { return SwingCommand(i, gains.kp_swing, gains.kd_swing); }
  Vector3d SwingCommand(int i, const Vector3d& kp, const Vector3d& kd) const {
    const Vector3d pd = model.foot_jacobian(i) * state.v;
    return swing.a[i] + kp.cwiseProduct(swing.p[i] - model.foot_position(i)) + kd.cwiseProduct(swing.v[i] - pd);
  }
  Vector3d FootAcceleration(int i, const Vector12d& qdd) const {
    return model.foot_jacobian(i) * qdd + model.foot_jacobian_dot_v(i);
  }
};

// Double support: 6 contact rows + 3 orientation + 3 CoM = 12 = nv, so every task is met.
TEST(WholeBodyPlanner, DoubleSupportAchievesEveryTask) {
  Harness h(WalkingState());
  const Vector12d qdd = h.Qdd();
  ASSERT_TRUE(qdd.allFinite());
  for (int i = 0; i < 2; ++i) {
    const double scale = h.model.foot_jacobian_dot_v(i).norm() + 1.0;
    EXPECT_LT(h.FootAcceleration(i, qdd).norm(), 1e-5 * scale)
        << "stance foot " << i << ": " << h.FootAcceleration(i, qdd).transpose();
  }
  const Vector3d wd = h.OrientationCommand(), cd = h.ComCommand();
  EXPECT_LT((qdd.head<3>() - wd).norm(), 1e-3 * wd.norm()) << qdd.head<3>().transpose() << " vs " << wd.transpose();
  const Vector3d com_acc = h.model.com_jacobian() * qdd;  // J_com_dot v neglected (header)
  EXPECT_LT((com_acc - cd).norm(), 1e-3 * cd.norm()) << com_acc.transpose() << " vs " << cd.transpose();
}

// Single support: 3 contact + 3 orientation + 3 CoM + 3 swing = 12 = nv.
TEST(WholeBodyPlanner, SingleSupportAchievesEveryTask) {
  for (int swing : {kLeft, kRight}) {
    Harness h(WalkingState());
    h.gait = SingleSupport(swing);
    const Vector12d qdd = h.Qdd();
    ASSERT_TRUE(qdd.allFinite());
    const int st = 1 - swing;
    EXPECT_LT(h.FootAcceleration(st, qdd).norm(), 1e-5 * (1.0 + h.model.foot_jacobian_dot_v(st).norm()));
    const Vector3d wd = h.OrientationCommand(), cd = h.ComCommand(), sd = h.SwingCommand(swing);
    EXPECT_LT((qdd.head<3>() - wd).norm(), 1e-3 * wd.norm()) << swing;
    EXPECT_LT((h.model.com_jacobian() * qdd - cd).norm(), 1e-3 * cd.norm()) << swing;
    EXPECT_LT((h.FootAcceleration(swing, qdd) - sd).norm(), 1e-3 * sd.norm())
        << swing << ": " << h.FootAcceleration(swing, qdd).transpose() << " vs " << sd.transpose();
  }
}

// Priority: an infeasible lower task does not disturb the higher ones. With straight legs in
// double support the hips cannot rise (leg length fixed to first order), so the CoM cannot
// accelerate vertically; the planner must still keep the feet fixed and meet the orientation task.
// BUG: with the damped inverse J^{M+} = M^-1 J' (J M^-1 J' + lambda^2 I)^-1 used for both the
// command and the projector, N_i is only approximately dynamically consistent (J_1 M^-1 N_1' =
// O(lambda^2)), and the singular CoM level multiplies that leak by (lambda^2)^-1: the stance feet
// get 3 m/s^2 and the orientation task is off by 6 rad/s^2. A thresholded (truncated eigen-
// decomposition) inverse of J M^-1 J' gives 1e-14 here and the same result as now away from
// singularities. (The knee's URDF lower limit, 0.5 rad, keeps BRAVER away from this pose; the
// leak is 5e-6 m/s^2 at 0.5 rad, 1e-3 at 0.03 rad.)
TEST(WholeBodyPlanner, InfeasibleLowerTaskDoesNotDisturbHigherOnes) {
  Vector6d straight;
  straight << 0.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  RobotState s = test::MakeState(straight);
  s.v.setZero();
  Harness h(s);
  h.body.rotation = Eigen::AngleAxisd(0.02, Vector3d::UnitZ()).toRotationMatrix();
  h.body.omega.setZero();
  h.body.com_vel.setZero();
  h.body.com = h.model.com_position() + Vector3d(0.0, 0.0, 0.02);  // asks for a vertical acceleration of 6 m/s^2
  const Vector12d qdd = h.Qdd();
  ASSERT_TRUE(qdd.allFinite());
  for (int i = 0; i < 2; ++i) EXPECT_LT(h.FootAcceleration(i, qdd).norm(), 1e-6) << i;
  const Vector3d wd = h.OrientationCommand();
  EXPECT_LT((qdd.head<3>() - wd).norm(), 1e-3 * wd.norm()) << qdd.head<3>().transpose() << " vs " << wd.transpose();
  const Vector3d com_acc = h.model.com_jacobian() * qdd;
  EXPECT_LT(std::abs(com_acc.z()), 0.1 * h.ComCommand().z()) << com_acc.transpose();
  // The accelerations stay bounded (damping): no blow-up along the singular direction.
  EXPECT_LT(qdd.norm(), 1e3);
}

// The hierarchy's output equals the documented recursion computed here with plain dense
// algebra (a second implementation from the header's equations).
TEST(WholeBodyPlanner, MatchesTheDocumentedRecursion) {
  Harness h(WalkingState());
  h.gait = SingleSupport(kLeft);
  const Vector12d qdd = h.Qdd();
  const RobotModel& m = h.model;
  const Eigen::MatrixXd M = m.mass_matrix(), Minv = M.inverse();
  const double l2 = h.gains.damping * h.gains.damping;
  auto dci = [&](const Eigen::MatrixXd& J) {
    return Eigen::MatrixXd(Minv * J.transpose() *
                           (J * Minv * J.transpose() + l2 * Eigen::MatrixXd::Identity(J.rows(), J.rows())).inverse());
  };
  // The projectors use the undamped (exact) inverse (header: truncated inverses for N).
  auto exact = [&](const Eigen::MatrixXd& J) {
    return Eigen::MatrixXd(Minv * J.transpose() * (J * Minv * J.transpose()).completeOrthogonalDecomposition().pseudoInverse());
  };
  Eigen::MatrixXd Jo = Eigen::MatrixXd::Zero(3, 12);
  Jo.leftCols(3).setIdentity();
  const Eigen::MatrixXd Js[4] = {m.foot_jacobian(kRight), Jo, m.com_jacobian(), m.foot_jacobian(kLeft)};
  const Eigen::VectorXd rhs[4] = {-m.foot_jacobian_dot_v(kRight), h.OrientationCommand(), h.ComCommand(),
                                  h.SwingCommand(kLeft) - m.foot_jacobian_dot_v(kLeft)};
  Eigen::VectorXd x = Eigen::VectorXd::Zero(12);
  Eigen::MatrixXd N = Eigen::MatrixXd::Identity(12, 12);
  for (int i = 0; i < 4; ++i) {
    const Eigen::MatrixXd Jpre = Js[i] * N, Jinv = dci(Jpre);
    x += Jinv * (rhs[i] - Js[i] * x);
    N = N * (Eigen::MatrixXd::Identity(12, 12) - exact(Jpre) * Jpre);
  }
  EXPECT_LT((qdd - x).norm(), 1e-8 * x.norm()) << qdd.transpose() << "\n" << x.transpose();
}

TEST(FillTasks, DimensionsAndContentsPerGait) {
  Harness h(WalkingState());
  const RobotModel& m = h.model;
  Task tasks[4];
  // Double support: contact (6 rows), orientation, CoM; no swing task.
  GaitState ds;
  ds.walking = true;
  int n = FillTasks(m, ds, h.body, h.swing, h.gains, tasks);
  EXPECT_EQ(n, 3);
  EXPECT_EQ(tasks[0].J.rows(), 6);
  EXPECT_LT((Eigen::MatrixXd(tasks[0].J.topRows(3)) - m.foot_jacobian(0)).norm(), 1e-15);
  EXPECT_LT((Eigen::MatrixXd(tasks[0].J.bottomRows(3)) - m.foot_jacobian(1)).norm(), 1e-15);
  EXPECT_LT((tasks[0].Jdot_v.tail<3>() - m.foot_jacobian_dot_v(1)).norm(), 1e-15);
  EXPECT_EQ(tasks[1].J.rows(), 3);
  Eigen::Matrix<double, 3, 12> Jo = Eigen::Matrix<double, 3, 12>::Zero();
  Jo.leftCols<3>().setIdentity();
  EXPECT_EQ((Eigen::Matrix<double, 3, 12>(tasks[1].J) - Jo).norm(), 0.0);
  EXPECT_LT((tasks[1].xdd - h.OrientationCommand()).norm(), 1e-12);
  EXPECT_EQ(tasks[2].J.rows(), 3);
  EXPECT_LT((Eigen::MatrixXd(tasks[2].J) - m.com_jacobian()).norm(), 1e-15);
  EXPECT_LT((tasks[2].xdd - h.ComCommand()).norm(), 1e-12);
  EXPECT_LT((tasks[2].error - (h.body.com - m.com_position())).norm(), 1e-15);
  EXPECT_LT((tasks[2].xd - h.body.com_vel).norm(), 1e-15);
  // Single support (right swings): contact 3 rows (left), a swing task of 3 rows (right).
  n = FillTasks(m, SingleSupport(kRight), h.body, h.swing, h.gains, tasks);
  EXPECT_EQ(n, 4);
  EXPECT_EQ(tasks[0].J.rows(), 3);
  EXPECT_LT((Eigen::MatrixXd(tasks[0].J) - m.foot_jacobian(kLeft)).norm(), 1e-15);
  EXPECT_EQ(tasks[3].J.rows(), 3);
  EXPECT_LT((Eigen::MatrixXd(tasks[3].J) - m.foot_jacobian(kRight)).norm(), 1e-15);
  EXPECT_LT((tasks[3].Jdot_v - m.foot_jacobian_dot_v(kRight)).norm(), 1e-15);
  EXPECT_LT((tasks[3].xdd - h.SwingCommand(kRight)).norm(), 1e-12);
  EXPECT_LT((tasks[3].error - (h.swing.p[kRight] - m.foot_position(kRight))).norm(), 1e-15);
  EXPECT_LT((tasks[3].xd - h.swing.v[kRight]).norm(), 1e-15);
}

// The swing gains' speed schedule: u = clamp((|v_d| - from) / (to - from), 0, 1) on the
// horizontal commanded speed, forward or backward alike.
TEST(SwingGainBlend, IsTheClampedLinearRampOfTheCommandedSpeed) {
  TaskGains g;
  g.swing_fast_from = 0.5;
  g.swing_fast_to = 1.0;
  EXPECT_EQ(SwingGainBlend(g, 0.0), 0.0);
  EXPECT_EQ(SwingGainBlend(g, 0.5), 0.0);
  EXPECT_NEAR(SwingGainBlend(g, 0.6), 0.2, 1e-15);
  EXPECT_NEAR(SwingGainBlend(g, 0.75), 0.5, 1e-15);
  EXPECT_EQ(SwingGainBlend(g, 1.0), 1.0);
  EXPECT_EQ(SwingGainBlend(g, 3.0), 1.0);
}

TEST(FillTasks, SwingGainsFollowTheCommandedSpeed) {
  Harness h(WalkingState());
  h.gains.kp_swing = Vector3d(900, 800, 700);
  h.gains.kd_swing = Vector3d(60, 50, 40);
  h.gains.kp_swing_fast = Vector3d(2500, 2000, 1500);
  h.gains.kd_swing_fast = Vector3d(100, 90, 80);
  Task tasks[4];
  // At or below swing_fast_from (0.5 m/s, here 0.3 forward and 0.4 sideways): kp_swing exactly.
  h.body.com_vel = Vector3d(0.3, -0.4, 0.0);
  ASSERT_EQ(FillTasks(h.model, SingleSupport(kRight), h.body, h.swing, h.gains, tasks), 4);
  EXPECT_EQ(Vector3d(tasks[3].xdd), h.SwingCommand(kRight));
  // Halfway (|v_d| = 0.75 backward): the mean of both gain sets.
  h.body.com_vel = Vector3d(-0.75, 0.0, 0.0);
  FillTasks(h.model, SingleSupport(kRight), h.body, h.swing, h.gains, tasks);
  const Vector3d kp_mid(1700, 1400, 1100), kd_mid(80, 70, 60);
  EXPECT_LT((tasks[3].xdd - h.SwingCommand(kRight, kp_mid, kd_mid)).norm(), 1e-9 * tasks[3].xdd.norm());
  // From swing_fast_to on: the fast gains; the other tasks do not change with the speed's gains.
  h.body.com_vel = Vector3d(1.2, 0.0, 0.0);
  FillTasks(h.model, SingleSupport(kRight), h.body, h.swing, h.gains, tasks);
  EXPECT_LT((tasks[3].xdd - h.SwingCommand(kRight, h.gains.kp_swing_fast, h.gains.kd_swing_fast)).norm(), 1e-9 * tasks[3].xdd.norm());
  EXPECT_LT((tasks[1].xdd - h.OrientationCommand()).norm(), 1e-12);
  EXPECT_GT((tasks[3].xdd - h.SwingCommand(kRight)).norm(), 1.0);  // the schedule is not a no-op here
}

TEST(WholeBodyPlanner, RejectsABadSwingScheduleNamingTheKey) {
  const auto message = [](const TaskGains& g) -> std::string {
    try {
      WholeBodyPlanner("wbp", g, kPeriod);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  };
  TaskGains g;
  g.swing_fast_to = 0.5;  // == swing_fast_from
  EXPECT_NE(message(g).find("swing_fast_to must be finite and > swing_fast_from"), std::string::npos) << message(g);
  g = TaskGains{};
  g.swing_fast_from = -0.1;
  EXPECT_NE(message(g).find("swing_fast_from"), std::string::npos) << message(g);
  g = TaskGains{};
  g.kp_swing_fast(2) = -1.0;
  EXPECT_NE(message(g).find("kp_swing_fast must be finite and >= 0 (1/s^2), got -1 (entry 2)"), std::string::npos) << message(g);
  g = TaskGains{};
  g.kd_swing_fast(0) = std::nan("");
  EXPECT_NE(message(g).find("kd_swing_fast"), std::string::npos) << message(g);
  EXPECT_EQ(message(TaskGains{}), "(no error)");
}

}  // namespace
}  // namespace braver
