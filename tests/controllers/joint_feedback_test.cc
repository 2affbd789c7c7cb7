#include "systems/controllers/joint_feedback.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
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

  explicit Harness(const Vector6d& limits = Limits(), const std::function<void(JointFeedbackConfig*)>& tweak = {}) {
    config.kp_stance << 20.0, 25.0, 30.0;
    config.kd_stance << 0.8, 0.9, 1.0;
    config.kp_swing << 60.0, 65.0, 70.0;
    config.kd_swing << 1.5, 1.6, 1.7;
    if (tweak) tweak(&config);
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
  double Chatter() const { return sim->context().Get(fb->chatter()); }
  // Eqs. 30-31 with the gains of each leg's phase (soft: the chatter guard's gains; softer: its
  // persistent-chatter swing gains).
  Vector6d Expected(bool soft = false, bool softer = false) const {
    const double sw = softer ? config.chatter_scale_2 : (soft ? config.chatter_scale : 1.0);
    const double st = soft || softer ? config.chatter_kd_stance_scale : 1.0;
    Vector6d tau;
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d kp = gait.stance[i] ? config.kp_stance : Eigen::Vector3d(sw * config.kp_swing);
      const Eigen::Vector3d kd = gait.stance[i] ? Eigen::Vector3d(st * config.kd_stance) : Eigen::Vector3d(sw * config.kd_swing);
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

// The chatter guard: joint rates alternating +-a about their mean every sample (an oscillation at
// half the sample rate) have d_k = +-4a, so E settles at 16 a^2 with the time constant
// chatter_tau. Below the threshold the gains stay; above it, within the armed window, the soft
// gains latch (swing x chatter_scale, stance kd x chatter_kd_stance_scale) and stay after the
// oscillation stops. Only the joints of a leg in swing latch it (a touch-down rings in the leg
// entering stance); E is every joint's.
void Alternate(Harness* h, const Vector6d& mean, double a, int samples, int joint = 2) {  // 2: the left knee
  for (int k = 0; k < samples; ++k) {
    h->state.v(6 + joint) = mean(joint) + ((k % 2) ? a : -a);
    h->Step();
  }
}

TEST(JointFeedback, ChatterGuardLatchesTheSoftGainsAboveTheThreshold) {
  for (double ratio : {0.5, 4.0}) {  // 16 a^2 / chatter_threshold
    Harness h(Limits(), [](JointFeedbackConfig* c) { c->chatter_persist_s = 10.0; });  // level 1 only
    h.gait.stance[kRight] = false;  // right leg in swing
    const Vector6d mean = h.state.v.tail<6>();
    for (int k = 0; k < 5; ++k) h.Step();
    EXPECT_EQ(h.Chatter(), 0.0) << "constant rates have no second difference";
    const double a = std::sqrt(ratio * h.config.chatter_threshold / 16.0);
    Alternate(&h, mean, a, 200, 5);  // the right (swing) knee; 200 samples = 9.5 chatter_tau: E within 1e-4 of 16 a^2
    EXPECT_NEAR(h.Chatter(), 16.0 * a * a, 1e-3 * 16.0 * a * a) << ratio;
    h.state.v.tail<6>() = mean;  // the oscillation stops
    for (int k = 0; k < 400; ++k) h.Step();
    EXPECT_LT(h.Chatter(), 1e-3 * h.config.chatter_threshold);
    const bool soft = ratio > 1.0;
    const Vector6d tau = h.Step();
    EXPECT_LT((tau - h.Expected(soft)).norm(), 1e-12) << ratio << ": " << tau.transpose() << "\n" << h.Expected(soft).transpose();
    EXPECT_GT((h.Expected(true) - h.Expected(false)).norm(), 0.1);  // the two gain sets differ here
  }
}

// Chatter that stays above the threshold longer than chatter_persist_s latches the softer swing
// gains (chatter_scale_2): with 16 a^2 = 4 x the threshold E passes the
// threshold after tau ln(4/3) = 11.5 ms and stays above: 200 samples (0.4 s) pass 0.03 s.
TEST(JointFeedback, PersistentChatterLatchesTheSofterSwingGains) {
  for (double persist : {0.03, 10.0}) {
    Harness h(Limits(), [persist](JointFeedbackConfig* c) { c->chatter_persist_s = persist; });
    h.gait.stance[kRight] = false;
    const Vector6d mean = h.state.v.tail<6>();
    Alternate(&h, mean, std::sqrt(4.0 * h.config.chatter_threshold / 16.0), 200, 5);
    h.state.v.tail<6>() = mean;
    const bool softer = persist < 1.0;
    EXPECT_LT((h.Step() - h.Expected(true, softer)).norm(), 1e-12) << persist;
    EXPECT_GT((h.Expected(true, true) - h.Expected(true, false)).norm(), 0.1);  // the two differ here
  }
}

// A stance leg's ringing (a touch-down impact) does not latch the guard, however strong; the same
// oscillation on the swing leg does.
TEST(JointFeedback, ChatterGuardReadsOnlyTheSwingLegs) {
  for (int joint : {0, 1, 2, 3, 4, 5}) {
    Harness h;
    h.gait.stance[kRight] = false;  // right leg (joints 3-5) in swing, left (0-2) in stance
    const Vector6d mean = h.state.v.tail<6>();
    Alternate(&h, mean, std::sqrt(10.0 * h.config.chatter_threshold / 16.0), 200, joint);
    EXPECT_GT(h.Chatter(), 5.0 * h.config.chatter_threshold) << joint;
    h.state.v.tail<6>() = mean;
    const bool soft = joint >= 3;  // 10 x the threshold for 0.4 s: persistent, the softer gains
    EXPECT_LT((h.Step() - h.Expected(soft, soft)).norm(), 1e-12) << joint;
  }
}

// The guard is armed over the first chatter_arm_s only: the same oscillation later changes nothing.
TEST(JointFeedback, ChatterGuardIsDisarmedAfterItsWindow) {
  Harness h(Limits(), [](JointFeedbackConfig* c) { c->chatter_arm_s = 0.05; });
  h.gait.stance[kRight] = false;  // the right knee in swing: it would latch inside the window
  const Vector6d mean = h.state.v.tail<6>();
  for (int k = 0; k < 40; ++k) h.Step();  // 80 ms
  Alternate(&h, mean, std::sqrt(10.0 * h.config.chatter_threshold / 16.0), 200, 5);
  EXPECT_GT(h.Chatter(), 5.0 * h.config.chatter_threshold);
  h.state.v.tail<6>() = mean;
  EXPECT_LT((h.Step() - h.Expected(false)).norm(), 1e-12);
  // chatter_threshold 0: no guard at all, inside the window too.
  Harness off(Limits(), [](JointFeedbackConfig* c) { c->chatter_threshold = 0.0; });
  off.gait.stance[kRight] = false;
  Alternate(&off, mean, 10.0, 200, 5);
  off.state.v.tail<6>() = mean;
  EXPECT_LT((off.Step() - off.Expected(false)).norm(), 1e-12);
}

// A lost (non-finite) rate sample neither feeds the guard's power nor resets it.
TEST(JointFeedback, ChatterGuardSkipsNonFiniteRates) {
  Harness h;
  const Vector6d mean = h.state.v.tail<6>();
  Alternate(&h, mean, 1.0, 100);
  h.state.v(7) = kNaN;
  h.Step();  // the output shows the state of the last sample's update
  const double e = h.Chatter();
  EXPECT_GT(e, 10.0);
  for (int k = 0; k < 3; ++k) {
    h.Step();
    EXPECT_EQ(h.Chatter(), e) << k;
  }
  EXPECT_TRUE(std::isfinite(h.Chatter()));
}

TEST(JointFeedback, BadChatterGuardSettingsNameTheKey) {
  const std::pair<const char*, std::function<void(JointFeedbackConfig*)>> cases[] = {
      {"chatter_threshold", [](JointFeedbackConfig* c) { c->chatter_threshold = -1.0; }},
      {"chatter_tau", [](JointFeedbackConfig* c) { c->chatter_tau = -0.1; }},
      {"chatter_arm_s", [](JointFeedbackConfig* c) { c->chatter_arm_s = kNaN; }},
      {"chatter_scale", [](JointFeedbackConfig* c) { c->chatter_scale = 0.0; }},
      {"chatter_kd_stance_scale", [](JointFeedbackConfig* c) { c->chatter_kd_stance_scale = 1.5; }},
      {"chatter_scale_2", [](JointFeedbackConfig* c) { c->chatter_scale_2 = 0.5; }},
      {"chatter_persist_s", [](JointFeedbackConfig* c) { c->chatter_persist_s = -1.0; }},
  };
  for (const auto& [key, bad] : cases) {
    JointFeedbackConfig c;
    bad(&c);
    try {
      JointFeedback("fb", c, Limits(), kPeriod);
      ADD_FAILURE() << key << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace braver
