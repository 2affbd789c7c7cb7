#include "systems/controllers/joint_feedback.h"

#include <gtest/gtest.h>

#include <limits>
#include <memory>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/controllers/controller_test_util.h"

namespace braver {
namespace {

using test::kPeriod;
using test::ValueSource;

constexpr int kLeft = 0, kRight = 1;
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

Vector6d Limits() { return Vector6d::Constant(40.0); }

struct Harness {
  JointCommand command;
  JointReference reference;
  RobotState state;
  GaitState gait;
  JointFeedbackConfig config;
  std::unique_ptr<Diagram> diagram;
  std::unique_ptr<Simulator> sim;
  JointFeedback* fb = nullptr;

  explicit Harness(const Vector6d& limits = Limits()) {
    config.kp_stance << 20.0, 25.0, 30.0;
    config.kd_stance << 0.8, 0.9, 1.0;
    config.kp_swing << 60.0, 65.0, 70.0;
    config.kd_swing << 1.5, 1.6, 1.7;
    command.tau << 1.0, -2.0, 3.0, -0.5, 0.7, 2.5;
    reference.q << 0.02, -0.68, 1.32, -0.01, -0.72, 1.27;
    reference.qd << 0.1, -0.2, 0.3, 0.0, 0.5, -0.4;
    state.q.tail<6>() << 0.0, -0.7, 1.3, 0.0, -0.7, 1.3;
    state.v.tail<6>() << 0.05, 0.1, -0.2, 0.3, 0.2, 0.1;
    DiagramBuilder b("d");
    auto& cs = b.Add<ValueSource<JointCommand>>("command", &command);
    auto& rs = b.Add<ValueSource<JointReference>>("reference", &reference);
    auto& xs = b.Add<ValueSource<RobotState>>("state", &state);
    auto& gs = b.Add<ValueSource<GaitState>>("gait", &gait);
    fb = &b.Add<JointFeedback>("fb", config, limits, kPeriod);
    b.Connect(cs.y(), fb->command());
    b.Connect(rs.y(), fb->reference());
    b.Connect(xs.y(), fb->state());
    b.Connect(gs.y(), fb->gait());
    diagram = b.Build();
    sim = std::make_unique<Simulator>(*diagram);
    sim->Initialize();
    sim->AdvanceTo(0.5e-3);  // between samples: each Step() is one sample and its Update()
  }
  const Vector6d& Step() {
    sim->AdvanceTo(sim->time() + kPeriod);
    return Tau();
  }
  const Vector6d& Tau() const { return sim->context().Get(fb->tau()); }
  double Faults() const { return sim->context().Get(fb->faults()); }
  // Eqs. 30-31 with the gains of each leg's phase.
  Vector6d Expected() const {
    Vector6d tau;
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d kp = gait.stance[i] ? config.kp_stance : config.kp_swing;
      const Eigen::Vector3d kd = gait.stance[i] ? config.kd_stance : config.kd_swing;
      for (int j = 0; j < 3; ++j) {
        const int k = 3 * i + j;
        tau(k) =
            command.tau(k) + kp(j) * (reference.q(k) - state.q(7 + k)) + kd(j) * (reference.qd(k) - state.v(6 + k));
      }
    }
    return tau;
  }
};

TEST(JointFeedback, PdAroundTheTorqueCommandWithStanceGains) {
  Harness h;
  const Vector6d tau = h.Step();
  EXPECT_LT((tau - h.Expected()).norm(), 1e-12) << tau.transpose() << "\n" << h.Expected().transpose();
  // Spot check one entry by hand: left hip, stance: -2 + 25 (0.02) + 0.9 (-0.3) = -1.77.
  EXPECT_NEAR(tau(1), -2.0 + 25.0 * 0.02 + 0.9 * (-0.2 - 0.1), 1e-12);
  EXPECT_EQ(h.Faults(), 0.0);
}

TEST(JointFeedback, SwingGainsPerLeg) {
  for (int swing : {kLeft, kRight}) {
    Harness h;
    h.gait.stance[swing] = false;
    const Vector6d tau = h.Step();
    EXPECT_LT((tau - h.Expected()).norm(), 1e-12) << swing;
    // Right knee in swing: 2.5 + 70 (1.27 - 1.3) + 1.7 (-0.4 - 0.1) = -0.45.
    if (swing == kRight) {
      EXPECT_NEAR(tau(5), 2.5 + 70.0 * (-0.03) + 1.7 * (-0.5), 1e-12);
      // The stance leg keeps the stance gains: left knee 3 + 30 (0.02) + 1.0 (0.5) = 4.1.
      EXPECT_NEAR(tau(2), 3.0 + 30.0 * 0.02 + 1.0 * 0.5, 1e-12);
    }
  }
}

TEST(JointFeedback, SaturatesAtTheEffortLimits) {
  Vector6d limits;
  limits << 40.0, 30.0, 20.0, 40.0, 30.0, 20.0;
  Harness h(limits);
  h.command.tau << 100.0, -100.0, 19.0, -41.0, 29.0, -500.0;
  h.reference.q = h.state.q.tail<6>();
  h.reference.qd = h.state.v.tail<6>();
  const Vector6d tau = h.Step();
  Vector6d expected;
  expected << 40.0, -30.0, 19.0, -40.0, 29.0, -20.0;
  EXPECT_LT((tau - expected).norm(), 1e-12) << tau.transpose();
  // Saturation after the feedback term: a large position error saturates too.
  h.command.tau.setZero();
  h.reference.q(2) += 10.0;  // 30 N m/rad * 10 rad
  EXPECT_NEAR(h.Step()(2), 20.0, 1e-12);
}

TEST(JointFeedback, BadLimitsThrow) {
  Vector6d l = Limits();
  l(3) = 0.0;
  EXPECT_THROW(JointFeedback("fb", JointFeedbackConfig{}, l, kPeriod), InputError);
  l(3) = -1.0;
  EXPECT_THROW(JointFeedback("fb", JointFeedbackConfig{}, l, kPeriod), InputError);
}

// Every non-finite input: the output holds the last finite tau* and the fault is counted.
TEST(JointFeedback, NonFiniteInputsHoldTheLastOutputAndCount) {
  struct Case {
    const char* name;
    void (*poison)(Harness*);
  };
  const Case cases[] = {
      {"command.tau NaN", [](Harness* h) { h->command.tau(1) = kNaN; }},
      {"command.tau inf", [](Harness* h) { h->command.tau(4) = kInf; }},
      {"reference.q NaN", [](Harness* h) { h->reference.q(0) = kNaN; }},
      {"state.q NaN", [](Harness* h) { h->state.q(9) = kNaN; }},
      {"state.v NaN", [](Harness* h) { h->state.v(8) = kNaN; }},
  };
  for (const Case& c : cases) {
    Harness h;
    const Vector6d good = h.Step();
    ASSERT_TRUE(good.allFinite());
    c.poison(&h);
    for (int k = 1; k <= 2; ++k) {
      const Vector6d& tau = h.Step();
      EXPECT_TRUE(tau.allFinite()) << c.name;
      EXPECT_EQ(tau, good) << c.name;
      EXPECT_EQ(h.Faults(), k) << c.name << ": the fault is not counted";
    }
  }
}

// BUG: a non-finite q_dot^d is held (tau* is non-finite, so the last output is kept) but not
// counted: CalcFaults checks command.tau, reference.q, state.q and state.v, not reference.qd.
// Fix: add ctx.input(reference_).qd.allFinite() to the check (or count whenever the unclamped
// tau* is not finite).
TEST(JointFeedback, NonFiniteVelocityReferenceIsCounted) {
  Harness h;
  const Vector6d good = h.Step();
  h.reference.qd(5) = kNaN;
  const Vector6d& tau = h.Step();
  EXPECT_EQ(tau, good);
  EXPECT_EQ(h.Faults(), 1.0);
}

// After a fault the block recovers with the next finite inputs.
TEST(JointFeedback, RecoversAfterAFault) {
  Harness h;
  h.Step();
  const JointCommand ok = h.command;
  h.command.tau(0) = kNaN;
  h.Step();
  h.command = ok;
  h.command.tau(0) += 1.0;
  const Vector6d tau = h.Step();
  EXPECT_LT((tau - h.Expected()).norm(), 1e-12);
  EXPECT_EQ(h.Faults(), 1.0);
}

}  // namespace
}  // namespace braver
