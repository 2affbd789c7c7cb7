// BuildLowLagEstimator: the same ports as the proposed estimator's diagram (a wiring swaps one
// for the other), the shared front end (the raw estimates of both diagrams on one run are the
// same numbers), the smoothing rule against its closed form, and the flying plant's constant
// wrench recovered through the short moving average.
#include "systems/estimators/low_lag_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <set>
#include <utility>

#include "systems/estimators/gait_noise_canceller.h"
#include "systems/estimators/proposed_estimator.h"
#include "systems/framework/graphviz.h"
#include "systems/framework/simulator.h"
#include "tests/estimators/estimator_diagram_rig.h"

namespace braver {
namespace {

using namespace test;

std::set<std::pair<std::string, std::string>> Ports(const Diagram& d, bool inputs) {
  std::set<std::pair<std::string, std::string>> s;
  const int n = inputs ? d.num_inputs() : d.num_outputs();
  for (int i = 0; i < n; ++i) {
    if (inputs) {
      s.insert({d.input_info(i).name, d.input_info(i).type_name});
    } else {
      s.insert({d.output_info(i).name, d.output_info(i).type_name});
    }
  }
  return s;
}

TEST(LowLagEstimatorTest, HasTheProposedEstimatorsPorts) {
  const auto low = BuildLowLagEstimator();
  const auto proposed = BuildDisturbanceEstimator();
  EXPECT_EQ(Ports(*low, true), Ports(*proposed, true));
  EXPECT_EQ(Ports(*low, false), Ports(*proposed, false));
  const std::string dot = ToDot(*low);
  for (const char* name : {"interaction_forces", "angular_acceleration_kf", "com_force", "com_torque", "canceller_force",
                           "canceller_torque", "GaitNoiseCanceller"})
    EXPECT_NE(dot.find(name), std::string::npos) << name;
  EXPECT_EQ(dot.find("MovingAverage"), std::string::npos);
}

// T_s = min(T, max(T0, T1 sqrt(sigma / 1 rad/s))) per axis.
TEST(LowLagEstimatorTest, SmoothingFollowsTheGyroNoise) {
  LowLagEstimatorConfig c;
  const Eigen::Vector3d floors(0.04, 0.04, 0.10);
  c.kf.gyro_noise = 0.01;  // the default: 0.2 * 0.1 = 0.02 s < the floors
  EXPECT_TRUE(LowLagSmoothing(floors, c).isApprox(floors));
  c.kf.gyro_noise = 1.0;  // eq. 32
  EXPECT_TRUE(LowLagSmoothing(floors, c).isApprox(Eigen::Vector3d::Constant(0.20)));
  c.kf.gyro_noise = 0.5625;  // 0.2 * 0.75
  EXPECT_TRUE(LowLagSmoothing(floors, c).isApprox(Eigen::Vector3d(0.15, 0.15, 0.15)));
  c.kf.gyro_noise = 0.09;  // 0.06 s: above the x, y floors, below the vertical one
  EXPECT_TRUE(LowLagSmoothing(floors, c).isApprox(Eigen::Vector3d(0.06, 0.06, 0.10)));
  c.kf.gyro_noise = 9.0;  // 0.6 s: capped at one gait cycle
  EXPECT_TRUE(LowLagSmoothing(floors, c).isApprox(Eigen::Vector3d::Constant(0.4)));
  // The blocks get the windows: 0.20 s = 100 samples at 1 rad/s.
  c.kf.gyro_noise = 1.0;
  const auto d = BuildLowLagEstimator(c);
  const auto* torque = dynamic_cast<const GaitNoiseCanceller*>(d->FindChild("canceller_torque"));
  ASSERT_NE(torque, nullptr);
  EXPECT_EQ(torque->windows(), Eigen::Vector3i::Constant(100));
  EXPECT_EQ(torque->bins(), 200);
}

TEST(LowLagEstimatorTest, ABadGaitCycleIsNamed) {
  LowLagEstimatorConfig c;
  c.gait_cycle_s = 0.401;
  try {
    BuildLowLagEstimator(c);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gait_cycle_s"), std::string::npos) << e.what();
  }
}

// The low-lag front end keeps every leg's force; the proposed estimator keeps the paper's policy.
TEST(LowLagEstimatorTest, KeepsEveryLegsForce) {
  EXPECT_EQ(LowLagEstimatorConfig{}.forces.contact, ContactPolicy::kAllLegs);
  EXPECT_EQ(DisturbanceEstimatorConfig{}.forces.contact, ContactPolicy::kPlannedOrLoaded);
}

// On the flying plant under a constant wrench at the torso CoM (both legs swinging: nothing to
// cancel), the raw estimates of both diagrams, configured alike, are identical (one front end), and the low-lag
// estimate is the truth (about the robot's CoM, turning with the torso) through the stage's
// short moving average: within 0.02 N / 0.005 N m of the per-axis mean of the last W_i truths.
TEST(LowLagEstimatorTest, SharesTheFrontEndAndTracksTheFlyingPlantsWrench) {
  LowLagEstimatorConfig lc;
  lc.kf.gyro_noise = 1e-4;
  lc.kf.attitude_noise = 1e-5;
  DisturbanceEstimatorConfig pc;
  pc.kf = lc.kf;
  pc.forces = lc.forces;  // the low-lag front end keeps every leg's force (low_lag_estimator.h)
  std::vector<std::unique_ptr<Diagram>> est;
  est.push_back(BuildLowLagEstimator(lc));
  est.push_back(BuildDisturbanceEstimator(pc));
  const V6 applied = (V6() << 3.0, -8.0, 5.0, 0.5, -0.3, 0.2).finished();
  Rig r = MakeRig(std::move(est), [applied](double) { return applied; });
  Simulator sim(*r.diagram);
  sim.Initialize();
  const Diagram& low = *r.estimators[0];
  const Diagram& proposed = *r.estimators[1];
  Eigen::Matrix<int, 6, 1> w;
  w << dynamic_cast<const GaitNoiseCanceller*>(low.FindChild("canceller_force"))->windows(),
      dynamic_cast<const GaitNoiseCanceller*>(low.FindChild("canceller_torque"))->windows();
  EXPECT_EQ(w, (Eigen::Matrix<int, 6, 1>() << 20, 20, 50, 20, 20, 20).finished());
  std::deque<V6> truths;
  V6 worst = V6::Zero();
  for (long k = 1; k <= 500; ++k) {
    sim.AdvanceTo(k * kDt);
    ASSERT_EQ(sim.context().Get(low.GetOutput<V3>("f_ext_raw")), sim.context().Get(proposed.GetOutput<V3>("f_ext_raw")));
    ASSERT_EQ(sim.context().Get(low.GetOutput<V3>("tau_ext_raw")), sim.context().Get(proposed.GetOutput<V3>("tau_ext_raw")));
    truths.push_front(sim.context().Get(r.plant->external_wrench()));
    if (k < 100) continue;  // the Kalman filter's start-up
    const V6 y = sim.context().Get(low.GetOutput<V6>("wrench"));
    for (int i = 0; i < 6; ++i) {
      double mean = 0.0;
      for (int j = 0; j < w[i]; ++j) mean += truths[j][i] / w[i];
      worst[i] = std::max(worst[i], std::abs(y[i] - mean));
    }
  }
  Report("flying plant: largest force error against the W-sample mean of the truth (N)", worst.head<3>().maxCoeff());
  Report("flying plant: largest torque error against the W-sample mean of the truth (N m)", worst.tail<3>().maxCoeff());
  EXPECT_LT(worst.head<3>().maxCoeff(), 0.02);
  EXPECT_LT(worst.tail<3>().maxCoeff(), 0.005);
}

}  // namespace
}  // namespace braver
