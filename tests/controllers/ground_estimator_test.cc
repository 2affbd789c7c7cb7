#include "systems/controllers/ground_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "tests/controllers/controller_test_util.h"
#include "tests/controllers/model_gait_loop.h"

namespace braver {
namespace {

using Eigen::Vector3d;
using test::kPeriod;
using test::ValueSource;

constexpr int kLeft = 0, kRight = 1;

// Points on the plane z = 0.03 + 0.08 x - 0.04 y spread in x and y: the fit with a vanishing
// ridge weight is the plane itself.
TEST(GroundEstimator, FitRecoversAnExactPlane) {
  const Vector3d p[5] = {{0.0, 0.15, 0}, {0.1, -0.15, 0}, {0.2, 0.12, 0}, {0.3, -0.1, 0}, {-0.1, 0.0, 0}};
  Vector3d pts[5];
  for (int i = 0; i < 5; ++i) pts[i] = Vector3d(p[i].x(), p[i].y(), 0.03 + 0.08 * p[i].x() - 0.04 * p[i].y());
  const Vector3d c = GroundEstimator::Fit(pts, 5, 1e-12, 1.0);
  EXPECT_NEAR(c(0), 0.03, 1e-9);
  EXPECT_NEAR(c(1), 0.08, 1e-9);
  EXPECT_NEAR(c(2), -0.04, 1e-9);
}

// Footholds along x only (stepping straight, both feet at y = 0 for clarity) on a slope s: the
// ridge estimate is s Sxx / (Sxx + lambda) (Sxx the spread about the mean), the y slope is zero,
// and the plane passes through the footholds' centroid.
TEST(GroundEstimator, RidgeShrinksTheSlopeOfAPoorlySpreadDirection) {
  const double s = 0.1, lambda = 0.01;
  Vector3d pts[4];
  double sxx = 0, xm = 0.15;
  for (int i = 0; i < 4; ++i) {
    const double x = 0.1 * i;  // mean 0.15
    pts[i] = Vector3d(x, 0.0, 0.02 + s * x);
    sxx += (x - xm) * (x - xm);
  }
  const Vector3d c = GroundEstimator::Fit(pts, 4, lambda, 1.0);
  const double b = s * sxx / (sxx + lambda);
  EXPECT_NEAR(c(1), b, 1e-12);
  EXPECT_NEAR(c(2), 0.0, 1e-12);
  EXPECT_NEAR(c(0) + c(1) * xm, 0.02 + s * xm, 1e-12);  // through the centroid
  EXPECT_LT(c(1), 0.9 * s);  // the spread here (Sxx = 0.05 m^2) keeps 83 % of it
  // Two footholds at the same (x, y): no slope at all, the mean height.
  const Vector3d same[2] = {{0.2, 0.1, 0.0}, {0.2, 0.1, 0.01}};
  const Vector3d c2 = GroundEstimator::Fit(same, 2, lambda, 1.0);
  EXPECT_NEAR(c2(1), 0.0, 1e-15);
  EXPECT_NEAR(c2(2), 0.0, 1e-15);
  EXPECT_NEAR(c2(0), 0.005, 1e-15);
}

TEST(GroundEstimator, SlopeIsClamped) {
  const Vector3d pts[3] = {{0, 0, 0}, {0.1, 0, 0.1}, {0, 0.1, 0.1}};  // 45 deg along x and y
  const Vector3d c = GroundEstimator::Fit(pts, 3, 1e-9, 0.27);
  EXPECT_NEAR(std::hypot(c(1), c(2)), 0.27, 1e-9);
  EXPECT_NEAR(c(1), c(2), 1e-9);
}

struct Harness : test::ModelGaitLoop<GroundEstimator> {
  GroundEstimator* ge;
  RobotModel model{test::BraverUrdf()};

  explicit Harness(const GroundEstimatorConfig& c = {})
      : ModelGaitLoop("ground", c, test::MakeState(test::NominalJoints())), ge(block) {}
  const GroundPlane& Step(int n = 1) {
    sim->AdvanceTo(sim->time() + n * kPeriod);
    test::UpdateModel(&model, state);
    return Out();
  }
  const GroundPlane& Out() const { return sim->context().Get(ge->ground()); }
  // Leg `leg` swings for a tick, then stands `progress` through its stance.
  void StepOn(int leg, double progress) {
    gait.stance[leg] = false;
    Step();
    gait.stance[leg] = true;
    gait.stance_progress[leg] = progress;
    Step();
  }
};

// Standing: the plane is the initial feet's, with no rise at the CoM. The robot then stands 1 cm
// higher and steps with each leg once: the footholds at +1 cm enter the fit (4 footholds: mean
// +5 mm, no slope since they are at the same (x, y)), the low pass converges to it; a foothold is
// taken once per stance, at record_at, not before.
TEST(GroundEstimator, FootholdsRaiseThePlane) {
  GroundEstimatorConfig c;
  c.footholds = 4;
  c.deadband = 0.0;  // the raw plane (the deadband: below)
  Harness h(c);
  h.Step();
  const double z_feet = 0.5 * (h.model.foot_position(kLeft).z() + h.model.foot_position(kRight).z());
  const Vector3d com = h.model.com_position();
  EXPECT_NEAR(h.Out().Rise(com.x(), com.y()), 0.0, 1e-12);
  EXPECT_NEAR(h.Out().z_initial, z_feet, 1e-9);
  h.state.q(2) += 0.01;
  h.StepOn(kLeft, 0.1);  // not yet loaded: no foothold
  h.Step(500);
  EXPECT_NEAR(h.Out().Rise(com.x(), com.y()), 0.0, 1e-9);
  h.gait.stance_progress[kLeft] = 0.3;  // now it is
  h.StepOn(kRight, 0.3);
  h.Step(1000);  // 2 s = 20 tau
  EXPECT_NEAR(h.Out().Rise(com.x(), com.y()), 0.005, 1e-6);
  EXPECT_NEAR(h.Out().coeff(1), 0.0, 1e-6);
  EXPECT_NEAR(h.Out().coeff(2), 0.0, 1e-6);
  // Moving during the same stances adds nothing.
  h.state.q(2) += 0.05;
  h.Step(500);
  EXPECT_NEAR(h.Out().Rise(com.x(), com.y()), 0.005, 1e-6);
}

// The deadband: Rise = sign(r) max(0, |r| - d) with r the plane's height over the initial stance;
// the estimator hands its configured d to the plane it outputs. With 4 footholds at +1 cm (mean
// +5 mm) and the default d = 4 mm, the consumers see 1 mm.
TEST(GroundEstimator, RiseHasADeadband) {
  GroundPlane p;
  p.coeff << 0.01, 0.1, 0.0;  // z = 0.01 + 0.1 x
  p.z_initial = 0.01;
  p.deadband = 0.004;
  for (double x : {-0.1, -0.05, -0.04, -0.02, 0.0, 0.03, 0.04, 0.06, 0.2}) {
    const double r = 0.1 * x;
    const double expected = std::abs(r) <= 0.004 ? 0.0 : (r > 0 ? r - 0.004 : r + 0.004);
    EXPECT_NEAR(p.Rise(x, 0.3), expected, 1e-15) << x;
  }
  GroundEstimatorConfig c;
  c.footholds = 4;
  Harness h(c);
  h.Step();
  const Vector3d com = h.model.com_position();
  EXPECT_EQ(h.Out().deadband, c.deadband);
  h.state.q(2) += 0.01;
  h.StepOn(kLeft, 0.3);
  h.StepOn(kRight, 0.3);
  h.Step(1000);
  EXPECT_NEAR(h.Out().Rise(com.x(), com.y()), 0.005 - c.deadband, 1e-6);
  EXPECT_GT(c.deadband, 0.0);
}

// The low pass: one tick after the fit changes, the plane has moved dt / (tau + dt) of the way.
TEST(GroundEstimator, PlaneIsLowPassed) {
  GroundEstimatorConfig c;
  c.footholds = 2;
  c.tau = 0.1;
  Harness h(c);
  h.Step();
  const double a0 = h.Out().coeff(0);
  h.state.q(2) += 0.02;
  h.gait.stance[kLeft] = false;
  h.Step();
  h.gait.stance[kLeft] = true;
  h.gait.stance_progress[kLeft] = 0.5;
  h.Step();  // the left foothold (+2 cm) replaces the oldest: the fit's mean rises by 1 cm
  const double k = kPeriod / (c.tau + kPeriod);
  EXPECT_NEAR(h.Out().coeff(0) - a0, 0.01 * k, 1e-5);
}

TEST(GroundEstimator, BadParametersThrow) {
  for (auto bad : {+[](GroundEstimatorConfig& c) { c.footholds = 1; }, +[](GroundEstimatorConfig& c) { c.footholds = 99; },
                   +[](GroundEstimatorConfig& c) { c.regularization = 0; }, +[](GroundEstimatorConfig& c) { c.max_gradient = -1; },
                   +[](GroundEstimatorConfig& c) { c.record_at = 1.0; }, +[](GroundEstimatorConfig& c) { c.tau = -1; },
                   +[](GroundEstimatorConfig& c) { c.deadband = -0.001; }, +[](GroundEstimatorConfig& c) { c.deadband = 0.5; }}) {
    GroundEstimatorConfig c;
    bad(c);
    EXPECT_THROW(GroundEstimator("g", c, kPeriod), InputError);
  }
}

}  // namespace
}  // namespace braver
