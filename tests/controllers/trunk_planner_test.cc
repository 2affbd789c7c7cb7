#include "systems/controllers/trunk_planner.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <memory>

#include "systems/controllers/gait_scheduler.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/controllers/controller_test_util.h"

namespace braver {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;
using test::kG;
using test::kPeriod;
using test::ValueSource;

constexpr int kLeft = 0, kRight = 1;

// Joints with both hips offset by `dhip` so that the CoM is above the line between the feet.
Vector6d BalancedJoints() {
  static const Vector6d cached = [] {
    RobotModel m(test::BraverUrdf());
    auto offset = [&](double d) {
      Vector6d j = test::NominalJoints();
      j(1) += d;
      j(4) += d;
      test::UpdateModel(&m, test::MakeState(j));
      return 0.5 * (m.foot_position(0).x() + m.foot_position(1).x()) - m.com_position().x();
    };
    double lo = -0.3, hi = 0.3;
    const bool lo_sign = offset(lo) > 0;
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      ((offset(mid) > 0) == lo_sign ? lo : hi) = mid;
    }
    Vector6d j = test::NominalJoints();
    j(1) += 0.5 * (lo + hi);
    j(4) += 0.5 * (lo + hi);
    return j;
  }();
  return cached;
}

struct Harness {
  RobotState state;
  GaitState gait;
  Vector3d command = Vector3d::Zero();
  Vector6d w_ext = Vector6d::Zero();
  GroundPlane ground;  // flat, no rise
  RobotModel model{test::BraverUrdf()};
  TrunkPlannerConfig config;
  std::unique_ptr<Diagram> diagram;
  std::unique_ptr<Simulator> sim;
  TrunkPlanner* tp = nullptr;

  // com_height <= 0 in `c` is replaced by the CoM height of `s` unless keep_config.
  explicit Harness(const RobotState& s, TrunkPlannerConfig c = {}, bool keep_config = false) : state(s) {
    test::UpdateModel(&model, state);
    if (!keep_config && c.com_height <= 0) c.com_height = model.com_position().z();
    config = c;
    DiagramBuilder b("d");
    auto& xs = b.Add<ValueSource<RobotState>>("state", &state);
    auto& gs = b.Add<ValueSource<GaitState>>("gait", &gait);
    auto& cs = b.Add<ValueSource<Vector3d>>("command", &command);
    auto& ws = b.Add<ValueSource<Vector6d>>("w_ext", &w_ext);
    auto& gr = b.Add<ValueSource<GroundPlane>>("ground", &ground);
    auto& rm = b.Add<RobotModelBlock>("model", test::Prototype(), kPeriod);
    tp = &b.Add<TrunkPlanner>("trunk", c, kPeriod);
    b.Connect(gr.y(), tp->ground());
    b.Connect(xs.y(), rm.state());
    b.Connect(rm.model(), tp->model());
    b.Connect(gs.y(), tp->gait());
    b.Connect(cs.y(), tp->command());
    b.Connect(ws.y(), tp->external_wrench());
    diagram = b.Build();
    sim = std::make_unique<Simulator>(*diagram);
    sim->Initialize();
  }
  const ContactPlan& Step() {
    sim->AdvanceTo(sim->time() + kPeriod);
    test::UpdateModel(&model, state);
    return Plan();
  }
  const ContactPlan& Plan() const { return sim->context().Get(tp->plan()); }
  const BodyReference& Body() const { return sim->context().Get(tp->body()); }
};

// Net force and moment about the CoM of the plan's forces, from the model's foot positions.
Vector6d NetWrench(const RobotModel& m, const Vector6d& forces) {
  Vector6d w = Vector6d::Zero();
  for (int i = 0; i < 2; ++i) {
    const Vector3d F = forces.segment<3>(3 * i);
    w.head<3>() += F;
    w.tail<3>() += (m.foot_position(i) - m.com_position()).cross(F);
  }
  return w;
}

void ExpectFeasible(const ContactPlan& p, const GaitState& g, const TrunkPlannerConfig& c, const char* what) {
  for (int i = 0; i < 2; ++i) {
    const Vector3d F = p.forces.segment<3>(3 * i);
    if (!g.stance[i]) {
      EXPECT_EQ(F.norm(), 0.0) << what << ": swing leg " << i << " carries " << F.transpose();
      continue;
    }
    const double tol = 1e-7 * (1.0 + F.norm());
    EXPECT_LE(std::abs(F.x()), c.mu * F.z() + tol) << what << " leg " << i << ": " << F.transpose();
    EXPECT_LE(std::abs(F.y()), c.mu * F.z() + tol) << what << " leg " << i << ": " << F.transpose();
    const double progress = g.walking ? g.stance_progress[i] : 0.5;
    EXPECT_GE(F.z(), c.fz_min - tol) << what << " leg " << i;
    EXPECT_LE(F.z(), RampedFzMax(progress, c.ramp, c.fz_min, c.fz_max) + tol) << what << " leg " << i;
  }
}

TEST(TrunkPlanner, GravityCompensationAtRest) {
  Harness h(test::MakeState(test::NominalJoints()));
  const double mg = h.model.total_mass() * kG;
  EXPECT_NEAR(h.model.total_mass(), 8.6, 0.05);
  Vector6d expected = Vector6d::Zero();
  expected(2) = mg;
  EXPECT_LT((h.Plan().wrench_desired - expected).norm(), 1e-9) << h.Plan().wrench_desired.transpose();
  // W_ext is subtracted (eq. 21).
  h.w_ext << 3.0, -2.0, 5.0, 0.1, -0.2, 0.3;
  const ContactPlan& p = h.Step();
  EXPECT_LT((p.wrench_desired - (expected - h.w_ext)).norm(), 1e-9) << p.wrench_desired.transpose();
}

// Eq. 21 in a state with CoM position, velocity, orientation and angular velocity errors:
//   W^d = [m (Kp_c (c^d - c) + Kd_c (c_dot^d - c_dot)) + m g ; I_c (Kp_R e_R - Kd_R omega + Kd_R omega^d)].
TEST(TrunkPlanner, DesiredWrenchOfEq21) {
  Vector12d v = Vector12d::Zero();
  v.head<3>() << 0.1, -0.2, 0.05;       // omega, world
  v.segment<3>(3) << 0.1, 0.02, -0.05;  // torso origin velocity
  v.tail<6>() << 0.3, -0.2, 0.1, 0.0, 0.4, -0.3;
  const double roll = 0.05, pitch = -0.03, yaw = 0.4;
  const RobotState s = test::MakeState(test::NominalJoints(), test::Rpy(roll, pitch, yaw), v, Vector2d(0.2, 0.1));
  RobotModel m(test::BraverUrdf());
  test::UpdateModel(&m, s);
  TrunkPlannerConfig c;
  c.com_height = m.com_position().z() + 0.01;  // the CoM is 1 cm low
  Harness h(s, c);
  h.command << 0.3, -0.1, 0.2;  // vx, vy, yaw rate
  h.Step();                     // yaw^d = initial yaw + 0.2 rad/s * one period
  const double mass = m.total_mass();
  const Vector3d cd = m.com_velocity();
  Vector3d f =
      mass * (c.kp_com.cwiseProduct(Vector3d(0, 0, 0.01)) + c.kd_com.cwiseProduct(Vector3d(0.3, -0.1, 0.0) - cd));
  f.z() += mass * kG;
  const Matrix3d Rd = Eigen::AngleAxisd(yaw + 0.2 * kPeriod, Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::AngleAxisd err(Matrix3d(Rd * m.torso_rotation().transpose()));
  const Vector3d e_R = err.angle() * err.axis();
  const Vector3d tau =
      m.centroidal_inertia() * (c.kp_rot.cwiseProduct(e_R) + c.kd_rot.cwiseProduct(Vector3d(0, 0, 0.2) - v.head<3>()));
  const Vector6d& Wd = h.Plan().wrench_desired;
  EXPECT_LT((Wd.head<3>() - f).norm(), 1e-9) << Wd.head<3>().transpose() << " vs " << f.transpose();
  EXPECT_LT((Wd.tail<3>() - tau).norm(), 1e-9) << Wd.tail<3>().transpose() << " vs " << tau.transpose();
  // The body reference behind it.
  const BodyReference& body = h.Body();
  EXPECT_LT((body.com - Vector3d(m.com_position().x(), m.com_position().y(), c.com_height)).norm(), 1e-12);
  EXPECT_LT((body.com_vel - Vector3d(0.3, -0.1, 0.0)).norm(), 1e-15);
  EXPECT_LT((body.rotation - Rd).norm(), 1e-12);
  EXPECT_LT((body.omega - Vector3d(0, 0, 0.2)).norm(), 1e-15);
}

TEST(TrunkPlanner, YawReferenceIntegratesTheYawRate) {
  const double yaw0 = -0.7;
  Harness h(test::MakeState(test::NominalJoints(), test::Rpy(0, 0, yaw0)));
  h.command << 0.0, 0.0, 0.5;
  for (int k = 0; k < 100; ++k) h.Step();
  const Matrix3d R = h.Body().rotation;
  EXPECT_NEAR(std::atan2(R(1, 0), R(0, 0)), yaw0 + 100 * kPeriod * 0.5, 1e-9);
  EXPECT_NEAR(R(2, 2), 1.0, 1e-15);  // level
}

// com_height <= 0: z0 is the CoM height at the first sample, latched (it does not follow the
// CoM afterwards). (Regression: the block used to take the -1 m default as the target.)
TEST(TrunkPlanner, DefaultComHeightIsTheInitialCoMHeight) {
  const RobotState s = test::MakeState(test::NominalJoints());
  Harness h(s, TrunkPlannerConfig{}, /*keep_config=*/true);
  const double z0 = h.model.com_position().z();
  EXPECT_NEAR(h.Body().com.z(), z0, 1e-12);
  h.Step();
  EXPECT_NEAR(h.Body().com.z(), z0, 1e-12);
  EXPECT_NEAR(h.Plan().wrench_desired.z(), h.model.total_mass() * kG, 1e-6);
  // The robot sinks 3 cm: the reference stays, and W^d_z grows by m Kp_z 0.03.
  h.state.q(2) -= 0.03;
  h.Step();
  EXPECT_NEAR(h.Body().com.z(), z0, 1e-12);
  EXPECT_NEAR(h.Plan().wrench_desired.z(), h.model.total_mass() * (kG + 300.0 * 0.03), 1e-6);
}

// On a measured ground plane the CoM reference is z0 + rise at the CoM (x, y), and W^d_z follows.
TEST(TrunkPlanner, ComHeightFollowsTheGroundRise) {
  const RobotState s = test::MakeState(test::NominalJoints());
  Harness h(s, TrunkPlannerConfig{}, /*keep_config=*/true);
  const double z0 = h.model.com_position().z();
  h.Step();
  h.ground.coeff << 0.01, 0.05, -0.02;  // z = 0.01 + 0.05 x - 0.02 y
  h.ground.z_initial = 0.004;
  h.Step();
  const Vector3d c = h.model.com_position();
  const double rise = 0.01 + 0.05 * c.x() - 0.02 * c.y() - 0.004;
  EXPECT_GT(std::abs(rise), 5e-3);
  EXPECT_NEAR(h.Body().com.z(), z0 + rise, 1e-12);
  EXPECT_NEAR(h.Plan().wrench_desired.z(), h.model.total_mass() * (kG + 300.0 * (z0 + rise - c.z())), 1e-6);
}

// Double support at rest with the CoM above the line between the feet: the feet carry m g, and
// the net moment about the CoM is the requested one (zero).
TEST(TrunkPlanner, DoubleSupportAtRestCarriesTheWeight) {
  Harness h(test::MakeState(BalancedJoints()));
  const ContactPlan& p = h.Step();
  const double mg = h.model.total_mass() * kG;
  const Vector6d net = NetWrench(h.model, p.forces);
  EXPECT_NEAR(net(2), mg, 1e-3);
  EXPECT_LT(net.head<2>().norm(), 1e-3);
  EXPECT_LT(net.tail<3>().norm(), 1e-3) << net.transpose();
  EXPECT_GT(p.forces(2), 0.3 * mg);  // shared between the feet
  EXPECT_GT(p.forces(5), 0.3 * mg);
  // Output wrench of eq. 23 is J_st,com' F*.
  EXPECT_LT((p.wrench - net).norm(), 1e-9);
  ExpectFeasible(p, h.gait, h.config, "rest");
  EXPECT_EQ(p.qp_failures, 0);
}

// The plan is the minimizer of eq. 22: where no constraint is active, the unconstrained weighted
// least-squares solution F = (A' Q1 A + q2 I)^-1 A' Q1 W^d.
TEST(TrunkPlanner, PlanIsTheWeightedLeastSquaresSolution) {
  Vector12d v = Vector12d::Zero();
  v.segment<3>(3) << 0.1, -0.05, 0.0;
  Harness h(test::MakeState(test::NominalJoints(), test::Rpy(0.02, -0.03, 0.1), v));
  h.w_ext << 2.0, -1.0, 3.0, 0.2, 0.1, -0.1;
  const ContactPlan& p = h.Step();
  Eigen::Matrix<double, 6, 6> A;
  for (int i = 0; i < 2; ++i) {
    A.block<3, 3>(0, 3 * i).setIdentity();
    A.block<3, 3>(3, 3 * i) = test::Skew(h.model.foot_position(i) - h.model.com_position());
  }
  const Eigen::Matrix<double, 6, 6> Q1 = h.config.q1.asDiagonal();
  const Vector6d F = (A.transpose() * Q1 * A + h.config.q2 * Eigen::Matrix<double, 6, 6>::Identity())
                         .ldlt()
                         .solve(A.transpose() * Q1 * p.wrench_desired);
  ExpectFeasible(p, h.gait, h.config, "generic");
  // The unconstrained solution is feasible here, so it is the QP's.
  ASSERT_LE(std::abs(F(0)), 0.6 * F(2));
  ASSERT_LE(std::abs(F(4)), 0.6 * F(5));
  EXPECT_LT((p.forces - F).norm(), 1e-6 * F.norm()) << p.forces.transpose() << "\n" << F.transpose();
}

TEST(TrunkPlanner, FrictionPyramidAndFzBoundsHold) {
  Harness h(test::MakeState(BalancedJoints()));
  h.Step();
  const double mg = h.model.total_mass() * kG;
  // A large push: W^d asks for a horizontal force beyond mu m g.
  h.w_ext << -200.0, 150.0, 0.0, 0.0, 0.0, 0.0;
  const ContactPlan& p1 = h.Step();
  ExpectFeasible(p1, h.gait, h.config, "push");
  EXPECT_NEAR(std::abs(p1.forces(0)), h.config.mu * p1.forces(2), 1e-6);  // on the pyramid's edge
  EXPECT_NEAR(std::abs(p1.forces(4)), h.config.mu * p1.forces(5), 1e-6);
  // A large upward disturbance: W^d_z < 0, the feet cannot pull: Fz = fz_min.
  h.w_ext << 0.0, 0.0, 3.0 * mg, 0.0, 0.0, 0.0;
  const ContactPlan& p2 = h.Step();
  ExpectFeasible(p2, h.gait, h.config, "lift");
  EXPECT_NEAR(p2.forces(2), h.config.fz_min, 1e-6);
  EXPECT_NEAR(p2.forces(5), h.config.fz_min, 1e-6);
  // A large downward one: Fz = fz_max on both feet.
  h.w_ext << 0.0, 0.0, -1000.0, 0.0, 0.0, 0.0;
  const ContactPlan& p3 = h.Step();
  ExpectFeasible(p3, h.gait, h.config, "press");
  EXPECT_NEAR(p3.forces(2), h.config.fz_max, 1e-6);
  EXPECT_NEAR(p3.forces(5), h.config.fz_max, 1e-6);
  // Early in a stance the ramped Fz_max applies: progress 0.02 of a 0.1 ramp.
  h.gait.walking = true;
  h.gait.stance_progress[kLeft] = 0.02;
  h.gait.stance_progress[kRight] = 0.5;
  const ContactPlan& p4 = h.Step();
  ExpectFeasible(p4, h.gait, h.config, "ramp");
  EXPECT_NEAR(p4.forces(2), 2.0 + 248.0 * 0.2, 1e-6);
  EXPECT_NEAR(p4.forces(5), h.config.fz_max, 1e-6);
  EXPECT_EQ(p4.qp_failures, 0);
}

TEST(TrunkPlanner, SwingLegCarriesNoForce) {
  for (int swing : {kLeft, kRight}) {
    Harness h(test::MakeState(test::NominalJoints()));
    h.gait.walking = true;
    h.gait.stance[swing] = false;
    h.gait.stance_progress[swing] = 1.0;
    h.gait.swing_progress[swing] = 0.5;
    h.gait.stance_progress[1 - swing] = 0.5;
    const ContactPlan& p = h.Step();
    EXPECT_EQ(p.forces.segment<3>(3 * swing).norm(), 0.0);
    ExpectFeasible(p, h.gait, h.config, "single support");
    // A single point foot: the output wrench is (F, (p - c) x F) of that foot.
    EXPECT_LT((p.wrench - NetWrench(h.model, p.forces)).norm(), 1e-9);
    // Weighted towards the vertical force: close to m g.
    EXPECT_NEAR(p.forces(3 * (1 - swing) + 2), h.model.total_mass() * kG, 0.1 * h.model.total_mass() * kG);
  }
}

// Ramps of Fz_max: fz_min at touch-down and lift-off, fz_max in between, linear over `ramp`.
// The start's sway (start_sway.h) on a robot held still (so the CoM's displacement and velocity
// since the sway began are 0): nothing until sway_s before the first lift-off; then the body
// reference carries u y_dot in c_dot^d and u (y_ddot + kp y + kd y_dot) in c_ddot^d, u the
// lateral unit towards the first stance foot (+y, the left foot, when the right leg lifts off
// first; -y otherwise), and the desired wrench m (kd_com (c_dot^d - c_dot) + c_ddot^d); nothing
// once walking. A start that moves earlier during the sway ends it; a start already inside the
// window at the first sample (a load moved it) has none.
TEST(TrunkPlanner, StartSwayTowardsTheFirstStanceFoot) {
  const RobotState s = test::MakeState(test::NominalJoints());
  for (const int first_leg : {kRight, kLeft}) {
    Harness h(s);
    const StartSway sway(h.config.sway);
    const double D = h.config.sway.duration_s, side = first_leg == kRight ? 1.0 : -1.0, mass = h.model.total_mass();
    h.gait.first_leg = first_leg;
    int swaying = 0;
    for (int k = 0; k < 170; ++k) {
      h.gait.start_in = 0.3 - k * kPeriod;
      h.gait.walking = h.gait.start_in <= 0.0;
      if (h.gait.walking) h.gait.start_in = 0.0;
      h.Step();
      const BodyReference& b = h.Body();
      const double r = h.gait.start_in;
      if (h.gait.walking || r > D) {
        EXPECT_EQ(b.com_acc, Vector3d::Zero()) << k;
        EXPECT_EQ(b.com_vel, Vector3d::Zero()) << k;
        continue;
      }
      if (r > D - 2 * kPeriod) continue;  // the sample that begins it
      ++swaying;
      const Eigen::Vector3d p = sway.Profile(r);
      EXPECT_NEAR(b.com_vel.y(), side * p[1], 1e-12) << k;
      EXPECT_NEAR(b.com_acc.y(), side * (p[2] + h.config.sway.kp * p[0] + h.config.sway.kd * p[1]), 1e-9) << k;
      EXPECT_EQ(b.com_acc.x(), 0.0);
      EXPECT_EQ(b.com_acc.z(), 0.0);
      EXPECT_NEAR(h.Plan().wrench_desired.y(), mass * (h.config.kd_com.y() * b.com_vel.y() + b.com_acc.y()), 1e-6) << k;
    }
    EXPECT_GE(swaying, static_cast<int>(std::round((D - 3 * kPeriod) / kPeriod))) << first_leg;
    EXPECT_TRUE(h.gait.walking);
  }
  {  // The start moves 0.1 s earlier in the middle of the sway: the sway ends.
    Harness h(s);
    double r = 0.3;
    for (int k = 0; k < 60; ++k, r -= kPeriod) {
      h.gait.start_in = r;
      h.Step();
    }
    EXPECT_NE(h.Body().com_acc.y(), 0.0);
    r -= 0.1;
    for (; r > kPeriod; r -= kPeriod) {
      h.gait.start_in = r;
      h.Step();
      EXPECT_EQ(h.Body().com_acc, Vector3d::Zero()) << r;
    }
  }
  {  // The start is 0.1 s away at the first sample: no sway.
    Harness h(s);
    for (double r = 0.1; r > kPeriod; r -= kPeriod) {
      h.gait.start_in = r;
      h.Step();
      EXPECT_EQ(h.Body().com_acc, Vector3d::Zero()) << r;
    }
  }
}

TEST(TrunkPlanner, RampedFzMax) {
  const double lo = 2.0, hi = 250.0, r = 0.1;
  EXPECT_DOUBLE_EQ(RampedFzMax(0.0, r, lo, hi), lo);
  EXPECT_DOUBLE_EQ(RampedFzMax(1.0, r, lo, hi), lo);
  EXPECT_NEAR(RampedFzMax(0.05, r, lo, hi), lo + 0.5 * (hi - lo), 1e-12);
  EXPECT_NEAR(RampedFzMax(0.95, r, lo, hi), lo + 0.5 * (hi - lo), 1e-12);
  EXPECT_NEAR(RampedFzMax(0.025, r, lo, hi), lo + 0.25 * (hi - lo), 1e-12);
  for (double s : {0.1, 0.3, 0.5, 0.9}) EXPECT_NEAR(RampedFzMax(s, r, lo, hi), hi, 1e-12) << s;
  EXPECT_DOUBLE_EQ(RampedFzMax(-0.5, r, lo, hi), lo);  // clamped outside [0, 1]
  EXPECT_DOUBLE_EQ(RampedFzMax(1.5, r, lo, hi), lo);
  EXPECT_DOUBLE_EQ(RampedFzMax(0.0, 0.0, lo, hi), hi);  // no ramp
  // Monotone up, then down.
  double prev = lo;
  for (double s = 0.0; s <= 0.5; s += 0.001) {
    const double f = RampedFzMax(s, r, lo, hi);
    EXPECT_GE(f, prev - 1e-12);
    prev = f;
  }
}

TEST(TrunkPlanner, RotationErrorOfKnownRotations) {
  auto R = [](double angle, Vector3d axis) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); };
  const Matrix3d I = Matrix3d::Identity();
  EXPECT_LT(RotationError(I, I).norm(), 1e-15);
  EXPECT_LT((RotationError(R(0.3, Vector3d::UnitZ()), I) - Vector3d(0, 0, 0.3)).norm(), 1e-14);
  EXPECT_LT((RotationError(I, R(0.3, Vector3d::UnitZ())) - Vector3d(0, 0, -0.3)).norm(), 1e-14);
  EXPECT_LT((RotationError(R(1e-9, Vector3d::UnitX()), I) - Vector3d(1e-9, 0, 0)).norm(), 1e-20);
  const Vector3d axis = Vector3d(1, -2, 0.5).normalized();
  EXPECT_LT((RotationError(R(3.0, axis), I) - 3.0 * axis).norm(), 1e-12);
  // A world-frame error: Ra = exp(e) Rb for any Rb.
  const Matrix3d Rb = R(0.8, Vector3d(0.3, 1, -1)), Ra = R(0.5, Vector3d(-1, 0.2, 0.4)) * Rb;
  const Vector3d e = RotationError(Ra, Rb);
  EXPECT_LT((e - 0.5 * Vector3d(-1, 0.2, 0.4).normalized()).norm(), 1e-12);
  EXPECT_LT((test::ExpSo3(e) * Rb - Ra).norm(), 1e-12);
  // Small rotation: e ~ the vee of the skew part of Ra Rb' - I.
  const Matrix3d D = R(1e-4, Vector3d(1, 1, 1)) * Rb * Rb.transpose();
  const Vector3d vee(D(2, 1) - D(1, 2), D(0, 2) - D(2, 0), D(1, 0) - D(0, 1));
  EXPECT_LT((RotationError(R(1e-4, Vector3d(1, 1, 1)) * Rb, Rb) - 0.5 * vee).norm(), 1e-12);
}

// The Fz_max ramp exists to avoid force jumps at lift-off (header). Run the gait scheduler with
// the trunk planner on a robot at rest and measure the planned force of each foot on the tick
// before it lifts off. BUG: before t_start the scheduler reports stance_progress 0.5 for both
// legs, so the right leg's first lift-off (at t_start) drops its full share (~m g / 2 = 42 N) to
// zero in one tick, whereas every later lift-off is preceded by the ramp (<= 24.5 N on the last
// tick, the bound at progress 1 - 2 ms / 0.22 s).
TEST(TrunkPlanner, NoForceJumpAtTheFirstLiftoff) {
  RobotState state = test::MakeState(BalancedJoints());
  RobotModel model(test::BraverUrdf());
  test::UpdateModel(&model, state);
  TrunkPlannerConfig c;
  c.com_height = model.com_position().z();
  DiagramBuilder b("d");
  auto& xs = b.Add<ValueSource<RobotState>>("state", &state);
  auto& rm = b.Add<RobotModelBlock>("model", test::Prototype(), kPeriod);
  auto& gait = b.Add<GaitScheduler>("gait", GaitConfig{}, kPeriod);
  auto& tp = b.Add<TrunkPlanner>("trunk", c, kPeriod);
  b.Connect(xs.y(), rm.state());
  b.Connect(rm.model(), tp.model());
  b.Connect(gait.gait(), tp.gait());
  auto d = b.Build();
  Simulator sim(*d);
  sim.Initialize();
  const double bound = RampedFzMax(1.0 - kPeriod / 0.22, c.ramp, c.fz_min, c.fz_max) + 1e-6;
  bool was_stance[2] = {true, true};
  double last_fz[2] = {0, 0};
  int liftoffs = 0;
  for (double t = kPeriod; t < 1.2; t += kPeriod) {
    sim.AdvanceTo(t);
    const GaitState& g = sim.context().Get(gait.gait());
    const ContactPlan& p = sim.context().Get(tp.plan());
    for (int i = 0; i < 2; ++i) {
      if (was_stance[i] && !g.stance[i]) {
        ++liftoffs;
        EXPECT_LE(last_fz[i], bound) << "leg " << i << " lifts off at t = " << sim.time() << " from Fz = " << last_fz[i]
                                     << " N";
      }
      was_stance[i] = g.stance[i];
      last_fz[i] = p.forces(3 * i + 2);
    }
  }
  EXPECT_GE(liftoffs, 4);
}

// A non-finite disturbance estimate (W_ext) makes the QP invalid: the last good plan is kept and
// the failure counted; the plan stays finite.
TEST(TrunkPlanner, NonFiniteDisturbanceKeepsTheLastPlan) {
  Harness h(test::MakeState(BalancedJoints()));
  const Vector6d good = h.Step().forces;
  h.w_ext(1) = std::numeric_limits<double>::quiet_NaN();
  const ContactPlan& p = h.Step();
  EXPECT_TRUE(p.forces.allFinite());
  EXPECT_TRUE(p.wrench.allFinite());
  EXPECT_EQ(p.forces, good);
  EXPECT_GE(p.qp_failures, 1);
}

// BUG (corner case): when the solve fails at the tick a foot lifts off, the kept plan is the
// double-support one, so the swing leg is handed a force (contradicting "swing feet carry no
// force", and W*_com,d then includes it). Fix: on failure keep mem.last but zero the forces of
// the legs that are not in stance and recompute wrench = A F from the remaining ones.
TEST(TrunkPlanner, FailedSolveAtLiftoffGivesTheSwingLegNoForce) {
  Harness h(test::MakeState(BalancedJoints()));
  h.Step();
  h.gait.walking = true;
  h.gait.stance[kRight] = false;
  h.gait.swing_progress[kRight] = 0.0;
  h.w_ext(0) = std::numeric_limits<double>::quiet_NaN();
  const ContactPlan& p = h.Step();
  EXPECT_GE(p.qp_failures, 1);
  EXPECT_EQ(p.forces.segment<3>(3).norm(), 0.0) << p.forces.transpose();
}

TEST(TrunkPlanner, BadParametersThrow) {
  auto make = [](TrunkPlannerConfig c) { TrunkPlanner t("t", c, kPeriod); };
  TrunkPlannerConfig c;
  c.mu = 0.0;
  EXPECT_THROW(make(c), InputError);
  c = {};
  c.fz_max = 1.0;  // < fz_min
  EXPECT_THROW(make(c), InputError);
  c = {};
  c.q2 = 0.0;
  EXPECT_THROW(make(c), InputError);
  EXPECT_NO_THROW(make(TrunkPlannerConfig{}));
}

}  // namespace
}  // namespace braver
