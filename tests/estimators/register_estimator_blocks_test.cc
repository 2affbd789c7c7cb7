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

}  // namespace
}  // namespace braver
