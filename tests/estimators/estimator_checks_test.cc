// The estimators' helpers: contact trust from the gait, rotation vectors, finiteness checks.
#include "systems/estimators/estimator_checks.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>

namespace braver {
namespace {

TEST(EstimatorChecksTest, ContactTrustRampsAtTouchDownAndLiftOff) {
  GaitState g;
  g.walking = true;
  g.stance[0] = true;
  g.stance[1] = false;
  g.stance_progress[0] = 0.05;
  EXPECT_NEAR(ContactTrust(g, 0, 0.2), 0.25, 1e-12);
  g.stance_progress[0] = 0.5;
  EXPECT_EQ(ContactTrust(g, 0, 0.2), 1.0);
  g.stance_progress[0] = 0.95;
  EXPECT_NEAR(ContactTrust(g, 0, 0.2), 0.25, 1e-12);
  EXPECT_EQ(ContactTrust(g, 1, 0.2), 0.0);  // swing
  EXPECT_EQ(ContactTrust(g, 0, 0.0), 1.0);  // no window
  g.walking = false;
  g.stance_progress[0] = 0.0;
  EXPECT_EQ(ContactTrust(g, 0, 0.2), 1.0);  // standing
}

TEST(EstimatorChecksTest, RotationVectorIsTheLogOfTheRotation) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
  for (double angle : {0.0, 1e-9, 1e-4, 0.3, 2.0, 3.1}) {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    EXPECT_LT((RotationVector(r) - angle * axis).norm(), 1e-12) << angle;
  }
}

TEST(EstimatorChecksTest, NonFiniteReadingsAreDetected) {
  ImuReading imu;
  EXPECT_TRUE(ImuIsFinite(imu));
  imu.rotation(2, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(ImuIsFinite(imu));
  JointReading j;
  EXPECT_TRUE(JointsAreFinite(j));
  j.qd[5] = -std::numeric_limits<double>::infinity();
  EXPECT_FALSE(JointsAreFinite(j));
  EXPECT_FALSE(ModelIsFinite(nullptr));
}

}  // namespace
}  // namespace braver
