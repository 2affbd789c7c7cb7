#include "systems/controllers/gait_scheduler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"

namespace braver {
namespace {

constexpr int kLeft = 0, kRight = 1;
constexpr double kT = 0.4, kStance = 0.22, kSwing = 0.18, kDouble = 0.02, kStart = 0.3;

// The right-first gait from 0.3 s (the default): most tests below are written for it.
GaitConfig RightFirst() {
  GaitConfig c;
  c.start_s = kStart;
  c.first_leg = kRight;
  return c;
}
GaitScheduler Default() { return GaitScheduler("gait", RightFirst(), 2e-3); }

// While standing the gait says when the first lift-off comes and which leg lifts off; walking,
// start_in is 0.
TEST(GaitScheduler, StartInCountsDownToTheFirstLiftOff) {
  const GaitScheduler gait = Default();
  for (double t = 0.0; t < 0.6; t += 0.01) {
    const GaitState g = gait.At(t);
    EXPECT_EQ(g.first_leg, kRight);
    EXPECT_NEAR(g.start_in, std::max(0.0, kStart - t), 1e-12) << t;
    EXPECT_EQ(g.walking, t >= kStart) << t;
  }
  const GaitState g = gait.At(0.05, 0.1, kLeft);
  EXPECT_EQ(g.first_leg, kLeft);
  EXPECT_NEAR(g.start_in, 0.05, 1e-15);
}

// The short stand (start_s 0.1, first_leg left): the left leg lifts off at 0.1 s, the right one
// at 0.3 s, and from then on every leg's phase is that of the right-first gait from 0.3 s.
TEST(GaitScheduler, ShortStandStartsLeftAtATenthOfASecondInTheRightFirstPhase) {
  GaitConfig c;
  c.start_s = 0.1;
  c.first_leg = kLeft;
  const GaitScheduler gait("gait", c, 2e-3), right_first = Default();
  for (double t = 0.0; t < 0.1 - 1e-9; t += 0.001) {
    EXPECT_FALSE(gait.At(t).walking) << t;
    EXPECT_TRUE(gait.At(t).stance[kLeft] && gait.At(t).stance[kRight]) << t;
  }
  // Left swings in [0.1, 0.28), right first in [0.3, 0.48).
  for (double t = 0.10025; t < 0.3; t += 0.0005) {
    const GaitState g = gait.At(t);
    EXPECT_TRUE(g.walking) << t;
    EXPECT_EQ(!g.stance[kLeft], t < 0.1 + kSwing) << t;
    EXPECT_TRUE(g.stance[kRight]) << t;
  }
  EXPECT_FALSE(gait.At(0.30025).stance[kRight]);
  for (double t = kStart; t < kStart + 3 * kT; t += 0.0013) {
    const GaitState a = gait.At(t), b = right_first.At(t);
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(a.phase[i] - std::round(a.phase[i] - b.phase[i]), b.phase[i], 1e-9) << t;
      EXPECT_EQ(a.stance[i], b.stance[i]) << t;
    }
  }
  // Before the start, the first leg's (left) planned force ramps down: progress 0.5 -> 1.
  EXPECT_NEAR(gait.At(0.0).stance_progress[kLeft], 1.0 - 0.1 / kStance, 1e-12);
  EXPECT_NEAR(gait.At(0.0).stance_progress[kRight], 0.5, 1e-12);
}

TEST(GaitScheduler, DefaultsAreThePapersGait) {
  const GaitState g = Default().At(1.0);
  EXPECT_NEAR(g.stance_duration, kStance, 1e-12);
  EXPECT_NEAR(g.swing_duration, kSwing, 1e-12);
}

TEST(GaitScheduler, BothLegsStandBeforeStart) {
  const GaitScheduler gait = Default();
  for (double t = 0.0; t < kStart - 1e-9; t += 0.001) {
    const GaitState g = gait.At(t);
    EXPECT_FALSE(g.walking) << t;
    for (int i = 0; i < 2; ++i) {
      EXPECT_TRUE(g.stance[i]) << t;
      EXPECT_EQ(g.swing_progress[i], 0.0) << t;
      EXPECT_GE(g.stance_progress[i], 0.0);
      EXPECT_LE(g.stance_progress[i], 1.0);
    }
  }
  EXPECT_TRUE(gait.At(kStart).walking);
}

// Sample the gait densely over several cycles (offsets of 0.25 ms from the switching instants
// so that no sample sits on a boundary) and measure each leg's stance and swing intervals.
TEST(GaitScheduler, StanceSwingAndDoubleSupportTiming) {
  const GaitScheduler gait = Default();
  const double dt = 1e-4;
  // Contact pattern: t in [start, start + 5 T).
  double swing_time[2] = {0, 0}, double_time = 0, flight_time = 0;
  const int n = static_cast<int>(std::lround(5 * kT / dt));
  for (int k = 0; k < n; ++k) {
    const double t = kStart + (k + 0.5) * dt;
    const GaitState g = gait.At(t);
    ASSERT_TRUE(g.walking);
    for (int i = 0; i < 2; ++i) swing_time[i] += g.stance[i] ? 0.0 : dt;
    if (g.stance[0] && g.stance[1]) double_time += dt;
    if (!g.stance[0] && !g.stance[1]) flight_time += dt;
  }
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(swing_time[i], 5 * kSwing, 2 * dt) << i;
  EXPECT_NEAR(double_time, 5 * 2 * kDouble, 4 * dt);
  EXPECT_EQ(flight_time, 0.0);  // a biped at duty > 0.5 always has a foot down
}

// The first lift-off after t_start (found by bisection-free scanning at 10 us).
double FirstLiftoff(const GaitScheduler& gait, int leg) {
  for (double t = kStart; t < kStart + kT; t += 1e-5) {
    if (!gait.At(t).stance[leg]) return t;
  }
  return -1.0;
}

// Closed form, relative to the right leg's first lift-off t_r (at t_start, or at most one double
// support later): the right leg swings in [t_r + k T, t_r + k T + 0.18), the left leg half a
// cycle later in [t_r + T/2 + k T, ... + 0.18).
TEST(GaitScheduler, RightSwingsFirstAndLegsAreHalfACycleApart) {
  const GaitScheduler gait = Default();
  const double t_r = FirstLiftoff(gait, kRight), t_l = FirstLiftoff(gait, kLeft);
  ASSERT_GE(t_r, kStart);
  EXPECT_LE(t_r, kStart + kDouble + 1e-5);
  EXPECT_NEAR(t_l - t_r, kT / 2, 2e-5);
  auto swings = [&](double t, double first) {
    if (t < first) return false;
    return std::fmod(t - first, kT) < kSwing;
  };
  for (double t = t_r + 0.00025; t < t_r + 4 * kT; t += 0.0005) {
    const GaitState g = gait.At(t);
    EXPECT_EQ(!g.stance[kRight], swings(t, t_r)) << t;
    EXPECT_EQ(!g.stance[kLeft], swings(t, t_r + kT / 2)) << t;
  }
  for (double t = kStart; t < t_r - 1e-9; t += 1e-3) EXPECT_TRUE(gait.At(t).stance[kLeft] && gait.At(t).stance[kRight]);
}

TEST(GaitScheduler, PhasesAndProgress) {
  const GaitScheduler gait = Default();
  const double duty = 0.55;
  for (double t = kStart + 0.00025; t < kStart + 3 * kT; t += 0.0013) {
    const GaitState g = gait.At(t);
    // Half a cycle apart.
    double d = g.phase[kRight] - g.phase[kLeft];
    d -= std::floor(d);
    EXPECT_NEAR(d, 0.5, 1e-9) << t;
    for (int i = 0; i < 2; ++i) {
      EXPECT_GE(g.phase[i], 0.0);
      EXPECT_LT(g.phase[i], 1.0);
      // Phase advances at 1 / T.
      const GaitState g2 = gait.At(t + 1e-4);
      double dp = g2.phase[i] - g.phase[i];
      dp -= std::floor(dp);
      EXPECT_NEAR(dp, 1e-4 / kT, 1e-9);
      EXPECT_EQ(g.stance[i], g.phase[i] < duty);
      if (g.stance[i]) {
        EXPECT_NEAR(g.stance_progress[i], g.phase[i] / duty, 1e-12);
        EXPECT_EQ(g.swing_progress[i], 0.0);
      } else {
        EXPECT_EQ(g.stance_progress[i], 1.0);
        EXPECT_NEAR(g.swing_progress[i], (g.phase[i] - duty) / (1 - duty), 1e-12);
      }
    }
  }
  // Swing progress in closed form: the right leg's first swing is (t - t_r) / 0.18.
  const double t_r = FirstLiftoff(gait, kRight), t_l = FirstLiftoff(gait, kLeft);
  for (double s : {0.1, 0.5, 0.9}) {
    EXPECT_NEAR(gait.At(t_r + s * kSwing).swing_progress[kRight], s, 1e-4);
    EXPECT_NEAR(gait.At(t_l + s * kSwing).swing_progress[kLeft], s, 1e-4);
  }
  // Stance progress of the right leg: its stance starts at t_r + 0.18 and lasts 0.22 s.
  for (double s : {0.1, 0.5, 0.9}) EXPECT_NEAR(gait.At(t_r + kSwing + s * kStance).stance_progress[kRight], s, 1e-4);
}

// The header documents phi_i(t) = frac((t - t_start) / T + offset_i) with offsets duty - 0.5
// (left) and duty (right), so that the right leg lifts off exactly at t_start.
TEST(GaitScheduler, PhaseFollowsTheDocumentedFormula) {
  const GaitScheduler gait = Default();
  for (double t : {kStart, kStart + 0.1, kStart + 0.25}) {
    const GaitState g = gait.At(t);
    double left = (t - kStart) / kT + 0.55 - 0.5, right = (t - kStart) / kT + 0.55;
    left -= std::floor(left);
    right -= std::floor(right);
    EXPECT_NEAR(g.phase[kLeft], left, 1e-9) << t;
    EXPECT_NEAR(g.phase[kRight], right, 1e-9) << t;
  }
}

TEST(GaitScheduler, OtherParameters) {
  GaitConfig c;
  c.cycle_s = 0.6;
  c.duty = 0.7;
  c.start_s = 0.0;
  const GaitScheduler gait("gait", c, 2e-3);
  const GaitState g = gait.At(0.1);
  EXPECT_NEAR(g.stance_duration, 0.42, 1e-12);
  EXPECT_NEAR(g.swing_duration, 0.18, 1e-12);
  EXPECT_TRUE(g.walking);
  // Double support lasts (duty - 0.5) T = 0.12 s twice per cycle.
  double ds = 0;
  for (double t = 0.00005; t < 0.6; t += 0.0001) {
    const GaitState gi = gait.At(t);
    ds += (gi.stance[0] && gi.stance[1]) ? 0.0001 : 0.0;
  }
  EXPECT_NEAR(ds, 0.24, 5e-4);
}

TEST(GaitScheduler, OutputPortGivesTheGaitAtTheSampleTime) {
  DiagramBuilder b("d");
  auto& gait = b.Add<GaitScheduler>("gait", RightFirst(), 2e-3);
  auto diagram = b.Build();
  Simulator sim(*diagram);
  for (double t : {0.0, 0.1, 0.3, 0.31, 0.5, 0.75}) {
    sim.AdvanceTo(t);
    const GaitState& g = sim.context().Get(gait.gait());
    const GaitState e = gait.At(sim.time());
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(g.stance[i], e.stance[i]) << t;
      EXPECT_DOUBLE_EQ(g.phase[i], e.phase[i]) << t;
      EXPECT_DOUBLE_EQ(g.swing_progress[i], e.swing_progress[i]) << t;
    }
    EXPECT_EQ(g.walking, e.walking);
  }
}

// The load-sensed start: a forward force above load_force on the `load` input while standing
// moves the start to load_start_s (left first; right first under a +y force above load_force),
// once; backward or lateral forces, a force at or below load_force, a NaN, or load_force 0 keep
// the time-only gait. The force source switches on at t_on.
struct LoadStart {
  Eigen::Matrix<double, 6, 1> wrench = Eigen::Matrix<double, 6, 1>::Zero();
  double t_on = 0.0;
};
class TimedWrench final : public System {
 public:
  TimedWrench(std::string name, LoadStart load) : System(std::move(name)), load_(load) {
    DeclarePeriod(2e-3);
    y_ = DeclareOutput<Eigen::Matrix<double, 6, 1>>("y", "N", &TimedWrench::Calc, {});
  }
  std::string kind() const override { return "TimedWrench"; }
  OutputPort<Eigen::Matrix<double, 6, 1>> y_;

 private:
  void Calc(const Context& c, Eigen::Matrix<double, 6, 1>* out) const {
    *out = c.time() >= load_.t_on ? load_.wrench : Eigen::Matrix<double, 6, 1>::Zero();
  }
  LoadStart load_;
};

// Runs the scheduler with `load` on its input to t_end and returns the gait then.
GaitState RunWithLoad(const GaitConfig& c, const LoadStart& load, double t_end) {
  DiagramBuilder b("d");
  auto& gait = b.Add<GaitScheduler>("gait", c, 2e-3);
  auto& src = b.Add<TimedWrench>("load", load);
  b.Connect(src.y_, gait.load());
  auto diagram = b.Build();
  Simulator sim(*diagram);
  sim.AdvanceTo(t_end);
  return sim.context().Get(gait.gait());
}

LoadStart Force(double fx, double fy, double t_on = 0.0) {
  LoadStart l;
  l.wrench << fx, fy, 0, 0, 0, 0;
  l.t_on = t_on;
  return l;
}

TEST(GaitScheduler, ForwardLoadWhileStandingStartsEarly) {
  const GaitConfig c;  // the shipped defaults: right first at 0.3 s, load_force 2 N, load_start_s 0.1
  const GaitScheduler plain("plain", c, 2e-3);
  // 3 N forward from t = 0: the left leg lifts off at 0.1 s; at 0.2 s it is 0.1 s into its swing,
  // as the time-only gait started at 0.1 s with the left leg first says.
  for (double t : {0.05, 0.104, 0.2, 0.35, 1.0}) {
    const GaitState g = RunWithLoad(c, Force(3, 0), t), e = plain.At(t, 0.1, 0);
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(g.stance[i], e.stance[i]) << t;
      EXPECT_NEAR(g.phase[i], e.phase[i], 1e-12) << t;
    }
    EXPECT_EQ(g.walking, t >= 0.1) << t;
  }
  EXPECT_FALSE(RunWithLoad(c, Force(3, 0), 0.2).stance[0]);
  EXPECT_TRUE(RunWithLoad(c, Force(3, 0), 0.2).stance[1]);
  // With a lateral push to the left as well, the right leg lifts first (it stands on the left).
  EXPECT_FALSE(RunWithLoad(c, Force(3, 10), 0.2).stance[1]);
  EXPECT_TRUE(RunWithLoad(c, Force(3, 10), 0.2).stance[0]);
  EXPECT_FALSE(RunWithLoad(c, Force(3, -10), 0.2).stance[0]);
  // A load appearing at 0.2 s starts the gait one period after it is sensed (sampled at 0.2 s,
  // start at 0.202 s): at 0.25 s the left leg swings, the time-only gait still stands.
  const GaitState late = RunWithLoad(c, Force(3, 0, 0.2), 0.25);
  EXPECT_TRUE(late.walking);
  EXPECT_FALSE(late.stance[0]);
  EXPECT_NEAR(late.swing_progress[0], (0.25 - 0.202) / kSwing, 1e-9);
  EXPECT_FALSE(plain.At(0.25).walking);
}

TEST(GaitScheduler, NoForwardLoadKeepsTheTimeOnlyGait) {
  const GaitConfig c;
  const GaitScheduler plain("plain", c, 2e-3);
  GaitConfig off = c;
  off.load_force = 0.0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<GaitConfig, LoadStart>> cases = {
      {c, Force(-10, 0)}, {c, Force(0, 10)}, {c, Force(0, -10)}, {c, Force(2.0, 0)}, {c, Force(nan, 0)},
      {off, Force(10, 0)}, {c, Force(10, 0, 0.299)}};  // the last: sensed within the stand's last period
  for (size_t k = 0; k < cases.size(); ++k) {
    for (double t : {0.2, 0.31, 0.5}) {
      const GaitState g = RunWithLoad(cases[k].first, cases[k].second, t), e = plain.At(t);
      for (int i = 0; i < 2; ++i) {
        EXPECT_EQ(g.stance[i], e.stance[i]) << "case " << k << " t " << t;
        EXPECT_DOUBLE_EQ(g.phase[i], e.phase[i]) << "case " << k << " t " << t;
      }
    }
  }
  // Once walking, a load changes nothing.
  const GaitState g = RunWithLoad(c, Force(10, 0, 0.35), 0.6), e = plain.At(0.6);
  EXPECT_DOUBLE_EQ(g.phase[0], e.phase[0]);
}

TEST(GaitScheduler, BadParametersThrowInputError) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto make = [](GaitConfig c) { GaitScheduler g("gait", c, 2e-3); };
  for (double cycle : {0.0, -0.4, nan}) {
    GaitConfig c;
    c.cycle_s = cycle;
    EXPECT_THROW(make(c), InputError) << cycle;
  }
  for (double duty : {0.5, 0.3, 1.0, 1.2, 0.0, nan}) {
    GaitConfig c;
    c.duty = duty;
    EXPECT_THROW(make(c), InputError) << duty;
  }
  for (double start : {-0.1, nan}) {
    GaitConfig c;
    c.start_s = start;
    EXPECT_THROW(make(c), InputError) << start;
  }
  for (int leg : {-1, 2}) {
    GaitConfig c;
    c.first_leg = leg;
    EXPECT_THROW(make(c), InputError) << leg;
  }
  try {
    GaitConfig c;
    c.duty = 0.4;
    make(c);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("duty"), std::string::npos) << e.what();
  }
  GaitConfig ok;
  EXPECT_NO_THROW(make(ok));
  for (double f : {-1.0, std::numeric_limits<double>::infinity()}) {
    GaitConfig c;
    c.load_force = f;
    EXPECT_THROW(GaitScheduler("g", c, 2e-3), InputError) << f;
  }
  for (double s : {-0.1, std::numeric_limits<double>::infinity()}) {
    GaitConfig c;
    c.load_start_s = s;
    EXPECT_THROW(GaitScheduler("g", c, 2e-3), InputError) << s;
  }
}

}  // namespace
}  // namespace braver
