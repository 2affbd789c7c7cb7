#include "systems/controllers/swing_trajectory.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/controllers/controller_test_util.h"

namespace braver {
namespace {

using Eigen::Vector3d;
using test::ValueSource;

struct Sample {
  Vector3d p, v, a;
};

Sample Eval(const Vector3d& p0, const Vector3d& p1, double h, double s, double T) {
  Sample r;
  SwingTrajectory::Evaluate(p0, p1, h, s, T, &r.p, &r.v, &r.a);
  return r;
}

const Vector3d kP0(0.01, 0.14, 0.020), kP1(0.13, 0.09, 0.035);
constexpr double kH = 0.05, kT = 0.18;

TEST(SwingTrajectory, EndpointsWithZeroVelocityAndAcceleration) {
  for (const auto& [p0, p1] : {std::pair{kP0, kP1}, std::pair{kP1, kP0}, std::pair{kP0, kP0}}) {
    const Sample s0 = Eval(p0, p1, kH, 0.0, kT), s1 = Eval(p0, p1, kH, 1.0, kT);
    EXPECT_LT((s0.p - p0).norm(), 1e-15);
    EXPECT_LT((s1.p - p1).norm(), 1e-15);
    EXPECT_LT(s0.v.norm(), 1e-12);
    EXPECT_LT(s1.v.norm(), 1e-12);
    EXPECT_LT(s0.a.norm(), 1e-12);
    EXPECT_LT(s1.a.norm(), 1e-12);
  }
}

TEST(SwingTrajectory, ApexAtHalfSwing) {
  for (const auto& [p0, p1] : {std::pair{kP0, kP1}, std::pair{kP1, kP0}}) {
    const Sample mid = Eval(p0, p1, kH, 0.5, kT);
    EXPECT_NEAR(mid.p.z(), std::max(p0.z(), p1.z()) + kH, 1e-15);
    // Halfway horizontally (the quintic blend is 1/2 at s = 1/2), zero vertical velocity there.
    EXPECT_LT((mid.p.head<2>() - 0.5 * (p0 + p1).head<2>()).norm(), 1e-15);
    EXPECT_NEAR(mid.v.z(), 0.0, 1e-12);
    // The apex is the highest point.
    for (double s = 0.0; s <= 1.0; s += 0.01) EXPECT_LE(Eval(p0, p1, kH, s, kT).p.z(), mid.p.z() + 1e-15);
  }
  // h = 0 and equal heights: a flat curve.
  for (double s = 0.0; s <= 1.0; s += 0.05)
    EXPECT_NEAR(Eval(kP0, Vector3d(0.2, 0.1, kP0.z()), 0.0, s, kT).p.z(), kP0.z(), 1e-15);
}

// v and a are the time derivatives of p and v (t = s T): central differences in t.
TEST(SwingTrajectory, VelocityAndAccelerationAreTimeDerivatives) {
  const double dt = 1e-6;
  double worst_v = 0, worst_a = 0;
  for (double s = 0.013; s < 0.99; s += 0.0231) {
    if (std::abs(s - 0.5) < 2 * dt / kT) continue;  // do not difference across the two pieces
    const double t = s * kT;
    const Sample m = Eval(kP0, kP1, kH, (t - dt) / kT, kT), c = Eval(kP0, kP1, kH, s, kT),
                 p = Eval(kP0, kP1, kH, (t + dt) / kT, kT);
    const Vector3d v_fd = (p.p - m.p) / (2 * dt), a_fd = (p.v - m.v) / (2 * dt);
    worst_v = std::max(worst_v, (v_fd - c.v).cwiseAbs().maxCoeff() / std::max(1.0, c.v.norm()));
    worst_a = std::max(worst_a, (a_fd - c.a).cwiseAbs().maxCoeff() / std::max(1.0, c.a.norm()));
  }
  EXPECT_LT(worst_v, 1e-6);
  EXPECT_LT(worst_a, 1e-6);
  // The speed scales with 1 / T and the acceleration with 1 / T^2.
  const Sample a = Eval(kP0, kP1, kH, 0.3, kT), b = Eval(kP0, kP1, kH, 0.3, 2 * kT);
  EXPECT_LT((a.p - b.p).norm(), 1e-15);
  EXPECT_LT((a.v - 2 * b.v).norm(), 1e-12);
  EXPECT_LT((a.a - 4 * b.a).norm(), 1e-9);
}

TEST(SwingTrajectory, ContinuousAtHalfSwing) {
  const double e = 1e-9;
  const Sample lo = Eval(kP0, kP1, kH, 0.5 - e, kT), hi = Eval(kP0, kP1, kH, 0.5 + e, kT);
  EXPECT_LT((lo.p - hi.p).norm(), 1e-9);
  EXPECT_LT((lo.v - hi.v).norm(), 1e-6);
  EXPECT_LT((lo.a - hi.a).norm(), 1e-4);
}

// The quintic blend in closed form at s = 1/4: b = 10/64 - 15/256 + 6/1024.
TEST(SwingTrajectory, QuinticBlendInClosedForm) {
  const double s = 0.25, b = 10.0 / 64 - 15.0 / 256 + 6.0 / 1024;
  const double db = 30.0 * s * s * (1 - s) * (1 - s), ddb = 60.0 * s * (1 - s) * (1 - 2 * s);
  const Sample r = Eval(kP0, kP1, kH, s, kT);
  EXPECT_LT((r.p.head<2>() - (kP0 + (kP1 - kP0) * b).head<2>()).norm(), 1e-15);
  EXPECT_LT((r.v.head<2>() - (kP1 - kP0).head<2>() * db / kT).norm(), 1e-12);
  EXPECT_LT((r.a.head<2>() - (kP1 - kP0).head<2>() * ddb / (kT * kT)).norm(), 1e-10);
  // Vertical rise: z0 + (z_a - z0) b(2 s) with 2 s = 1/2, b(1/2) = 1/2.
  EXPECT_NEAR(r.p.z(), kP0.z() + 0.5 * (kP1.z() + kH - kP0.z()), 1e-15);
}

TEST(SwingTrajectory, BlockFollowsGaitAndTargets) {
  GaitState gait;
  FootTargets targets;
  gait.stance[0] = true;
  gait.stance[1] = false;
  gait.swing_progress[1] = 0.3;
  gait.swing_duration = kT;
  targets.liftoff[1] = kP0;
  targets.touchdown[1] = kP1;
  targets.liftoff[0] = targets.touchdown[0] = Vector3d(0.0, 0.15, 0.02);
  DiagramBuilder b("d");
  auto& gs = b.Add<ValueSource<GaitState>>("gait", &gait);
  auto& ts = b.Add<ValueSource<FootTargets>>("targets", &targets);
  auto& sw = b.Add<SwingTrajectory>("swing", kH, 2e-3);
  b.Connect(gs.y(), sw.gait());
  b.Connect(ts.y(), sw.targets());
  auto d = b.Build();
  Simulator sim(*d);
  sim.Initialize();
  const SwingReference& r = sim.context().Get(sw.reference());
  const Sample e = Eval(kP0, kP1, kH, 0.3, kT);
  EXPECT_LT((r.p[1] - e.p).norm(), 1e-15);
  EXPECT_LT((r.v[1] - e.v).norm(), 1e-15);
  EXPECT_LT((r.a[1] - e.a).norm(), 1e-12);
  // A stance leg holds its touch-down point at rest.
  EXPECT_LT((r.p[0] - targets.touchdown[0]).norm(), 1e-15);
  EXPECT_EQ(r.v[0].norm(), 0.0);
  EXPECT_EQ(r.a[0].norm(), 0.0);
}

// The horizontal lead l: the blend of s / l, at p1 from s = l on, velocities scaled by 1 / l;
// l from the step's horizontal distance, linear between lead_from and lead_to.
TEST(SwingTrajectory, HorizontalLeadArrivesEarly) {
  const double l = 0.7;
  for (double s : {0.1, 0.35, 0.5, 0.69}) {
    Sample r;
    SwingTrajectory::Evaluate(kP0, kP1, kH, s, kT, &r.p, &r.v, &r.a, l);
    const Sample plain = Eval(kP0, kP1, kH, s / l, kT * l);  // the plain quintic over the swing's first l T
    EXPECT_LT((r.p.head<2>() - plain.p.head<2>()).norm(), 1e-15) << s;
    EXPECT_LT((r.v.head<2>() - plain.v.head<2>()).norm(), 1e-12) << s;
    EXPECT_LT((r.a.head<2>() - plain.a.head<2>()).norm(), 1e-9) << s;
    EXPECT_NEAR(r.p.z(), Eval(kP0, kP1, kH, s, kT).p.z(), 1e-15) << s;  // the vertical profile is unchanged
  }
  for (double s : {0.7, 0.8, 1.0}) {
    Sample r;
    SwingTrajectory::Evaluate(kP0, kP1, kH, s, kT, &r.p, &r.v, &r.a, l);
    EXPECT_LT((r.p.head<2>() - kP1.head<2>()).norm(), 1e-15) << s;
    EXPECT_LT(r.v.head<2>().norm(), 1e-12) << s;
  }
  SwingLeadConfig c;
  c.lead_min = 0.7;
  c.lead_from = 0.1;
  c.lead_to = 0.3;
  EXPECT_EQ(SwingTrajectory::Lead(c, 0.05), 1.0);
  EXPECT_NEAR(SwingTrajectory::Lead(c, 0.2), 0.85, 1e-15);
  EXPECT_NEAR(SwingTrajectory::Lead(c, 0.5), 0.7, 1e-15);
  EXPECT_EQ(SwingTrajectory::Lead(SwingLeadConfig{}, 1.0), 1.0);  // off by default
  c.lead_min = 0.0;
  EXPECT_THROW(SwingTrajectory("s", 0.05, 2e-3, c), InputError);
  c.lead_min = 0.7;
  c.lead_to = 0.1;
  EXPECT_THROW(SwingTrajectory("s", 0.05, 2e-3, c), InputError);
}

TEST(SwingTrajectory, BadLiftHeightThrows) {
  EXPECT_THROW(SwingTrajectory("s", -0.01, 2e-3), InputError);
  EXPECT_THROW(SwingTrajectory("s", 0.5, 2e-3), InputError);
  EXPECT_NO_THROW(SwingTrajectory("s", 0.05, 2e-3));
}

}  // namespace
}  // namespace braver
