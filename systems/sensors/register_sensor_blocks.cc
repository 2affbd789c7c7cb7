#include "systems/sensors/register_sensor_blocks.h"

#include <charconv>
#include <cstdint>
#include <string>

#include "systems/framework/input_error.h"
#include "systems/sensors/imu_model.h"
#include "systems/sensors/joint_encoders.h"

namespace braver {
namespace {

std::uint64_t Seed(const Params& p) {
  if (!p.Has("seed")) return 0;
  const std::string s = p.GetString("seed");
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) {
    p.Fail("seed", "must be an integer in [0, 2^64), got '" + s + "'");
  }
  return v;
}

// Constructs B; a parameter error from its constructor gets the spec location in front.
template <class B, class C>
std::unique_ptr<System> Construct(const Params& p, const std::string& name, const C& config) {
  try {
    return std::make_unique<B>(name, config);
  } catch (const InputError& e) {
    throw InputError(p.where() + ": " + e.what());
  }
}

}  // namespace

void RegisterSensorBlocks(BlockRegistry& r) {
  r.RegisterLogType<ImuSample>("ImuSample");
  r.Register("ImuModel",
             "IMU at the torso origin: f = R'(a - g) + bias + noise, omega = R' w + bias + noise, R; "
             "in torso (TorsoMotion), out sample (ImuSample)",
             [](const std::string& name, const Params& p) {
               ImuConfig c;
               c.period_s = p.GetDouble("period", c.period_s);
               c.gyro_noise_stddev = p.GetVector("gyro_noise_stddev", 3, 0.0);
               c.accel_noise_stddev = p.GetVector("accel_noise_stddev", 3, 0.0);
               c.gyro_bias = p.GetVector("gyro_bias", 3, 0.0);
               c.accel_bias = p.GetVector("accel_bias", 3, 0.0);
               c.gravity = p.GetDouble("gravity", c.gravity);
               c.seed = Seed(p);
               return Construct<ImuModel>(p, name, c);
             });
  r.Register("JointEncoders",
             "joint encoders: q = quantize(q + noise) at 2 pi / counts_per_revolution, qd + noise; "
             "in state (RobotState), out sample (JointSample)",
             [](const std::string& name, const Params& p) {
               JointEncodersConfig c;
               c.period_s = p.GetDouble("period", c.period_s);
               c.position_noise_stddev = p.GetVector("position_noise_stddev", 6, 0.0);
               c.velocity_noise_stddev = p.GetVector("velocity_noise_stddev", 6, 0.0);
               c.counts_per_revolution = p.GetInt("counts_per_revolution", 0);
               c.seed = Seed(p);
               return Construct<JointEncoders>(p, name, c);
             });
}

}  // namespace braver
