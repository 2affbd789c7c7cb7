// RegisterEstimatorBlocks: every registered type is made from a spec's parameters, unknown keys
// and bad values are errors naming the block.
#include "systems/estimators/register_estimator_blocks.h"

#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include "systems/estimators/momentum_observer.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

std::unique_ptr<System> Make(const BlockRegistry& r, const std::string& type, const std::string& yaml) {
  Params p(YAML::Load(yaml), "spec.yaml:3, block 'b' (" + type + ")");
  auto s = r.Make(type, "b", p);
  p.CheckAllUsed();
  return s;
}

TEST(RegisterEstimatorBlocksTest, EveryTypeIsMadeFromItsParameters) {
  BlockRegistry r;
  RegisterEstimatorBlocks(r);
  for (const char* type : {"InteractionForceEstimator", "ComForceEstimator", "AngularAccelerationKf",
                           "ComTorqueEstimator", "MomentumObserver", "WrenchMux"}) {
    ASSERT_TRUE(r.Has(type)) << type;
    EXPECT_EQ(Make(r, type, "{}")->kind(), type);
  }
  auto gm = Make(r, "MomentumObserver", "{cutoff_hz: 5, period: 0.002, exact_discrete_pole: false}");
  EXPECT_DOUBLE_EQ(static_cast<MomentumObserver&>(*gm).linear_gain(), 2.0 * M_PI * 5.0);
  EXPECT_EQ(Make(r, "ComForceEstimator", "{leg_motion_correction: false}")->num_inputs(), 3);
  EXPECT_NO_THROW(Make(r, "InteractionForceEstimator", "{contact: planned, contact_threshold: 20, at_contact_point: false}"));
  EXPECT_THROW(Make(r, "InteractionForceEstimator", "{contact: sometimes}"), InputError);
}

TEST(RegisterEstimatorBlocksTest, BadParametersNameTheBlock) {
  BlockRegistry r;
  RegisterEstimatorBlocks(r);
  try {
    Make(r, "AngularAccelerationKf", "{gyro_noise: -1}");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("spec.yaml:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("gyro_noise"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Make(r, "ComTorqueEstimator", "{cutof_hz: 5}"), InputError);
}

TEST(RegisterEstimatorBlocksTest, BaseStateAndAttitudeEstimatorsAreSpecBlocks) {
  BlockRegistry r;
  RegisterEstimatorBlocks(r);
  EXPECT_EQ(Make(r, "BaseStateEstimator", "{}")->kind(), "BaseStateEstimator");
  EXPECT_EQ(Make(r, "MahonyFilter", "{kp: 3, ki: 0.5}")->kind(), "MahonyFilter");
  EXPECT_THROW(Make(r, "BaseStateEstimator", "{urdf: /nonexistent.urdf}"), InputError);
}

// Every observer of the registry is a composite block type with the port contract of
// observer_registry.h; its parameters are read by name and checked against their ranges.
TEST(RegisterEstimatorBlocksTest, EveryObserverIsASpecBlockWithTheContractPorts) {
  BlockRegistry r;
  RegisterObserverBlocks(r, Observers());
  for (const auto& e : Observers().entries()) {
    ASSERT_TRUE(r.Has(e.BlockType())) << e.name;
    auto d = Make(r, e.BlockType(), "{period: 0.002, gait_cycle: 0.4}");
    EXPECT_EQ(d->name(), "b");
    for (const char* out : {"f_ext", "tau_ext", "wrench"}) EXPECT_GE(d->FindOutput(out), 0) << e.name << " " << out;
    EXPECT_EQ(d->FindInput("imu") >= 0, e.reads_imu) << e.name;
  }
  EXPECT_NO_THROW(Make(r, "GmObserver", "{cutoff_hz: 5}"));
  try {
    Make(r, "GmObserver", "{cutoff_hz: 0}");
    FAIL();
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("spec.yaml:3, block 'b' (GmObserver)"), std::string::npos) << what;
    EXPECT_NE(what.find("parameter 'cutoff_hz' = 0 Hz is out of range (0, inf) Hz"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace braver
