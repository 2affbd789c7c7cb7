// ApplyModelError on braver.urdf against the file's own numbers: the torso's mass and inertia
// scale together, its CoM moves by the offset, the leg links' inertias (and masses) scale, the
// total mass changes by exactly the added mass; the identity changes nothing; parse errors.
#include "plants/model_error.h"

#include <gtest/gtest.h>

#include "tests/block_test_util.h"

namespace braver {
namespace {

const UrdfModel& Braver() {
  static const UrdfModel m = UrdfModel::FromFile(UrdfModel::BraverUrdfPath());
  return m;
}

int Link(const UrdfModel& m, const std::string& name) {
  for (size_t i = 0; i < m.links().size(); ++i)
    if (m.links()[i].name == name) return static_cast<int>(i);
  return -1;
}

TEST(ModelError, TorsoMassScalesWithItsInertiaAndTheTotalMassFollows) {
  ModelErrorConfig e;
  ParseModelError("torso_mass=1.2,torso_com_x=0.015,torso_com_y=-0.01", &e);
  const UrdfModel p = ApplyModelError(Braver(), e);
  const int torso = Link(Braver(), "torso");
  ASSERT_GE(torso, 0);
  const UrdfInertial& a = Braver().links()[torso].inertial;
  const UrdfInertial& b = p.links()[torso].inertial;
  EXPECT_DOUBLE_EQ(a.mass, 4.394);  // the URDF's figure
  EXPECT_DOUBLE_EQ(b.mass, 1.2 * 4.394);
  EXPECT_LT((b.inertia - 1.2 * a.inertia).norm(), 1e-15);
  EXPECT_LT((b.com - (a.com + Eigen::Vector3d(0.015, -0.01, 0))).norm(), 1e-15);
  EXPECT_NEAR(p.total_mass(), Braver().total_mass() + 0.2 * 4.394, 1e-12);
  // The merged torso body (its fixed children included) moves its CoM accordingly.
  const double mb = Braver().bodies()[0].inertial.mass;
  EXPECT_NEAR(p.bodies()[0].inertial.mass, mb + 0.2 * 4.394, 1e-12);
  const Eigen::Vector3d moment = mb * Braver().bodies()[0].inertial.com + 0.2 * 4.394 * a.com + 1.2 * 4.394 * Eigen::Vector3d(0.015, -0.01, 0);
  EXPECT_LT((p.bodies()[0].inertial.com - moment / p.bodies()[0].inertial.mass).norm(), 1e-12);
}

TEST(ModelError, LegInertiaScalesEveryLegLinkAndLeavesTheTorso) {
  ModelErrorConfig e;
  ParseModelError("leg_inertia=1.3", &e);
  const UrdfModel p = ApplyModelError(Braver(), e);
  for (size_t i = 0; i < p.links().size(); ++i) {
    const UrdfLink& a = Braver().links()[i];
    const UrdfLink& b = p.links()[i];
    if (!a.has_inertial) continue;
    const double s = a.parent < 0 ? 1.0 : 1.3;
    EXPECT_LT((b.inertial.inertia - s * a.inertial.inertia).norm(), 1e-15) << a.name;
    EXPECT_EQ(b.inertial.mass, a.inertial.mass) << a.name;
  }
  EXPECT_DOUBLE_EQ(p.total_mass(), Braver().total_mass());
}

TEST(ModelError, IdentityLeavesTheModelAsItIs) {
  const UrdfModel p = ApplyModelError(Braver(), ModelErrorConfig{});
  for (size_t b = 0; b < p.bodies().size(); ++b) {
    EXPECT_EQ(p.bodies()[b].inertial.mass, Braver().bodies()[b].inertial.mass);
    EXPECT_LT((p.bodies()[b].inertial.inertia - Braver().bodies()[b].inertial.inertia).norm(), 1e-15);
  }
}

TEST(ModelError, BadEntriesNameTheFlagAndTheKey) {
  ModelErrorConfig e;
  test::ExpectInputError([&] { ParseModelError("torso_mas=1.2", &e); }, {"--plant-scale", "torso_mas", "torso_mass"});
  test::ExpectInputError([&] { ParseModelError("torso_mass=", &e); }, {"--plant-scale", "KEY=NUMBER"});
  test::ExpectInputError([&] { ParseModelError("torso_mass=9", &e); }, {"--plant-scale", "torso_mass", "[0.2, 5]"});
  e = {};
  test::ExpectInputError([&] { ParseModelError("torso_com_y=0.5", &e); }, {"torso_com_y", "0.1 m"});
}

}  // namespace
}  // namespace braver
