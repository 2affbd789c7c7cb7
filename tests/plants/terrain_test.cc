// Terrain: the slope's normal and heights against closed forms, steps, parsing and errors.
#include "plants/terrain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/block_test_util.h"

namespace braver {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(Terrain, FlatIsThePlaneZeroWithAVerticalNormal) {
  const Terrain t;
  EXPECT_TRUE(t.flat());
  EXPECT_TRUE(t.ground_to_world().isIdentity(0.0));
  EXPECT_EQ(t.HeightAt(3.0, -2.0), 0.0);
}

// A 3 deg slope rising along +x: z = tan(3 deg) x, normal (-sin 3, 0, cos 3); rising to the left
// (+y): normal (0, -sin 3, cos 3); falling along +x: z = -tan(3 deg) x.
TEST(Terrain, SlopeNormalAndHeightMatchTheClosedForm) {
  TerrainConfig c;
  Terrain::ParseSlope("up:3", &c);
  const Terrain up(c);
  EXPECT_LT((up.normal() - Eigen::Vector3d(-std::sin(3 * kDeg), 0, std::cos(3 * kDeg))).norm(), 1e-15);
  EXPECT_NEAR(up.HeightAt(2.0, 0.7), std::tan(3 * kDeg) * 2.0, 1e-14);
  // G's x axis runs up the slope.
  EXPECT_LT((up.ground_to_world().col(0) - Eigen::Vector3d(std::cos(3 * kDeg), 0, std::sin(3 * kDeg))).norm(), 1e-15);
  Terrain::ParseSlope("left:3", &c);
  const Terrain left(c);
  EXPECT_LT((left.normal() - Eigen::Vector3d(0, -std::sin(3 * kDeg), std::cos(3 * kDeg))).norm(), 1e-15);
  EXPECT_NEAR(left.HeightAt(5.0, 0.5), std::tan(3 * kDeg) * 0.5, 1e-14);
  Terrain::ParseSlope("down:3", &c);
  EXPECT_NEAR(Terrain(c).HeightAt(2.0, 0.0), -std::tan(3 * kDeg) * 2.0, 1e-14);
}

TEST(Terrain, StepsRaiseAndLowerTheGroundPastTheirEdges) {
  TerrainConfig c;
  c.steps = {Terrain::ParseStep("0.3:0.01"), Terrain::ParseStep("1.0:-0.01")};
  const Terrain t(c);
  EXPECT_EQ(t.HeightAt(0.29, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(t.HeightAt(0.31, 0.0), 0.01);
  EXPECT_DOUBLE_EQ(t.HeightAt(0.99, 1.0), 0.01);
  EXPECT_EQ(t.HeightAt(1.01, 0.0), 0.0);
  // On a slope the step rises along the normal: world height tan(s) x + h / cos(s).
  Terrain::ParseSlope("up:3", &c);
  c.steps = {Terrain::ParseStep("0.3:0.01")};
  EXPECT_NEAR(Terrain(c).HeightAt(0.5, 0.0), std::tan(3 * kDeg) * 0.5 + 0.01 / std::cos(3 * kDeg), 1e-12);
}

TEST(Terrain, BadSlopesAndStepsNameTheFlag) {
  TerrainConfig c;
  test::ExpectInputError([&] { Terrain::ParseSlope("uphill:3", &c); }, {"--slope", "uphill", "up | down"});
  test::ExpectInputError([&] { Terrain::ParseSlope("up:45", &c); }, {"--slope", "[0, 30]"});
  test::ExpectInputError([&] { Terrain::ParseSlope("3", &c); }, {"--slope", "DIRECTION:DEG"});
  test::ExpectInputError([] { Terrain::ParseStep("0.3"); }, {"--step", "X:HEIGHT"});
  test::ExpectInputError([] { Terrain::ParseStep("0.3:0.5"); }, {"--step", "+-0.1"});
  c = {};
  c.slope_deg = -1;
  test::ExpectInputError([&] { Terrain{c}; }, {"slope"});
}

}  // namespace
}  // namespace braver
