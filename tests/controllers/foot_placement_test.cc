#include "systems/controllers/foot_placement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/controllers/controller_test_util.h"

namespace braver {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using test::kPeriod;
using test::ValueSource;

constexpr int kLeft = 0, kRight = 1;

// A state translating at `vel` (no rotation, no joint motion): every body moves at `vel`, so the
// CoM velocity is exactly `vel`.
RobotState Translating(const Vector3d& vel, double yaw = 0.0, const Vector2d& xy = Vector2d::Zero()) {
  Vector12d v = Vector12d::Zero();
  v.segment<3>(3) = vel;
  return test::MakeState(test::NominalJoints(), test::Rpy(0, 0, yaw), v, xy);
}

// The forward rule on both axes (lip_prediction off): what the formula tests below check.
FootPlacementConfig ConstantVelocity() {
  FootPlacementConfig c;
  c.lip_prediction = false;
  c.integral_band = 1e9;  // always integrate
  return c;
}

struct Harness {
  RobotState state;
  GaitState gait;  // both standing
  Vector3d command = Vector3d::Zero();
  Eigen::Matrix<double, 6, 1> wrench = Eigen::Matrix<double, 6, 1>::Zero();  // W_ext
  GroundPlane ground;  // flat, no rise
  double slip = 0.0;   // the slip level s (SlipDetector)
  std::unique_ptr<Diagram> diagram;
  std::unique_ptr<Simulator> sim;
  FootPlacement* fp = nullptr;
  RobotModel model{test::BraverUrdf()};  // the test's own copy, at `state`

  explicit Harness(const FootPlacementConfig& c = {}) {
    state = Translating(Vector3d::Zero());
    DiagramBuilder b("d");
    auto& xs = b.Add<ValueSource<RobotState>>("state", &state);
    auto& gs = b.Add<ValueSource<GaitState>>("gait", &gait);
    auto& cs = b.Add<ValueSource<Vector3d>>("command", &command);
    auto& ws = b.Add<ValueSource<Eigen::Matrix<double, 6, 1>>>("wrench", &wrench);
    auto& gr = b.Add<ValueSource<GroundPlane>>("ground", &ground);
    auto& ss = b.Add<ValueSource<double>>("slip", &slip);
    auto& rm = b.Add<RobotModelBlock>("model", test::Prototype(), kPeriod);
    fp = &b.Add<FootPlacement>("placement", c, kPeriod);
    b.Connect(gr.y(), fp->ground());
    b.Connect(ss.y(), fp->slip());
    b.Connect(xs.y(), rm.state());
    b.Connect(rm.model(), fp->model());
    b.Connect(gs.y(), fp->gait());
    b.Connect(cs.y(), fp->command());
    b.Connect(ws.y(), fp->external_wrench());
    diagram = b.Build();
    sim = std::make_unique<Simulator>(*diagram);
    sim->Initialize();
  }
  // One controller tick with the current inputs; returns the targets at the new sample.
  const FootTargets& Step() {
    sim->AdvanceTo(sim->time() + kPeriod);
    test::UpdateModel(&model, state);
    return sim->context().Get(fp->targets());
  }
  const FootTargets& Out() const { return sim->context().Get(fp->targets()); }
  void Swing(int leg, double progress, bool walking = false) {
    gait.stance[leg] = false;
    gait.stance_progress[leg] = 1.0;
    gait.swing_progress[leg] = progress;
    gait.walking = walking;
  }
};

// The documented rule, evaluated here from the state (heading yaw, lateral side +-1):
//   p_td = c + c_dot t_rem + clamp_fwd(step) + clamp_lat(+-w + step_lat),
//   step = c_dot T_st / 2 + k_v (c_dot - v_d) + k_i e_i.
Vector3d Expected(const FootPlacementConfig& c, const Vector3d& com, const Vector3d& cd, const Vector3d& vd, int leg,
                  double progress, double yaw, const Vector2d& integral = Vector2d::Zero()) {
  const double T_st = 0.22, T_sw = 0.18;
  const double t_rem = (1 - progress) * T_sw;
  const Vector2d heading(std::cos(yaw), std::sin(yaw)), left(-std::sin(yaw), std::cos(yaw));
  const Vector2d step = cd.head<2>() * T_st / 2 + c.k_v * (cd - vd).head<2>() + c.k_i * integral;
  const double side = leg == kLeft ? 1.0 : -1.0;
  const double fwd = std::clamp(step.dot(heading), -c.max_step, c.max_step);
  const double lat = side * std::clamp(side * (side * c.lateral_offset + step.dot(left)), c.min_width, c.max_width);
  const Vector2d p = com.head<2>() + cd.head<2>() * t_rem + fwd * heading + lat * left;
  return Vector3d(p.x(), p.y(), c.foot_radius + c.touchdown_z);
}

TEST(FootPlacement, StanceFeetStayWhereTheyAre) {
  Harness h;
  const FootTargets& t = h.Out();
  test::UpdateModel(&h.model, h.state);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT((t.touchdown[i] - h.model.foot_position(i)).norm(), 1e-12);
    EXPECT_LT((t.liftoff[i] - h.model.foot_position(i)).norm(), 1e-12);
  }
  EXPECT_GT(h.model.foot_position(kLeft).y(), 0.0);  // foot 0 is the left one
}

TEST(FootPlacement, TouchdownFollowsTheDocumentedFormula) {
  const FootPlacementConfig c = ConstantVelocity();
  for (const double yaw : {0.0, 0.4, -2.0}) {
    for (const Vector3d& vel : {Vector3d(0.3, -0.1, 0.0), Vector3d(-0.2, 0.15, 0.05), Vector3d(0, 0, 0)}) {
      for (int leg : {kLeft, kRight}) {
        Harness h(c);
        h.state = Translating(vel, yaw, Vector2d(0.3, -0.2));
        h.command = Vector3d(0.1, 0.05, 0.0);
        h.Step();
        h.Swing(leg, 0.2);
        const FootTargets& t = h.Step();
        ASSERT_LT((h.model.com_velocity() - vel).norm(), 1e-12);
        const Vector3d e = Expected(c, h.model.com_position(), vel, h.command, leg, 0.2, yaw);
        EXPECT_LT((t.touchdown[leg] - e).norm(), 1e-12) << "yaw " << yaw << " leg " << leg << "\n"
                                                        << t.touchdown[leg].transpose() << "\n"
                                                        << e.transpose();
        // The other (stance) foot stays where it is.
        EXPECT_LT((t.touchdown[1 - leg] - h.model.foot_position(1 - leg)).norm(), 1e-12);
      }
    }
  }
}

// On a measured ground plane the touch-down height is foot_radius + touchdown_z + the plane's rise
// at the target's (x, y); the horizontal target is unchanged.
TEST(FootPlacement, TouchdownHeightFollowsTheGroundRise) {
  const FootPlacementConfig c = ConstantVelocity();
  for (int leg : {kLeft, kRight}) {
    Harness h(c);
    h.state = Translating(Vector3d(0.2, 0.05, 0.0));
    h.Step();
    h.Swing(leg, 0.3);
    const Vector3d flat = h.Step().touchdown[leg];
    h.ground.coeff << 0.02, 0.07, -0.05;  // z = 0.02 + 0.07 x - 0.05 y (a 4 deg, 3 deg slope)
    h.ground.z_initial = 0.015;
    const Vector3d td = h.Step().touchdown[leg];
    const double rise = 0.02 + 0.07 * td.x() - 0.05 * td.y() - 0.015;
    EXPECT_GT(std::abs(rise), 1e-3) << "leg " << leg;
    EXPECT_NEAR(td.z(), c.foot_radius + c.touchdown_z + rise, 1e-12) << "leg " << leg;
    EXPECT_LT((td - flat).head<2>().norm(), 1e-12) << "leg " << leg;
  }
}

// A capture-point check of the constants: at rest with zero command, the target is the
// predicted CoM plus the lateral offset only.
TEST(FootPlacement, AtRestStepsBesideTheCoM) {
  Harness h(ConstantVelocity());
  h.Step();
  h.Swing(kRight, 0.5);
  const FootTargets& t = h.Step();
  const Vector3d c = h.model.com_position();
  EXPECT_NEAR(t.touchdown[kRight].x(), c.x(), 1e-12);
  EXPECT_NEAR(t.touchdown[kRight].y(), c.y() - FootPlacementConfig{}.lateral_offset, 1e-12);
  EXPECT_NEAR(t.touchdown[kRight].z(), 0.020, 1e-15);
}

TEST(FootPlacement, StepsAreClamped) {
  const FootPlacementConfig c = ConstantVelocity();
  struct Case {
    Vector3d vel;
    int leg;
    double fwd, lat;  // expected offsets from the predicted CoM (heading frame), m
  };
  // Forward: step.x = (T_st / 2 + k_v) vx = (0.11 + k_v) vx. Lateral for the right leg:
  // -w + (0.11 + k_v) vy. Each case is far beyond its clamp for any k_v in [0, 0.3].
  const double w = FootPlacementConfig{}.lateral_offset, w_max = FootPlacementConfig{}.max_width;
  const Case cases[] = {
      {Vector3d(3.0, 0.0, 0), kRight, 0.20, -w},  // too long forward: max_step
      {Vector3d(-3.0, 0.0, 0), kLeft, -0.20, w},  // too long backward
      {Vector3d(0.0, 2.0, 0), kRight, 0.0, -0.05},   // would cross under the CoM: min_width
      {Vector3d(0.0, -2.0, 0), kLeft, 0.0, 0.05},    // left foot likewise
      {Vector3d(0.0, -3.0, 0), kRight, 0.0, -w_max},  // too wide: max_width
      {Vector3d(0.0, 3.0, 0), kLeft, 0.0, w_max},
  };
  for (const double yaw : {0.0, 1.2}) {
    const Vector2d heading(std::cos(yaw), std::sin(yaw)), left(-std::sin(yaw), std::cos(yaw));
    for (const Case& k : cases) {
      Harness h(c);
      // The velocity is given in the heading frame.
      const Vector2d vw = k.vel.x() * heading + k.vel.y() * left;
      const Vector3d vel(vw.x(), vw.y(), 0.0);
      h.state = Translating(vel, yaw);
      h.Step();
      h.Swing(k.leg, 0.4);
      const FootTargets& t = h.Step();
      const Vector2d c_td = h.model.com_position().head<2>() + vel.head<2>() * 0.6 * 0.18;
      const Vector2d d = t.touchdown[k.leg].head<2>() - c_td;
      EXPECT_NEAR(d.dot(heading), k.fwd, 1e-12) << k.vel.transpose() << " yaw " << yaw;
      EXPECT_NEAR(d.dot(left), k.lat, 1e-12) << k.vel.transpose() << " yaw " << yaw;
    }
  }
}

// Slippery ground: the lateral clamp is max_width + s (max_width_slip - max_width) for the slip
// level s; a step inside both clamps does not move, and s = 0 is the walk without it.
TEST(FootPlacement, SlipLevelNarrowsTheLateralClamp) {
  FootPlacementConfig c = ConstantVelocity();
  c.max_width = 0.30;
  c.max_width_slip = 0.15;
  for (const double s : {0.0, 0.4, 1.0}) {
    for (const auto& [vy, expected] : {std::pair{-3.0, -(0.30 + s * (0.15 - 0.30))}, {0.0, -c.lateral_offset}}) {
      Harness h(c);
      h.slip = s;
      const Vector3d vel(0.0, vy, 0.0);
      h.state = Translating(vel);
      h.Step();
      h.Swing(kRight, 0.4);
      const FootTargets& t = h.Step();
      const double c_td = h.model.com_position().y() + vy * 0.6 * 0.18;
      EXPECT_NEAR(t.touchdown[kRight].y() - c_td, expected, 1e-12) << "s " << s << " vy " << vy;
    }
  }
  // Out-of-range and non-finite levels: clamped to [0, 1], NaN as 0.
  for (const auto& [s, width] : {std::pair{5.0, 0.15}, {-1.0, 0.30}, {std::nan(""), 0.30}}) {
    Harness h(c);
    h.slip = s;
    h.state = Translating(Vector3d(0.0, -3.0, 0.0));
    h.Step();
    h.Swing(kRight, 0.4);
    const FootTargets& t = h.Step();
    EXPECT_NEAR(t.touchdown[kRight].y() - (h.model.com_position().y() - 3.0 * 0.6 * 0.18), -width, 1e-12) << s;
  }
}

TEST(FootPlacement, LiftoffIsRecordedAtTheSwingStart) {
  Harness h;
  h.Step();
  test::UpdateModel(&h.model, h.state);
  const Vector3d foot0 = h.model.foot_position(kRight);
  h.Swing(kRight, 0.0);
  const FootTargets& t0 = h.Step();
  EXPECT_LT((t0.liftoff[kRight] - foot0).norm(), 1e-12);
  // The robot moves on: the lift-off point stays where the foot left the ground.
  for (int k = 1; k < 10; ++k) {
    h.state = Translating(Vector3d(0.2, 0, 0), 0.0, Vector2d(0.01 * k, 0.0));
    h.Swing(kRight, 0.05 * k);
    const FootTargets& t = h.Step();
    EXPECT_GT((h.model.foot_position(kRight) - foot0).norm(), 0.005);
    EXPECT_LT((t.liftoff[kRight] - foot0).norm(), 1e-12) << k;
  }
  // Back in stance and swinging again: a new lift-off point.
  h.gait = GaitState{};
  h.Step();
  h.Swing(kRight, 0.0);
  const FootTargets& t2 = h.Step();
  EXPECT_LT((t2.liftoff[kRight] - h.model.foot_position(kRight)).norm(), 1e-12);
  EXPECT_GT((t2.liftoff[kRight] - foot0).norm(), 0.05);
}

TEST(FootPlacement, TargetIsFrozenAfterFreezeAfter) {
  const FootPlacementConfig c = ConstantVelocity();  // freeze_after 0.85
  Harness h(c);
  h.Step();
  h.Swing(kRight, 0.80);
  h.Step();
  // Before the freeze the target follows the state.
  h.state = Translating(Vector3d(0.3, 0.0, 0.0));
  h.Swing(kRight, 0.84);
  const Vector3d before = h.Step().touchdown[kRight];
  EXPECT_LT(
      (before - Expected(c, h.model.com_position(), Vector3d(0.3, 0, 0), Vector3d::Zero(), kRight, 0.84, 0.0)).norm(),
      1e-12);
  // After it the target holds whatever the state does.
  for (double s : {0.86, 0.9, 0.95, 0.99}) {
    h.state = Translating(Vector3d(-0.4, 0.3, 0.0), 0.0, Vector2d(0.05, 0.02));
    h.Swing(kRight, s);
    EXPECT_LT((h.Step().touchdown[kRight] - before).norm(), 1e-15) << s;
  }
}

// e_i integrates the low-passed (c_dot - v_d) over the walking ticks (period 2 ms), clamped to max_integral.
TEST(FootPlacement, IntegralOfTheVelocityError) {
  const FootPlacementConfig c = ConstantVelocity();
  Harness h(c);
  const Vector3d vel(0.25, -0.1, 0.0), vd(0.05, 0.0, 0.0);
  h.state = Translating(vel);
  h.command = vd;
  h.gait.walking = true;
  for (int k = 0; k < 49; ++k) h.Step();  // Update at t = 0 ... 96 ms with walking: 49 updates
  h.Swing(kRight, 0.3, true);
  const FootTargets& t = h.Step();  // + the update at 98 ms: 50 updates
  // The integrand is the error low-passed with tau = 0.2 s (band out of the way here):
  // e_i = e (t - tau (1 - exp(-t / tau))) at t = 0.1 s.
  const double t_int = 50 * kPeriod, tau = 0.2;
  const Vector2d integral = (vel - vd).head<2>() * (t_int - tau * (1.0 - std::exp(-t_int / tau)));
  EXPECT_LT((t.touchdown[kRight] - Expected(c, h.model.com_position(), vel, vd, kRight, 0.3, 0.0, integral)).norm(),
            2e-4 * c.k_i)
      << t.touchdown[kRight].transpose();
  // Clamped: after long enough the integral saturates at +-max_integral per axis.
  for (int k = 0; k < 4000; ++k) h.Step();
  h.Swing(kRight, 0.3, true);
  const Vector2d sat(c.max_integral, -c.max_integral);
  const FootTargets& t2 = h.Step();
  EXPECT_LT((t2.touchdown[kRight] - Expected(c, h.model.com_position(), vel, vd, kRight, 0.3, 0.0, sat)).norm(), 1e-12)
      << t2.touchdown[kRight].transpose();
}

// Anti-windup: the integrand is the error low-passed with tau = T/2 = 0.2 s and saturated at
// integral_band. For a constant error e from t = 0, e_f = e (1 - exp(-t / tau)), so
//   e_i(t) = e (t - tau (1 - exp(-t / tau)))                        while e_f < band,
//   e_i(t) = e_i(t_c) + band (t - t_c),  t_c = -tau ln(1 - band / e)  after it saturates.
TEST(FootPlacement, IntegralOfTheLowPassedSaturatedError) {
  FootPlacementConfig c = ConstantVelocity();
  c.integral_band = 0.05;
  c.max_integral = 10.0;  // out of the way
  const double tau = 0.2, t = 2.0;
  for (const double e : {0.03, 0.5}) {
    Harness h(c);
    const Vector3d vel(e, 0.0, 0.0);
    h.state = Translating(vel);
    h.gait.walking = true;
    for (int k = 0; k < 999; ++k) h.Step();
    h.Swing(kRight, 0.3, true);
    const FootTargets& out = h.Step();  // 1000 updates: 2 s
    const double integral = (out.touchdown[kRight] - Expected(c, h.model.com_position(), vel, Vector3d::Zero(), kRight, 0.3, 0.0)).x() / c.k_i;
    auto ramp = [&](double s) { return e * (s - tau * (1.0 - std::exp(-s / tau))); };
    double expected = ramp(t);
    if (e > c.integral_band) {
      const double t_c = -tau * std::log(1.0 - c.integral_band / e);
      expected = ramp(t_c) + c.integral_band * (t - t_c);
    }
    EXPECT_NEAR(integral, expected, 2e-3) << "e = " << e;
  }
}

// An external force f moves the pendulum's equilibrium by f z0 / (m g): with ext_tau = 0 (all of
// the force taken as sustained) every target shifts by that, for either rule, and a non-finite
// estimate is ignored.
TEST(FootPlacement, ExternalForceShiftsTheTargetsToTheEquilibrium) {
  for (const bool lip : {false, true}) {
    FootPlacementConfig c;
    c.lip_prediction = lip;
    c.ext_tau = 0.0;  // all of f_ext sustained
    for (int leg : {kLeft, kRight}) {
      Vector3d base[2];
      for (int with = 0; with < 2; ++with) {
        Harness h(c);
        h.state = Translating(Vector3d(0.1, 0.05, 0.0));
        if (with) h.wrench << 5.0, -10.0, 30.0, 1.0, 2.0, 3.0;
        h.Step();
        h.Swing(leg, 0.3);
        base[with] = h.Step().touchdown[leg];
        if (with) {
          const Vector3d com = h.model.com_position();
          const Vector2d shift = Vector2d(5.0, -10.0) * com.z() / (h.model.total_mass() * 9.81);
          EXPECT_LT(((base[1] - base[0]).head<2>() - shift).norm(), 1e-12) << "lip " << lip << " leg " << leg;
          EXPECT_EQ(base[1].z(), base[0].z());
          h.wrench(0) = std::nan("");
          h.Swing(leg, 0.35);
          EXPECT_TRUE(h.Step().touchdown[leg].allFinite());
        }
      }
    }
  }
}

// With ext_tau > 0 (and no transient part) the shift reads f_ext through a first-order low pass:
// after the force steps on, the remaining shift (full - shift) shrinks by a = tau / (tau + dt) every tick (the discrete
// filter's closed form), reaches the full equilibrium shift f z0 / (m g) after many tau, and a
// non-finite estimate leaves it where it was.
TEST(FootPlacement, ExtTauLowPassesTheForceShift) {
  FootPlacementConfig c;
  c.ext_tau = 0.4;
  c.ext_transient = 0.0;  // the transient part ignored: the shift is the low-passed force's alone
  const Vector2d f(5.0, -10.0);
  Harness base(c), h(c);
  for (Harness* x : {&base, &h}) {
    x->state = Translating(Vector3d(0.1, 0.05, 0.0));
    x->Swing(kLeft, 0.3);  // not walking: the velocity integral stays 0, the target stays live
  }
  h.wrench.head<2>() = f;
  auto shift = [&] { return Vector2d((h.Step().touchdown[kLeft] - base.Step().touchdown[kLeft]).head<2>()); };
  shift();
  shift();  // from here both have lifted off and updated
  const Vector2d full = f * h.model.com_position().z() / (h.model.total_mass() * 9.81);
  const double a = c.ext_tau / (c.ext_tau + kPeriod);
  Vector2d prev = shift();
  EXPECT_LT(prev.norm(), 0.02 * full.norm());
  for (int k = 0; k < 300; ++k) {
    const Vector2d now = shift();
    EXPECT_LT(((full - now) - a * (full - prev)).norm(), 1e-9 * full.norm()) << "tick " << k;
    prev = now;
  }
  for (int k = 0; k < 2000; ++k) prev = shift();  // 4 s more: about 10 tau in all
  EXPECT_LT((prev - full).norm(), 1e-3 * full.norm());
  h.wrench(0) = std::nan("");
  const Vector2d held = shift();
  EXPECT_LT((held - prev).norm(), 1e-12);
  EXPECT_TRUE(held.allFinite());
}

// With the defaults (ext_tau 0.4 s, ext_transient 0.05 s) a force that has just come on moves the
// targets along it by less than its equilibrium shift f z0 / (m g) (the transient part counts by
// its expected push over the rest of the swing, not as a new equilibrium), a force held for 4 s
// (10 ext_tau) moves them by the full equilibrium shift, and once the force is gone nothing of it
// persists: the targets are those of the run without it on the next tick.
TEST(FootPlacement, AForceCountsAsSustainedOnlyWhileItLasts) {
  for (const bool lip : {false, true}) {
    FootPlacementConfig c;
    c.lip_prediction = lip;
    const Vector2d f(8.0, -6.0);
    Harness base(c), h(c);
    for (Harness* x : {&base, &h}) {
      x->state = Translating(Vector3d(0.1, 0.05, 0.0));
      x->Swing(kLeft, 0.3);  // not walking: the velocity integral stays 0, the target stays live
    }
    auto shift = [&] { return Vector2d((h.Step().touchdown[kLeft] - base.Step().touchdown[kLeft]).head<2>()); };
    shift();
    shift();
    const Vector2d full = f * h.model.com_position().z() / (h.model.total_mass() * 9.81);
    h.wrench.head<2>() = f;
    const Vector2d first = shift();
    EXPECT_GT(first.dot(full), 0.0) << "lip " << lip;
    EXPECT_LT(first.norm(), 0.5 * full.norm()) << "lip " << lip;
    Vector2d held;
    for (int k = 0; k < 2000; ++k) held = shift();
    EXPECT_LT((held - full).norm(), 1e-3 * full.norm()) << "lip " << lip;
    h.wrench.head<2>().setZero();
    EXPECT_LT(shift().norm(), 1e-12) << "lip " << lip;
  }
}

TEST(FootPlacement, BadParametersThrow) {
  auto make = [](FootPlacementConfig c) { FootPlacement f("fp", c, kPeriod); };
  FootPlacementConfig c;
  c.min_width = 0.4;  // > max_width
  EXPECT_THROW(make(c), InputError);
  c = {};
  c.min_width = -0.1;
  EXPECT_THROW(make(c), InputError);
  c = {};
  c.max_step = 0.0;
  EXPECT_THROW(make(c), InputError);
  c = {};
  c.k_y = -0.1;
  EXPECT_THROW(make(c), InputError);
  c = {};
  c.integral_band = -0.01;
  EXPECT_THROW(make(c), InputError);
  c = {};
  c.k_ext = 3.0;
  EXPECT_THROW(make(c), InputError);
  c = {};
  c.ext_tau = -0.1;
  EXPECT_THROW(make(c), InputError);
  c = {};
  c.ext_transient = -0.01;
  EXPECT_THROW(make(c), InputError);
  c.ext_transient = std::nan("");
  EXPECT_THROW(make(c), InputError);
  c = {};
  c.max_width_slip = 0.04;  // <= min_width
  EXPECT_THROW(make(c), InputError);
  c.max_width_slip = 0.35;  // > max_width
  EXPECT_THROW(make(c), InputError);
  c = {};
  c.ext_shift_max = -0.01;
  EXPECT_THROW(make(c), InputError);
  c.ext_shift_max = std::nan("");
  EXPECT_THROW(make(c), InputError);
  EXPECT_NO_THROW(make(FootPlacementConfig{}));
}

// y_ddot = omega^2 y by classical RK4 with `n` steps: an integration independent of the closed form.
Vector2d Rk4Lip(Vector2d x, double omega, double t, int n = 2000) {
  const double h = t / n, w2 = omega * omega;
  auto f = [w2](const Vector2d& s) { return Vector2d(s(1), w2 * s(0)); };
  for (int k = 0; k < n; ++k) {
    const Vector2d k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2), k4 = f(x + h * k3);
    x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}

TEST(FootPlacement, LipPredictionIsTheSolutionOfThePendulum) {
  for (const double omega : {4.4, 5.1}) {
    for (const Vector2d& x0 : {Vector2d(0.12, -0.3), Vector2d(-0.05, 0.8), Vector2d(0.0, 0.0)}) {
      for (const double t : {0.0, 0.05, 0.18}) {
        EXPECT_LT((FootPlacement::LipPredict(x0(0), x0(1), omega, t) - Rk4Lip(x0, omega, t)).norm(), 1e-12);
      }
    }
  }
}

// y'' = omega^2 y + e^{-s / tau} from rest, integrated numerically (RK4): {y, y_dot} after t.
Vector2d Rk4Forced(double tau, double omega, double t, int n = 4000) {
  const double h = t / n, w2 = omega * omega;
  auto f = [&](double s, const Vector2d& x) { return Vector2d(x(1), w2 * x(0) + std::exp(-s / tau)); };
  Vector2d x = Vector2d::Zero();
  for (int k = 0; k < n; ++k) {
    const double s = k * h;
    const Vector2d k1 = f(s, x), k2 = f(s + 0.5 * h, x + 0.5 * h * k1), k3 = f(s + 0.5 * h, x + 0.5 * h * k2),
                   k4 = f(s + h, x + h * k3);
    x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}

// The transient's closed form against the integrated ODE: the double integrator (omega = 0), the
// pendulum, the resonant case 1 / tau = omega and next to it; no transient (tau = 0) moves nothing.
TEST(FootPlacement, TransientResponseSolvesTheForcedPendulum) {
  for (const double omega : {0.0, 4.4, 5.1}) {
    for (const double tau : {0.02, 0.05, 0.3, omega > 0 ? 1.0 / omega : 0.1, omega > 0 ? 1.0 / omega * (1 + 1e-7) : 0.2}) {
      for (const double t : {0.01, 0.1, 0.2}) {
        const Vector2d exact = FootPlacement::TransientResponse(tau, omega, t), rk4 = Rk4Forced(tau, omega, t);
        EXPECT_LT((exact - rk4).norm(), 1e-9 * std::max(1.0, rk4.norm())) << "omega " << omega << " tau " << tau << " t " << t;
      }
    }
  }
  // A long time after it decays, the double integrator's velocity holds the impulse tau.
  EXPECT_NEAR(FootPlacement::TransientResponse(0.05, 0.0, 2.0)(1), 0.05, 1e-12);
  EXPECT_EQ(FootPlacement::TransientResponse(0.0, 5.0, 0.1), Vector2d::Zero());
  EXPECT_EQ(FootPlacement::TransientResponse(0.05, 5.0, 0.0), Vector2d::Zero());
}

// The transient part moves the target by its push over the rest of the swing and by its
// equilibrium shift, DCM-weighted and clipped to ext_shift_max: with ext_tau = 10 s a force just
// on is almost all transient, and on the forward rule the target moves by f_t Y / m + f_t Y_dot / m
// (T_st / 2 + k_v) + f_s / (m omega0^2) + sat(omega0 int_0^inf e^{-omega0 s} f_t e^{-(t_rem + s) /
// tau_t} ds / (m omega0^2)), (Y, Y_dot) and the integral evaluated here numerically. Early in the
// swing the shift is below the clip; later (and at its end, t_rem -> 0) it is the clip, along f_t.
TEST(FootPlacement, ATransientMovesTheTargetByItsPushOverTheSwingAndAClippedShift) {
  FootPlacementConfig c = ConstantVelocity();
  c.ext_tau = 10.0;
  c.freeze_after = 1.0;
  const Vector2d f(30.0, -20.0);
  for (const double progress : {0.3, 0.7, 0.9999}) {
    Harness base(c), h(c);
    for (Harness* x : {&base, &h}) {
      x->state = Translating(Vector3d(0.1, 0.05, 0.0));
      x->Swing(kLeft, progress, true);
    }
    base.Step();
    h.Step();  // the lift-off tick, no force yet
    h.wrench.head<2>() = f;
    const Vector2d moved = (h.Step().touchdown[kLeft] - base.Step().touchdown[kLeft]).head<2>();
    const double m = h.model.total_mass(), z = h.model.com_position().z(), w0 = std::sqrt(9.81 / z);
    const double t_rem = (1.0 - progress) * 0.18, T_st = 0.22, tau = c.ext_transient;
    const Vector2d f_s = f * (kPeriod / (c.ext_tau + kPeriod));  // the low pass after its first sample
    const Vector2d f_t = f - f_s;
    const Vector2d y = Rk4Forced(tau, 0.0, t_rem);
    double weight = 0.0;  // omega0 int_0^inf e^{-omega0 s} e^{-(t_rem + s) / tau} ds, midpoint rule to 2 s
    const int n = 200000;
    for (int k = 0; k < n; ++k) {
      const double s = (k + 0.5) * 2.0 / n;
      weight += w0 * std::exp(-w0 * s - (t_rem + s) / tau) * 2.0 / n;
    }
    Vector2d shift_t = weight * f_t * z / (m * 9.81);
    const bool clipped = shift_t.norm() > c.ext_shift_max;
    if (clipped) shift_t *= c.ext_shift_max / shift_t.norm();
    const Vector2d expected = f_t * (y(0) + y(1) * (T_st / 2 + c.k_v)) / m + f_s * z / (m * 9.81) + shift_t;
    EXPECT_LT((moved - expected).norm(), 1e-6) << "progress " << progress;
    EXPECT_EQ(clipped, progress > 0.5) << "progress " << progress;  // 2.6 mm at 0.3, 1.1 cm at 0.7
  }
}

// The persisting part of a force: what the force and its low pass share.
TEST(FootPlacement, PersistingIsTheSharedPartOfForceAndLowPass) {
  EXPECT_EQ(FootPlacement::Persisting(40.0, 10.0), 10.0);   // a push still on: the low pass has not caught up
  EXPECT_EQ(FootPlacement::Persisting(0.0, 10.0), 0.0);     // a push that is over: nothing persists
  EXPECT_EQ(FootPlacement::Persisting(-6.0, -8.0), -6.0);   // a force fading: no more than is left
  EXPECT_EQ(FootPlacement::Persisting(5.0, -3.0), 0.0);     // reversed
  EXPECT_EQ(FootPlacement::Persisting(7.0, 7.0), 7.0);      // sustained
}

// Landing w beside the CoM with the CoM moving towards the new foot at v*, the pendulum returns
// to w with the velocity reversed after the single support T_sw: the period-2 orbit.
TEST(FootPlacement, OrbitVelocityClosesThePeriodTwoOrbit) {
  for (const double w : {0.08, 0.12}) {
    for (const double omega : {4.4, 5.1}) {
      const double v = FootPlacement::OrbitVelocity(w, omega, 0.18);
      EXPECT_GT(v, 0.0);
      const Vector2d end = Rk4Lip(Vector2d(-w, v), omega, 0.18);
      EXPECT_NEAR(end(0), -w, 1e-10);
      EXPECT_NEAR(end(1), -v, 1e-10);
    }
  }
}

// The lateral target of the default (LIP) rule, evaluated here with the numerically integrated
// pendulum about the stance foot: p_td,lat = p_s + y_td +- w + k_y (y_dot_td -+ v* - v_d,lat).
TEST(FootPlacement, LateralTargetFollowsTheLipRule) {
  const FootPlacementConfig c;
  ASSERT_TRUE(c.lip_prediction);
  for (const double yaw : {0.0, 0.7}) {
    const Vector2d heading(std::cos(yaw), std::sin(yaw)), left(-std::sin(yaw), std::cos(yaw));
    for (const double vy : {-0.4, 0.0, 0.6}) {
      for (int leg : {kLeft, kRight}) {
        Harness h(c);
        const Vector2d vw = 0.1 * heading + vy * left;
        const Vector3d vel(vw.x(), vw.y(), 0.0), vd(0.05 * heading.x(), 0.05 * heading.y(), 0.0);
        h.state = Translating(vel, yaw, Vector2d(0.2, -0.1));
        h.command = vd;
        h.Step();
        const double progress = 0.3, t_rem = (1 - progress) * 0.18;
        h.Swing(leg, progress);
        const FootTargets& t = h.Step();
        const int st = 1 - leg;
        const Vector3d com = h.model.com_position(), ps = h.model.foot_position(st);
        const double omega = std::sqrt(9.81 / (com.z() - (ps.z() - c.foot_radius)));
        const Vector2d td = Rk4Lip(Vector2d((com - ps).head<2>().dot(left), vy), omega, t_rem);
        const double side = leg == kLeft ? 1.0 : -1.0;
        const double v_star = FootPlacement::OrbitVelocity(c.lateral_offset, omega, 0.18);
        const double lat = side * std::clamp(side * (side * c.lateral_offset + c.k_y * (td(1) - side * v_star)), c.min_width,
                                             c.max_width);
        const double expected_lat = ps.head<2>().dot(left) + td(0) + lat;
        EXPECT_NEAR(t.touchdown[leg].head<2>().dot(left), expected_lat, 1e-9) << "yaw " << yaw << " vy " << vy << " leg " << leg;
        // Forward: the constant-velocity rule as before.
        const double fwd = std::clamp(0.1 * 0.11 + c.k_v * 0.05, -c.max_step, c.max_step);
        EXPECT_NEAR(t.touchdown[leg].head<2>().dot(heading), (com.head<2>() + vw * t_rem).dot(heading) + fwd, 1e-9);
      }
    }
  }
}

}  // namespace
}  // namespace braver
