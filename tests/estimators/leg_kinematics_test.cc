// LegKinematics: the feet relative to the torso and their velocity from the joints, against the
// controller's RobotModel (J_i v at v = (omega, 0, theta_dot)) at random states; bad models.
#include "systems/estimators/leg_kinematics.h"

#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>

#include "systems/model/robot_model.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

TEST(LegKinematicsTest, AgreesWithTheRobotModel) {
  const UrdfModel urdf = UrdfModel::FromFile(UrdfModel::BraverUrdfPath());
  const LegKinematics legs(urdf);
  RobotModel model(urdf);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Quaterniond quat = Eigen::Quaterniond(u(gen), u(gen), u(gen), u(gen)).normalized();
    LegKinematics::Vector6 theta, theta_dot;
    for (int j = 0; j < 6; ++j) {
      theta[j] = 1.5 * u(gen);
      theta_dot[j] = 3.0 * u(gen);
    }
    const Eigen::Vector3d omega(u(gen), u(gen), u(gen));
    Eigen::VectorXd q = Eigen::VectorXd::Zero(13), v = Eigen::VectorXd::Zero(12);
    q[3] = quat.w();
    q[4] = quat.x();
    q[5] = quat.y();
    q[6] = quat.z();
    q.tail<6>() = theta;
    v.head<3>() = omega;
    v.tail<6>() = theta_dot;
    model.Update(q, v);
    LegKinematics::Feet feet;
    legs.Compute(quat.toRotationMatrix(), theta, &feet);
    for (int i = 0; i < 2; ++i) {
      EXPECT_LT((feet.r[i] - model.foot_position(i)).norm(), 1e-15) << trial;
      const Eigen::Vector3d vel = omega.cross(feet.r[i]) + feet.jacobian[i] * theta_dot;
      EXPECT_LT((vel - model.foot_jacobian(i) * v).norm(), 1e-14) << trial;
      EXPECT_LT((feet.jacobian[i] - model.foot_jacobian(i).rightCols<6>()).norm(), 1e-15) << trial;
    }
  }
}

TEST(LegKinematicsTest, NeedsABipedWithSixJoints) {
  const std::string one_leg = R"(<robot name="hopper">
    <link name="torso"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <link name="shank"><inertial><mass value="0.1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
      <collision><origin xyz="0 0 -0.3"/><geometry><sphere radius="0.02"/></geometry></collision></link>
    <joint name="knee" type="revolute"><parent link="torso"/><child link="shank"/><axis xyz="0 1 0"/>
      <limit lower="-1" upper="1" effort="10" velocity="10"/></joint>
  </robot>)";
  EXPECT_THROW(LegKinematics(UrdfModel::FromString(one_leg)), InputError);
}

}  // namespace
}  // namespace braver
