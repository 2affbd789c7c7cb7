#include "plants/foot_contact_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace braver {
namespace {

const double kR = 0.022;

ContactConfig Config() {
  ContactConfig c;
  c.stiffness = 1e7;
  c.dissipation = 1.0;
  c.friction = 0.8;
  c.tangential_stiffness = 2e4;
  c.tangential_damping = 30.0;
  return c;
}

TEST(FootContactModelTest, NoForceAboveTheGround) {
  const FootContactModel m(Config(), kR);
  const FootContact c = m.Calc({0.1, 0.2, kR + 1e-6}, {0, 0, -1}, {0.1, 0.2});
  EXPECT_FALSE(c.active);
  EXPECT_EQ(c.force, Eigen::Vector3d::Zero());
  EXPECT_LT((c.point - Eigen::Vector3d(0.1, 0.2, 1e-6)).norm(), 1e-15);
}

TEST(FootContactModelTest, HertzHuntCrossleyNormalForce) {
  const FootContactModel m(Config(), kR);
  const double d = 1e-3;
  const double k = 4.0 / 3.0 * 1e7 * std::sqrt(kR);
  const FootContact still = m.Calc({0, 0, kR - d}, Eigen::Vector3d::Zero(), {0, 0});
  EXPECT_TRUE(still.active);
  EXPECT_NEAR(still.force.z(), k * std::pow(d, 1.5), 1e-9);
  EXPECT_EQ(still.force.head<2>(), Eigen::Vector2d::Zero());
  const FootContact pressing = m.Calc({0, 0, kR - d}, {0, 0, -0.2}, {0, 0});
  EXPECT_NEAR(pressing.force.z(), k * std::pow(d, 1.5) * (1.0 + 1.5 * 1.0 * 0.2), 1e-9);
  // Leaving fast: the damping term would pull; the force is clipped at zero.
  const FootContact leaving = m.Calc({0, 0, kR - d}, {0, 0, 1.0}, {0, 0});
  EXPECT_FALSE(leaving.active);
  EXPECT_EQ(leaving.force, Eigen::Vector3d::Zero());
}

TEST(FootContactModelTest, SticksInsideTheConeAndSlidesOnIt) {
  const FootContactModel m(Config(), kR);
  const double d = 1e-3;
  const double fn = m.Calc({0, 0, kR - d}, Eigen::Vector3d::Zero(), {0, 0}).force.z();
  // Small stretch: spring force, sticking.
  const FootContact stick = m.Calc({1e-4, 0, kR - d}, Eigen::Vector3d::Zero(), {0, 0});
  EXPECT_FALSE(stick.sliding);
  EXPECT_NEAR(stick.force.x(), -2e4 * 1e-4, 1e-12);
  // Large stretch plus velocity: on the cone, opposing the trial force.
  const FootContact slide = m.Calc({0.01, 0, kR - d}, {0.1, 0.1, 0}, {0, 0});
  EXPECT_TRUE(slide.sliding);
  EXPECT_NEAR(slide.force.head<2>().norm(), 0.8 * fn, 1e-9);
  const Eigen::Vector2d trial = -2e4 * Eigen::Vector2d(0.01, 0) - 30.0 * Eigen::Vector2d(0.1, 0.1);
  EXPECT_NEAR(slide.force.head<2>().normalized().dot(trial.normalized()), 1.0, 1e-12);
}

TEST(FootContactModelTest, AnchorIsDraggedToTheConeAndResetInFlight) {
  const FootContactModel m(Config(), kR);
  const double d = 1e-3;
  const double fn = m.Calc({0, 0, kR - d}, Eigen::Vector3d::Zero(), {0, 0}).force.z();
  const Eigen::Vector2d kept = m.UpdateAnchor({1e-4, 0, kR - d}, Eigen::Vector3d::Zero(), {0, 0});
  EXPECT_EQ(kept, Eigen::Vector2d(0, 0));
  const Eigen::Vector2d dragged = m.UpdateAnchor({0.01, 0, kR - d}, Eigen::Vector3d::Zero(), {0, 0});
  EXPECT_NEAR(0.01 - dragged.x(), 0.8 * fn / 2e4, 1e-15);
  EXPECT_EQ(dragged.y(), 0.0);
  const Eigen::Vector2d reset = m.UpdateAnchor({0.3, -0.2, kR + 0.1}, Eigen::Vector3d::Zero(), {0, 0});
  EXPECT_EQ(reset, Eigen::Vector2d(0.3, -0.2));
}

TEST(FootContactModelTest, RegularizedCoulombForTheCart) {
  const Eigen::Vector3d slow = FootContactModel::Friction(0.5, 10.0, {0.005, 0, 0}, 0.01);
  EXPECT_NEAR(slow.x(), -0.5 * 10.0 * 0.5, 1e-12);
  const Eigen::Vector3d fast = FootContactModel::Friction(0.5, 10.0, {0, -2.0, 0}, 0.01);
  EXPECT_NEAR(fast.y(), 5.0, 1e-12);
  EXPECT_EQ(FootContactModel::Friction(0.5, 0.0, {1, 0, 0}, 0.01), Eigen::Vector3d::Zero());
}

TEST(FootContactModelTest, PotentialEnergyIsTheIntegralOfTheElasticForces) {
  const FootContactModel m(Config(), kR);
  const double d = 1e-3, h = 1e-8;
  const Eigen::Vector3d c(0, 0, kR - d);
  const double fz = m.Calc(c, Eigen::Vector3d::Zero(), {0, 0}).force.z();
  const double dedz = (m.PotentialEnergy(c + Eigen::Vector3d(0, 0, h), {0, 0}) -
                       m.PotentialEnergy(c - Eigen::Vector3d(0, 0, h), {0, 0})) / (2 * h);
  EXPECT_NEAR(-dedz, fz, 1e-5 * fz);
}

// On a 3 deg slope rising along +x: a sphere whose centre is d below R along the normal from the
// plane gets the Hertz force k d^1.5 along the normal n, acting at centre - R n; held by
// friction, the force balances gravity's downhill pull only with the tangential anchor.
TEST(FootContactModelTest, OnASlopeTheNormalForceIsAlongTheSlopeNormal) {
  TerrainConfig tc;
  Terrain::ParseSlope("up:3", &tc);
  const Terrain terrain(tc);
  const FootContactModel m(Config(), kR, terrain);
  const Eigen::Vector3d n = terrain.normal();
  const double d = 1e-3, k = 4.0 / 3.0 * 1e7 * std::sqrt(kR);
  const Eigen::Vector3d on_plane(0.5, 0.1, terrain.HeightAt(0.5, 0.1));
  const Eigen::Vector3d centre = on_plane + (kR - d) * n;
  const FootContact c = m.Calc(centre, Eigen::Vector3d::Zero(), m.RestAnchor(centre));
  ASSERT_TRUE(c.active);
  EXPECT_NEAR(c.penetration, d, 1e-12);
  EXPECT_LT((c.force - k * std::pow(d, 1.5) * n).norm(), 1e-9) << c.force.transpose();
  EXPECT_LT((c.point - (centre - kR * n)).norm(), 1e-15);
  // The sphere just above the plane along the normal: no force.
  EXPECT_FALSE(m.Calc(on_plane + (kR + 1e-6) * n, Eigen::Vector3d::Zero(), m.RestAnchor(centre)).active);
  // A stretch along the slope's x gives a tangential force along -G x, perpendicular to n.
  const Eigen::Vector3d gx = terrain.ground_to_world().col(0);
  const FootContact t = m.Calc(centre + 1e-4 * gx, Eigen::Vector3d::Zero(), m.RestAnchor(centre));
  const Eigen::Vector3d tangential = t.force - t.force.dot(n) * n;
  EXPECT_LT((tangential + 2e4 * 1e-4 * gx).norm(), 1e-9);
}

// A 1 cm step at x = 0.3: past the edge the ground is 1 cm higher, before it unchanged.
TEST(FootContactModelTest, AStepRaisesTheGroundPastItsEdge) {
  TerrainConfig tc;
  tc.steps = {{0.3, 0.01}};
  const FootContactModel m(Config(), kR, Terrain(tc));
  const double d = 1e-3, k = 4.0 / 3.0 * 1e7 * std::sqrt(kR);
  EXPECT_NEAR(m.Calc({0.35, 0, 0.01 + kR - d}, Eigen::Vector3d::Zero(), {0.35, 0}).force.z(), k * std::pow(d, 1.5), 1e-9);
  EXPECT_FALSE(m.Calc({0.25, 0, 0.01 + kR - d}, Eigen::Vector3d::Zero(), {0.25, 0}).active);
}

}  // namespace
}  // namespace braver
