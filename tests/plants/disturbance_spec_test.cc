#include "plants/disturbance_spec.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

using ::testing::HasSubstr;
constexpr double kPi = 3.14159265358979323846;

TEST(DisturbanceSpecTest, PapersSineForce) {
  const DisturbanceSpec d = DisturbanceSpec::Parse("force:y:sine:amp=10:period=2");
  EXPECT_EQ(d.kind(), DisturbanceSpec::Kind::kForce);
  EXPECT_EQ(d.axis(), 1);
  EXPECT_EQ(d.shape(), DisturbanceSpec::Shape::kSine);
  EXPECT_EQ(d.amplitude(), 10.0);
  EXPECT_EQ(d.period(), 2.0);
  EXPECT_EQ(d.start(), 0.0);
  EXPECT_TRUE(std::isinf(d.duration()));
  EXPECT_NEAR(d.Value(0.5), 10.0, 1e-12);
  EXPECT_NEAR(d.Value(1.5), -10.0, 1e-12);
  const DisturbanceSpec::Vector6 w = d.Wrench(0.5);
  EXPECT_NEAR(w[1], 10.0, 1e-12);
  EXPECT_EQ(w[0] + w[2] + w[3] + w[4] + w[5], 0.0);
}

TEST(DisturbanceSpecTest, PapersRollTorque) {
  const DisturbanceSpec d = DisturbanceSpec::Parse("torque:x:sine:amp=2.5:period=2");
  const DisturbanceSpec::Vector6 w = d.Wrench(0.25);
  EXPECT_NEAR(w[3], 2.5 * std::sin(2 * kPi * 0.25 / 2), 1e-12);
  EXPECT_EQ(w.head<3>(), Eigen::Vector3d::Zero());
}

TEST(DisturbanceSpecTest, PushPulseIsHalfOpen) {
  const DisturbanceSpec d = DisturbanceSpec::Parse("force:x:pulse:amp=60:start=5:duration=0.1");
  EXPECT_EQ(d.Value(4.999), 0.0);
  EXPECT_EQ(d.Value(5.0), 60.0);
  EXPECT_EQ(d.Value(5.0999), 60.0);
  EXPECT_EQ(d.Value(5.1), 0.0);
  int samples = 0;  // 50 samples at 2 ms
  for (int k = 0; k < 5000; ++k) samples += d.Value(k * 0.002) != 0.0;
  EXPECT_EQ(samples, 50);
}

TEST(DisturbanceSpecTest, StepAndSquare) {
  const DisturbanceSpec step = DisturbanceSpec::Parse("torque:z:step:amp=-3:start=1");
  EXPECT_EQ(step.Value(0.99), 0.0);
  EXPECT_EQ(step.Value(1.0), -3.0);
  EXPECT_EQ(step.Value(1e6), -3.0);
  EXPECT_EQ(step.Wrench(2.0)[5], -3.0);
  const DisturbanceSpec sq =
      DisturbanceSpec::Parse("force:z:square:amp=4:period=1:start=2:duration=3");
  EXPECT_EQ(sq.Value(1.9), 0.0);
  EXPECT_EQ(sq.Value(2.0), 4.0);
  EXPECT_EQ(sq.Value(2.49), 4.0);
  EXPECT_EQ(sq.Value(2.5), -4.0);
  EXPECT_EQ(sq.Value(3.2), 4.0);
  EXPECT_EQ(sq.Value(5.0), 0.0);
}

TEST(DisturbanceSpecTest, SineWindowStartsAtPhaseZero) {
  const DisturbanceSpec d = DisturbanceSpec::Parse("force:x:sine:amp=1:period=4:start=3:duration=2");
  EXPECT_EQ(d.Value(3.0), 0.0);
  EXPECT_NEAR(d.Value(4.0), 1.0, 1e-12);
  EXPECT_EQ(d.Value(5.0), 0.0);  // window ended
}

TEST(DisturbanceSpecTest, WrenchesAddUp) {
  const auto specs = DisturbanceSpec::ParseAll(
      {"force:x:step:amp=1", "force:x:step:amp=2", "torque:y:step:amp=0.5"});
  const DisturbanceSpec::Vector6 w = DisturbanceSpec::Wrench(specs, 1.0);
  EXPECT_EQ(w[0], 3.0);
  EXPECT_EQ(w[4], 0.5);
}

TEST(DisturbanceSpecTest, CaseInsensitiveAndRoundTrip) {
  const DisturbanceSpec d = DisturbanceSpec::Parse("Force:Y:Sine:AMP=10:period=2:start=1.5");
  const DisturbanceSpec again = DisturbanceSpec::Parse(d.ToString());
  EXPECT_EQ(again.ToString(), d.ToString());
  EXPECT_EQ(d.ToString(), "force:y:sine:amp=10:period=2:start=1.5");
}

std::string ErrorOf(const std::string& spec) {
  try {
    DisturbanceSpec::Parse(spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(DisturbanceSpecTest, BadSpecsQuoteTheBadPartAndShowTheGrammar) {
  struct Case {
    const char* spec;
    const char* says;
  };
  const Case cases[] = {
      {"force:y", "at least KIND:AXIS:SHAPE"},
      {"push:y:sine:amp=1:period=2", "kind 'push' is not force or torque"},
      {"force:w:sine:amp=1:period=2", "axis 'w' is not x, y or z"},
      {"force:x:ramp:amp=1", "shape 'ramp' is not sine, step, pulse or square"},
      {"force:x:sine:period=2", "amp=... is required"},
      {"force:x:sine:amp=1", "period=... (s) is required for sine"},
      {"force:x:step:amp=1:period=2", "unknown key 'period'"},
      {"force:x:step:amp=ten", "'amp=ten': 'ten' is not a finite number"},
      {"force:x:step:amp=1:amp=2", "key 'amp' is given twice"},
      {"force:x:step:amp", "'amp' is not key=value"},
      {"force:x:sine:amp=1:period=0", "period must be > 0"},
      {"force:x:pulse:amp=1:duration=-1", "duration must be > 0"},
      {"force:x:pulse:amp=1:start=-2", "start must be >= 0"},
      {"force:x:step:amp=inf", "not a finite number"},
  };
  for (const Case& c : cases) {
    const std::string e = ErrorOf(c.spec);
    EXPECT_THAT(e, HasSubstr(std::string("'") + c.spec + "'")) << c.spec;
    EXPECT_THAT(e, HasSubstr(c.says)) << c.spec;
    EXPECT_THAT(e, HasSubstr("Grammar: KIND:AXIS:SHAPE")) << c.spec;
  }
}

TEST(LoadSpecTest, CartAndBox) {
  PlantConfig config;
  ApplyLoadSpec("cart", &config);
  EXPECT_TRUE(config.cart.enabled);
  EXPECT_EQ(config.cart.mass, 7.0);
  ApplyLoadSpec("cart:mass=9:friction=0.2:rope=0.8", &config);
  EXPECT_EQ(config.cart.mass, 9.0);
  EXPECT_EQ(config.cart.friction, 0.2);
  EXPECT_EQ(config.cart.rope_rest_length, 0.8);
  EXPECT_FALSE(config.box.enabled);
  ApplyLoadSpec("box:mass=2:start=5:duration=10", &config);
  EXPECT_TRUE(config.box.enabled);
  EXPECT_EQ(config.box.mass, 2.0);
  EXPECT_EQ(config.box.start, 5.0);
  EXPECT_EQ(config.box.duration, 10.0);
  PlantConfig defaults;
  ApplyLoadSpec("box", &defaults);
  EXPECT_EQ(defaults.box.mass, 2.0);
  EXPECT_EQ(defaults.box.start, 5.0);
}

TEST(LoadSpecTest, BadLoads) {
  PlantConfig config;
  auto error = [&](const std::string& spec) {
    try {
      ApplyLoadSpec(spec, &config);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error("trolley"), HasSubstr("'trolley' is not cart or box"));
  EXPECT_THAT(error("cart:mass=-7"), HasSubstr("mass must be > 0 kg"));
  EXPECT_THAT(error("box:weight=2"), HasSubstr("unknown key 'weight'"));
  EXPECT_THAT(error("box:duration=0"), HasSubstr("duration must be > 0"));
  EXPECT_THAT(error("cart:mass=x"), HasSubstr("Grammar: cart[:mass=KG]"));
}

}  // namespace
}  // namespace braver
