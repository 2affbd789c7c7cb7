// RobotModel alone (no engine); its dynamics against MuJoCo's: tests/plants/robot_model_mujoco_test.cc.
#include "systems/model/robot_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <random>

#include "tests/allocation_counter.h"
#include "systems/framework/data_path.h"
#include "tests/model/random_state.h"

namespace braver {
namespace {

using test::RandomState;

TEST(RobotModelTest, UpdateDoesNotAllocate) {
  test::ExpectCounterSeesEveryAllocator();
  RobotModel model(UrdfModel::BraverUrdfPath());
  std::mt19937 gen(7);
  std::vector<Eigen::VectorXd> qs(50), vs(50);
  for (int i = 0; i < 50; ++i) RandomState(model, &gen, &qs[i], &vs[i]);
  model.Update(qs[0], vs[0]);
  const long before = test::AllocationCount();
  double sink = 0.0;
  for (int k = 0; k < 1000; ++k) {
    model.Update(qs[k % 50], vs[k % 50]);
    sink += model.mass_matrix()(0, 0) + model.foot_jacobian(1)(2, 8) + model.com_position().z();
  }
  EXPECT_EQ(test::AllocationCount() - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(RobotModelTest, NamesLimitsAndSizes) {
  RobotModel model(UrdfModel::BraverUrdfPath());
  EXPECT_EQ(model.nq(), 13);
  EXPECT_EQ(model.nv(), 12);
  EXPECT_THAT(model.joint_names(),
              ::testing::ElementsAre("left_abad_joint", "left_hip_joint", "left_knee_joint",
                                     "right_abad_joint", "right_hip_joint", "right_knee_joint"));
  EXPECT_THAT(model.foot_names(), ::testing::ElementsAre("left_foot", "right_foot"));
  EXPECT_EQ(model.effort_limits(), Eigen::VectorXd::Constant(6, 40.0));
  EXPECT_EQ(model.velocity_limits(), Eigen::VectorXd::Constant(6, 30.0));
  EXPECT_NEAR(model.total_mass(), 8.59904, 1e-12);
  EXPECT_THROW(model.Update(Eigen::VectorXd::Zero(12), Eigen::VectorXd::Zero(12)),
               std::invalid_argument);
}

TEST(RobotModelTest, NominalStanceFootUnderTheHip) {
  // braver.urdf's sign conventions: hip -0.7, knee +1.3 puts the foot centre 0.360 m below
  // and 0.011 m ahead of the hip-pitch axis.
  RobotModel model(UrdfModel::BraverUrdfPath());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(13);
  q[3] = 1.0;
  q.tail(6) << 0.0, -0.7, 1.3, 0.0, -0.7, 1.3;
  model.Update(q, Eigen::VectorXd::Zero(12));
  const Eigen::Vector3d left = model.foot_position(0);
  const Eigen::Vector3d right = model.foot_position(1);
  EXPECT_NEAR(left.x(), 0.22 * std::sin(0.7) - 0.232 * std::sin(0.6), 1e-12);
  EXPECT_NEAR(left.z(), -(0.22 * std::cos(0.7) + 0.232 * std::cos(0.6)), 1e-12);
  EXPECT_NEAR(left.y(), 0.1475, 1e-12);
  EXPECT_NEAR(right.y(), -0.1475, 1e-12);
  EXPECT_NEAR(left.x(), 0.0107, 1e-3);
  EXPECT_NEAR(-left.z() + 0.022, 0.382, 1e-3);
}

TEST(RobotModelTest, QuaternionIsNormalized) {
  RobotModel model(UrdfModel::BraverUrdfPath());
  std::mt19937 gen(3);
  Eigen::VectorXd q, v;
  RandomState(model, &gen, &q, &v);
  model.Update(q, v);
  const Eigen::MatrixXd m = model.mass_matrix();
  q.segment<4>(3) *= 1.7;
  model.Update(q, v);
  EXPECT_LT((model.mass_matrix() - m).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace braver
