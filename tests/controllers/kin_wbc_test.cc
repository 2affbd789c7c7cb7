#include "systems/controllers/kin_wbc.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <memory>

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
using Q = Eigen::Matrix<double, 13, 1>;

RobotState Pose() {
  Vector6d j;
  j << 0.05, -0.6, 1.2, -0.08, -0.85, 1.45;
  Vector12d v = Vector12d::Zero();
  v.head<3>() << 0.1, -0.2, 0.05;
  v.tail<6>() << 0.3, -0.5, 0.4, 0.2, 0.1, -0.3;
  return test::MakeState(j, test::Rpy(0.03, -0.05, 0.4), v, Vector2d(0.2, 0.1));
}

struct Harness {
  RobotState state;
  GaitState gait;
  BodyReference body;
  SwingReference swing;
  RobotModel model{test::BraverUrdf()};
  std::unique_ptr<Diagram> diagram;
  std::unique_ptr<Simulator> sim;
  KinWbc* kin = nullptr;

  explicit Harness(const RobotState& s, double max_step = 0.3) : state(s) {
    test::UpdateModel(&model, state);
    body.com = model.com_position();
    body.rotation = model.torso_rotation();
    body.omega.setZero();
    body.com_vel.setZero();
    for (int i = 0; i < 2; ++i) swing.p[i] = model.foot_position(i);
    DiagramBuilder b("d");
    auto& xs = b.Add<ValueSource<RobotState>>("state", &state);
    auto& gs = b.Add<ValueSource<GaitState>>("gait", &gait);
    auto& bs = b.Add<ValueSource<BodyReference>>("body", &body);
    auto& ss = b.Add<ValueSource<SwingReference>>("swing", &swing);
    auto& rm = b.Add<RobotModelBlock>("model", test::Prototype(), kPeriod);
    kin = &b.Add<KinWbc>("kin", TaskGains{}, max_step, kPeriod);
    b.Connect(xs.y(), rm.state());
    b.Connect(rm.model(), kin->model());
    b.Connect(gs.y(), kin->gait());
    b.Connect(bs.y(), kin->body());
    b.Connect(ss.y(), kin->swing());
    diagram = b.Build();
    sim = std::make_unique<Simulator>(*diagram);
  }
  JointReference Reference() {
    sim->Initialize();
    return sim->context().Get(kin->reference());
  }
  // The base part of a generalized displacement whose joint part is `dq_j`, with the stance feet
  // fixed (J_st dq = 0) and the torso rotated by `rot`: in single support by all of `rot` (3 more
  // equations fix the base), in double support by its component along the line through the feet
  // (the one base motion the feet leave free). Least squares; `residual` (if given) is the norm
  // of what the equations miss (0 when the feet can stay put).
  Vector12d CompleteWithBase(const Vector6d& dq_j, const Vector3d& rot, double* residual = nullptr) const {
    Eigen::MatrixXd A(9, 6);
    Eigen::VectorXd b(9);
    int r = 0;
    for (int i = 0; i < 2; ++i) {
      if (!gait.stance[i]) continue;
      const auto& J = model.foot_jacobian(i);
      A.middleRows(r, 3) = J.leftCols(6);
      b.segment(r, 3) = -J.rightCols(6) * dq_j;
      r += 3;
    }
    if (r == 3) {
      A.middleRows(r, 3).setZero();
      A.middleRows(r, 3).leftCols(3).setIdentity();
      b.segment(r, 3) = rot;
      r += 3;
    } else {
      const Vector3d axis = (model.foot_position(1) - model.foot_position(0)).normalized();
      A.row(r).setZero();
      A.row(r).head<3>() = axis.transpose();
      b(r) = axis.dot(rot);
      r += 1;
    }
    const Eigen::MatrixXd Ar = A.topRows(r);
    const Eigen::VectorXd br = b.head(r);
    Vector12d dq;
    dq.head<6>() = Ar.colPivHouseholderQr().solve(br);
    dq.tail<6>() = dq_j;
    if (residual) *residual = (Ar * dq.head<6>() - br).norm();
    return dq;
  }
};

Vector3d RotError(const Matrix3d& Rd, const Matrix3d& R) {
  const Eigen::AngleAxisd e(Matrix3d(Rd * R.transpose()));
  return e.angle() * e.axis();
}

// Double support: a small CoM and orientation error. The joint correction, with the feet held,
// moves the base so that both errors vanish to first order, and applying it reduces them
// quadratically.
TEST(KinWbc, DoubleSupportCorrectionRemovesTheErrorsToFirstOrder) {
  const double scales[] = {1.0, 0.5, 0.25};
  double residual[3];
  for (int k = 0; k < 3; ++k) {
    const double a = scales[k];
    Harness h(Pose());
    h.body.com += a * Vector3d(0.004, -0.003, 0.005);
    h.body.rotation = test::ExpSo3(a * Vector3d(0.01, -0.008, 0.006)) * h.model.torso_rotation();
    const JointReference ref = h.Reference();
    const Vector6d dq_j = ref.q - h.state.q.tail<6>();
    const Vector3d e_c = h.body.com - h.model.com_position();
    const Vector3d e_R = RotError(h.body.rotation, h.model.torso_rotation());
    double feet_residual;
    const Vector12d dq = h.CompleteWithBase(dq_j, e_R, &feet_residual);
    EXPECT_LT(feet_residual, 1e-4 * dq.norm());  // the feet can stay put
    // First order: J_o dq = e_R, J_com dq = e_com (up to the damping, lambda = 1e-3).
    EXPECT_LT((dq.head<3>() - e_R).norm(), 1e-4 * e_R.norm()) << dq.head<3>().transpose() << " vs " << e_R.transpose();
    EXPECT_LT((h.model.com_jacobian() * dq - e_c).norm(), 1e-3 * e_c.norm());
    // Nonlinear: the new configuration (feet held to first order).
    RobotState moved = h.state;
    moved.q = test::Integrate(h.state.q, dq);
    RobotModel m2(test::BraverUrdf());
    test::UpdateModel(&m2, moved);
    const double before = e_c.norm() + e_R.norm();
    const double after =
        (h.body.com - m2.com_position()).norm() + RotError(h.body.rotation, m2.torso_rotation()).norm();
    for (int i = 0; i < 2; ++i) EXPECT_LT((m2.foot_position(i) - h.model.foot_position(i)).norm(), 0.05 * dq.norm());
    EXPECT_LT(after, 0.05 * before);
    residual[k] = after;
  }
  // Second order: halving the error quarters the residual.
  EXPECT_NEAR(residual[1] / residual[0], 0.25, 0.05);
  EXPECT_NEAR(residual[2] / residual[1], 0.25, 0.05);
}

// Single support: contact 3 + orientation 3 + CoM 3 + swing 3 = 12. With the stance foot fixed
// and the torso rotated by e_R, the joint correction moves the CoM and the swing foot onto target
// to first order.
TEST(KinWbc, SingleSupportMovesSwingFootAndCoM) {
  for (int swing : {kLeft, kRight}) {
    Harness h(Pose());
    h.gait.walking = true;
    h.gait.stance[swing] = false;
    h.gait.swing_progress[swing] = 0.5;
    h.body.com += Vector3d(0.003, 0.002, -0.004);
    h.body.rotation = test::ExpSo3(Vector3d(-0.006, 0.01, 0.004)) * h.model.torso_rotation();
    h.swing.p[swing] += Vector3d(0.01, -0.005, 0.008);
    const JointReference ref = h.Reference();
    const Vector3d e_R = RotError(h.body.rotation, h.model.torso_rotation());
    const Vector12d dq = h.CompleteWithBase(ref.q - h.state.q.tail<6>(), e_R);
    const Vector3d e_c = h.body.com - h.model.com_position();
    const Vector3d e_s = h.swing.p[swing] - h.model.foot_position(swing);
    EXPECT_LT((h.model.foot_jacobian(1 - swing) * dq).norm(), 1e-12);  // by construction
    EXPECT_LT((h.model.com_jacobian() * dq - e_c).norm(), 1e-3 * e_c.norm()) << swing;
    EXPECT_LT((h.model.foot_jacobian(swing) * dq - e_s).norm(), 1e-3 * e_s.norm()) << swing;
  }
}

// q_dot^d: with the feet fixed, the joint rates give the commanded torso angular velocity and CoM
// velocity (double support), independent of the current velocity.
TEST(KinWbc, VelocityReferenceRealisesTheTaskVelocities) {
  Harness h(Pose());
  h.body.omega = Vector3d(0.05, -0.1, 0.2);
  h.body.com_vel = Vector3d(0.3, -0.1, 0.02);
  const JointReference ref = h.Reference();
  double feet_residual;
  const Vector12d v = h.CompleteWithBase(ref.qd, h.body.omega, &feet_residual);
  EXPECT_LT(feet_residual, 1e-4 * v.norm());
  EXPECT_LT((v.head<3>() - h.body.omega).norm(), 1e-4 * h.body.omega.norm());
  EXPECT_LT((h.model.com_jacobian() * v - h.body.com_vel).norm(), 1e-4 * h.body.com_vel.norm());
  // No task error and no task velocity: q^d = q, q_dot^d = 0.
  Harness h0(Pose());
  const JointReference r0 = h0.Reference();
  EXPECT_LT((r0.q - h0.state.q.tail<6>()).norm(), 1e-12);
  EXPECT_LT(r0.qd.norm(), 1e-12);
}

// The stance feet do not move to first order: take the base motion that realises the torso
// rotation e_R and the CoM displacement e_c with the joint correction (6 equations, 6 base
// unknowns), and check that the stance feet then stay put, in double and single support, also
// when the lower tasks ask for large corrections.
TEST(KinWbc, StanceFeetDoNotMoveToFirstOrder) {
  for (int swing : {-1, kLeft, kRight}) {
    Harness h(Pose());
    if (swing >= 0) {
      h.gait.walking = true;
      h.gait.stance[swing] = false;
      h.swing.p[swing] += Vector3d(0.01, 0.0, 0.03);
    }
    h.body.com += Vector3d(0.006, -0.004, 0.005);
    h.body.rotation = test::ExpSo3(Vector3d(0.01, 0.005, -0.008)) * h.model.torso_rotation();
    const JointReference ref = h.Reference();
    const Vector6d dq_j = ref.q - h.state.q.tail<6>();
    const Vector3d e_R = RotError(h.body.rotation, h.model.torso_rotation());
    const Vector3d e_c = h.body.com - h.model.com_position();
    const Eigen::MatrixXd Jc = h.model.com_jacobian();
    Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
    Vector6d b;
    A.topLeftCorner<3, 3>().setIdentity();
    b.head<3>() = e_R;
    A.bottomRows<3>() = Jc.leftCols(6);
    b.tail<3>() = e_c - Jc.rightCols(6) * dq_j;
    Vector12d dq;
    dq.head<6>() = A.partialPivLu().solve(b);
    dq.tail<6>() = dq_j;
    for (int i = 0; i < 2; ++i) {
      if (i == swing) continue;
      EXPECT_LT((h.model.foot_jacobian(i) * dq).norm(), 1e-4 * dq.norm())
          << "swing " << swing << ", stance foot " << i << " moves by " << (h.model.foot_jacobian(i) * dq).transpose();
    }
  }
}

// With straight legs (a singular CoM task: the hips cannot rise) the lower task must not move
// the stance feet: some base motion must still keep both feet where they are. BUG (the same as
// WholeBodyPlanner.InfeasibleLowerTaskDoesNotDisturbHigherOnes): the damped pseudo-inverse makes
// N_i = N_{i-1} (I - J_pre^+ J_pre) an inexact projector (J_c N_1 = O(lambda^2)), and the singular
// CoM level amplifies the leak by 1 / lambda^2: for a 1 cm CoM and 0.01 rad yaw request the full
// correction moves the feet by ~5 mm and misses the yaw by 2.4e-3 rad (no base motion can hold the
// feet: residual 0.8 mm). A thresholded pseudo-inverse (singular values < 1e-6 dropped) gives 1e-8.
TEST(KinWbc, SingularLowerTaskDoesNotMoveTheFeet) {
  Harness h(test::MakeState(Vector6d::Zero()));
  h.body.com += Vector3d(0.0, 0.0, 0.01);
  h.body.rotation = test::ExpSo3(Vector3d(0.0, 0.0, 0.01)) * h.model.torso_rotation();
  const JointReference ref = h.Reference();
  const Vector6d dq_j = ref.q - h.state.q.tail<6>();
  double feet_residual;
  h.CompleteWithBase(dq_j, RotError(h.body.rotation, h.model.torso_rotation()), &feet_residual);
  EXPECT_LT(feet_residual, 1e-6) << "joint correction " << dq_j.transpose();
  EXPECT_LT(dq_j.norm(), 0.1);
}

TEST(KinWbc, PositionCorrectionIsClamped) {
  Harness h(Pose(), /*max_step=*/0.05);
  h.body.com += Vector3d(0.0, 0.0, 0.1);  // 10 cm: more than 0.05 rad per joint
  const JointReference ref = h.Reference();
  const Vector6d dq = ref.q - h.state.q.tail<6>();
  EXPECT_LE(dq.cwiseAbs().maxCoeff(), 0.05 + 1e-15);
  EXPECT_NEAR(dq.cwiseAbs().maxCoeff(), 0.05, 1e-15);  // some joint hits the clamp
  EXPECT_THROW(KinWbc("k", TaskGains{}, 0.0, kPeriod), InputError);
}

}  // namespace
}  // namespace braver
