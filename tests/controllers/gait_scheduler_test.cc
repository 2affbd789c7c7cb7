#include "systems/controllers/gait_scheduler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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
}

}  // namespace
}  // namespace braver
