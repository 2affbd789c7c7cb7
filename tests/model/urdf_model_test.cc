#include "systems/model/urdf_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "systems/framework/input_error.h"
#include "systems/framework/data_path.h"

namespace braver {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

std::string ModelPath(const std::string& file) {
  return DataPath("plants/models/" + file);
}

TEST(UrdfModelTest, BraverJointOrderAndNames) {
  const UrdfModel m = UrdfModel::FromFile(UrdfModel::BraverUrdfPath());
  EXPECT_EQ(m.name(), "braver");
  EXPECT_EQ(m.num_joints(), 6);
  EXPECT_THAT(m.joint_names(),
              ElementsAre("left_abad_joint", "left_hip_joint", "left_knee_joint",
                          "right_abad_joint", "right_hip_joint", "right_knee_joint"));
  ASSERT_EQ(m.bodies().size(), 7u);  // the foot links are merged into the shanks
  EXPECT_EQ(m.bodies()[0].name, "torso");
  EXPECT_EQ(m.bodies()[3].name, "left_shank");
  EXPECT_EQ(m.bodies()[3].links.size(), 2u);
}

TEST(UrdfModelTest, BraverFiguresFromBraverMd) {
  const UrdfModel m = UrdfModel::FromFile(UrdfModel::BraverUrdfPath());
  EXPECT_NEAR(m.total_mass(), 8.59904, 1e-12);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(m.joint(i).effort, 40.0);
    EXPECT_EQ(m.joint(i).velocity, 30.0);
    EXPECT_EQ(m.joint(i).type, UrdfJointType::kRevolute);
  }
  EXPECT_EQ(m.joint(0).lower, -0.4);
  EXPECT_EQ(m.joint(1).upper, 1.3);
  EXPECT_EQ(m.joint(2).lower, 0.5);
  EXPECT_EQ(m.joint(2).upper, 2.3);
  EXPECT_TRUE(m.joint(0).axis.isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(m.joint(1).axis.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(m.joint(0).parent_to_child.translation().isApprox(Eigen::Vector3d(0, 0.06, 0)));
  EXPECT_TRUE(m.joint(4).parent_to_child.translation().isApprox(Eigen::Vector3d(0, -0.0875, 0)));
  ASSERT_EQ(m.feet().size(), 2u);
  EXPECT_EQ(m.feet()[0].link, "left_foot");
  EXPECT_EQ(m.feet()[1].link, "right_foot");
  EXPECT_EQ(m.feet()[0].body, 3);
  EXPECT_EQ(m.feet()[0].radius, 0.022);
  EXPECT_TRUE(m.feet()[0].center.isApprox(Eigen::Vector3d(0, 0, -0.232)));
  // The shank body holds shank and foot: mass and CoM combined.
  const UrdfInertial& shank = m.bodies()[3].inertial;
  EXPECT_NEAR(shank.mass, 0.1644, 1e-12);
  EXPECT_NEAR(shank.com.z(), (0.154 * -0.116 + 0.0104 * -0.232) / 0.1644, 1e-12);
  const Eigen::Matrix3d& torso = m.bodies()[0].inertial.inertia;
  EXPECT_EQ(torso(0, 2), 0.00564);
  EXPECT_EQ(m.bodies()[0].inertial.com, Eigen::Vector3d(0.0327, 0.0021, 0.0635));
}

TEST(UrdfModelTest, TestBipedIsDifferentButLoads) {
  const UrdfModel m = UrdfModel::FromFile(ModelPath("test_biped.urdf"));
  EXPECT_THAT(m.joint_names(),
              ElementsAre("l_roll", "l_pitch", "l_knee", "r_roll", "r_pitch", "r_knee"));
  EXPECT_EQ(m.bodies()[0].links.size(), 3u);  // pelvis, imu, marker
  EXPECT_NEAR(m.total_mass(), 11.5 + 0.35 + 2 * (1.3 + 2.1 + 0.45), 1e-12);
  EXPECT_TRUE(m.joint(2).axis.isApprox(-Eigen::Vector3d::UnitY()));
  ASSERT_EQ(m.feet().size(), 2u);
  EXPECT_EQ(m.feet()[0].link, "l_tibia");
  EXPECT_TRUE(m.feet()[0].center.isApprox(Eigen::Vector3d(0, 0, -0.31)));
  // The merged pelvis: CoM between pelvis and the fixed imu.
  const Eigen::Isometry3d& x = m.link_in_body(1);
  const Eigen::Vector3d imu_com = x * Eigen::Vector3d(0.01, 0, 0);
  const Eigen::Vector3d expected = (11.5 * Eigen::Vector3d(-0.01, 0.004, 0.08) + 0.35 * imu_com) /
                                   11.85;
  EXPECT_TRUE(m.bodies()[0].inertial.com.isApprox(expected, 1e-12));
}

// A minimal one-legged robot; pieces are replaced to make the bad cases.
std::string Robot(const std::string& joints, const std::string& extra_links = "",
                  const std::string& torso_inertial = "<inertial><mass value=\"2\"/>"
                                                      "<inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>") {
  return "<robot name=\"r\"><link name=\"torso\">" + torso_inertial + "</link>" + extra_links +
         joints + "</robot>";
}

std::string Leg(const std::string& name, const std::string& type = "revolute",
                const std::string& y = "0.1", const std::string& inertial =
                    "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" "
                    "izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>",
                const std::string& parent = "torso") {
  return "<link name=\"" + name + "\">" + inertial +
         "<collision><geometry><sphere radius=\"0.02\"/></geometry></collision></link>"
         "<joint name=\"" + name + "_joint\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + name + "\"/><origin xyz=\"0 " + y +
         " 0\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" "
         "velocity=\"5\"/></joint>";
}

std::string ErrorOf(const std::string& xml) {
  try {
    UrdfModel::FromString(xml, "test.urdf");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(UrdfModelTest, ChildrenFollowDocumentOrderNotAlphabet) {
  // "zz" is written before "aa": document order wins over urdfdom's alphabetical maps.
  const UrdfModel m = UrdfModel::FromString(Robot(Leg("zz", "revolute", "0.1") +
                                                  Leg("aa", "revolute", "-0.1")));
  EXPECT_THAT(m.joint_names(), ElementsAre("zz_joint", "aa_joint"));
  EXPECT_EQ(m.feet()[0].link, "zz");
}

TEST(UrdfModelTest, WorldRootWithFloatingJointIsDropped) {
  const std::string xml =
      "<robot name=\"r\"><link name=\"world\"/><joint name=\"float\" type=\"floating\">"
      "<parent link=\"world\"/><child link=\"torso\"/></joint><link name=\"torso\">"
      "<inertial><mass value=\"2\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" "
      "ixz=\"0\" iyz=\"0\"/></inertial></link>" + Leg("leg") + "</robot>";
  const UrdfModel m = UrdfModel::FromString(xml);
  EXPECT_EQ(m.bodies()[0].name, "torso");
  EXPECT_EQ(m.num_joints(), 1);
}

TEST(UrdfModelTest, PrismaticAndContinuousJoints) {
  const UrdfModel m = UrdfModel::FromString(Robot(Leg("a", "prismatic") + Leg("b", "continuous")));
  EXPECT_EQ(m.joint(0).type, UrdfJointType::kPrismatic);
  EXPECT_EQ(m.joint(1).type, UrdfJointType::kContinuous);
  EXPECT_TRUE(std::isinf(m.joint(1).lower));
  EXPECT_EQ(m.joint(1).effort, 10.0);
}

TEST(UrdfModelTest, InertialOriginRotationIsApplied) {
  const std::string leg =
      "<link name=\"leg\"><inertial><origin xyz=\"0 0 -0.1\" rpy=\"0 0 1.5707963267948966\"/>"
      "<mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.03\" izz=\"0.02\" ixy=\"0\" ixz=\"0\" "
      "iyz=\"0\"/></inertial><collision><geometry><sphere radius=\"0.02\"/></geometry>"
      "</collision></link><joint name=\"j\" type=\"continuous\"><parent link=\"torso\"/>"
      "<child link=\"leg\"/></joint>";
  const UrdfModel m = UrdfModel::FromString(Robot(leg));
  const Eigen::Matrix3d& i = m.bodies()[1].inertial.inertia;
  EXPECT_NEAR(i(0, 0), 0.03, 1e-15);  // x and y swapped by the 90 degree yaw
  EXPECT_NEAR(i(1, 1), 0.01, 1e-15);
  EXPECT_NEAR(m.bodies()[1].inertial.com.z(), -0.1, 1e-15);
}

TEST(UrdfModelTest, MissingFile) {
  try {
    UrdfModel::FromFile("/nonexistent/robot.urdf");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/robot.urdf"));
    EXPECT_THAT(e.what(), HasSubstr("cannot be opened"));
  }
}

TEST(UrdfModelTest, XmlError) {
  const std::string e = ErrorOf("<robot name=\"r\"><link name=\"torso\"></robot>");
  EXPECT_THAT(e, HasSubstr("test.urdf"));
  EXPECT_THAT(e, HasSubstr("XML error at line 1"));
}

TEST(UrdfModelTest, TextThatIsNotUtf8IsRejectedBeforeTheXmlParser) {
  // TinyXML would read past the end of a cut-short sequence (fuzz_urdf's heap-buffer-overflow).
  EXPECT_THAT(ErrorOf("<robot name=\"r\">\n\xEF\xEF"), HasSubstr("a UTF-8 sequence cut short by the end of the text at byte 17 (line 2)"));
  EXPECT_THAT(ErrorOf("<robot name=\"r\xFF\"/>"), HasSubstr("an invalid UTF-8 byte at byte 14 (line 1)"));
  EXPECT_THAT(ErrorOf("<robot name=\"\xC0\xAF\"/>"), HasSubstr("an invalid UTF-8 byte at byte 13"));       // overlong '/'
  EXPECT_THAT(ErrorOf("<robot name=\"\xED\xA0\x80\"/>"), HasSubstr("a malformed UTF-8 sequence at byte 13"));  // a surrogate
  EXPECT_THAT(ErrorOf(std::string("<robot name=\"r\"/>\0<x/>", 22)), HasSubstr("a NUL byte at byte 17 (line 1)"));
  // Well-formed UTF-8 (2-, 3- and 4-byte characters) passes on to the URDF checks.
  const std::string ok = ErrorOf("<robot name=\"r\xC3\xA9\xE2\x82\xAC\xF0\x9F\xA6\xBF\"/>");
  EXPECT_THAT(ok, Not(HasSubstr("UTF-8")));
  EXPECT_THAT(ok, HasSubstr("test.urdf"));
}

TEST(UrdfModelTest, NotARobot) {
  EXPECT_THAT(ErrorOf("<sdf/>"), HasSubstr("root element must be <robot"));
}

TEST(UrdfModelTest, MovingLinkWithoutInertial) {
  const std::string e = ErrorOf(Robot(Leg("leg", "revolute", "0.1", "")));
  EXPECT_THAT(e, HasSubstr("link 'leg' has no <inertial>"));
  EXPECT_THAT(e, HasSubstr("moves on joint 'leg_joint'"));
}

TEST(UrdfModelTest, NonPositiveMass) {
  const std::string e = ErrorOf(Robot(Leg("leg", "revolute", "0.1",
                                          "<inertial><mass value=\"0\"/><inertia ixx=\"0.01\" "
                                          "iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" "
                                          "iyz=\"0\"/></inertial>")));
  EXPECT_THAT(e, HasSubstr("link 'leg'"));
  EXPECT_THAT(e, HasSubstr("mass is 0 kg; it must be > 0"));
}

TEST(UrdfModelTest, InertiaViolatesTriangleInequality) {
  const std::string e = ErrorOf(Robot(Leg("leg", "revolute", "0.1",
                                          "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" "
                                          "iyy=\"0.01\" izz=\"0.05\" ixy=\"0\" ixz=\"0\" "
                                          "iyz=\"0\"/></inertial>")));
  EXPECT_THAT(e, HasSubstr("link 'leg'"));
  EXPECT_THAT(e, HasSubstr("triangle inequality"));
}

TEST(UrdfModelTest, InertiaNotPositiveDefinite) {
  const std::string e = ErrorOf(Robot(Leg("leg", "revolute", "0.1",
                                          "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" "
                                          "iyy=\"0.01\" izz=\"0.01\" ixy=\"0.02\" ixz=\"0\" "
                                          "iyz=\"0\"/></inertial>")));
  EXPECT_THAT(e, HasSubstr("link 'leg'"));
  EXPECT_THAT(e, HasSubstr("not positive definite"));
}

TEST(UrdfModelTest, PlanarJointIsRejected) {
  const std::string e = ErrorOf(Robot(Leg("leg", "planar")));
  EXPECT_THAT(e, HasSubstr("joint 'leg_joint'"));
  EXPECT_THAT(e, HasSubstr("'planar' is not supported"));
}

TEST(UrdfModelTest, FloatingJointInsideTheTreeIsRejected) {
  const std::string e = ErrorOf(Robot(Leg("leg", "floating")));
  EXPECT_THAT(e, HasSubstr("'floating' is not supported"));
  EXPECT_THAT(e, HasSubstr("only the root link floats"));
}

TEST(UrdfModelTest, LinkWithTwoParents) {
  const std::string second =
      "<joint name=\"again\" type=\"fixed\"><parent link=\"torso\"/><child link=\"leg\"/>"
      "</joint>";
  const std::string e = ErrorOf(Robot(Leg("leg") + second));
  EXPECT_THAT(e, HasSubstr("link 'leg' has two parents"));
  EXPECT_THAT(e, HasSubstr("'leg_joint' and 'again'"));
}

TEST(UrdfModelTest, DisconnectedLink) {
  const std::string e = ErrorOf(Robot(Leg("leg"), "<link name=\"lost\"/>"));
  EXPECT_THAT(e, HasSubstr("link 'lost' is not connected to the tree rooted at 'torso'"));
}

TEST(UrdfModelTest, NoFootSphere) {
  const std::string leg =
      "<link name=\"leg\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" "
      "izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial><collision><geometry>"
      "<box size=\"0.1 0.1 0.1\"/></geometry></collision></link><joint name=\"j\" "
      "type=\"continuous\"><parent link=\"torso\"/><child link=\"leg\"/></joint>";
  const std::string e = ErrorOf(Robot(leg));
  EXPECT_THAT(e, HasSubstr("no foot sphere"));
  EXPECT_THAT(e, HasSubstr("leaf link"));
}

TEST(UrdfModelTest, JointNamesAnUndefinedLink) {
  const std::string e = ErrorOf(Robot(Leg("leg", "revolute", "0.1", "", "pelvis")));
  EXPECT_THAT(e, HasSubstr("joint 'leg_joint' names link 'pelvis', which is not defined"));
}

TEST(UrdfModelTest, RevoluteWithoutLimit) {
  const std::string leg =
      "<link name=\"leg\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" "
      "izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial><collision><geometry>"
      "<sphere radius=\"0.02\"/></geometry></collision></link><joint name=\"j\" "
      "type=\"revolute\"><parent link=\"torso\"/><child link=\"leg\"/></joint>";
  const std::string e = ErrorOf(Robot(leg));
  EXPECT_THAT(e, HasSubstr("test.urdf"));
  EXPECT_THAT(e, HasSubstr("limit"));
}

TEST(UrdfModelTest, FloatingRootWithoutMass) {
  const std::string e = ErrorOf(Robot(Leg("leg"), "", ""));
  EXPECT_THAT(e, HasSubstr("link 'torso' has no <inertial>"));
}

}  // namespace
}  // namespace braver
