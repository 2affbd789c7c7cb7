#pragma once
// ImuModel: the IMU at the torso origin (shared/braver.md: gyro and accelerometer sampled at
// 500 Hz), modelled after Drake's systems/sensors/accelerometer.h and gyroscope.h.
//
// Model (IMU frame = torso frame, at the torso origin; R torso to world; g = 9.81 m/s^2):
//   specific force  f_k = R' (a - g_w) + b_a + n_a,k     g_w = (0, 0, -g) (world z up)
//   angular rate    w_k = R' omega + b_g + n_g,k
//   orientation     R_k = R (the true attitude; no attitude error model)
// with a the kinematic acceleration of the torso origin and omega the torso angular velocity,
// both in world (TorsoMotion). At rest and level f = (0, 0, +g); in free fall f = 0.
// b_a, b_g are constant biases; n_a,k, n_g,k ~ N(0, diag(stddev^2)) are white, independent per
// axis and per sample.
//
// Randomness: the noise stream (NormalSampler seeded with `seed`) and the current draw n_k are
// discrete state in the Context. n_0 is drawn when the state is made and again by Initialize;
// Update draws n_(k+1) (gyro x y z, then accelerometer x y z); the output only reads it, so it is
// a pure function of state and input. Same seed, same samples; a fresh Context repeats a run.
// A non-finite input is not an error: it propagates into the sample (estimators flag it).
// No heap allocation per tick.
//
// Ports:
//   input  torso   TorsoMotion  torso pose, angular velocity (rad/s, world) and linear
//                               acceleration of the torso origin (m/s^2, world), from the plant
//   output sample  ImuSample    f (m/s^2, IMU frame), omega (rad/s, IMU frame), R (IMU to
//                               world); direct feedthrough from `torso`
// Parameters (ImuConfig): period (s, default 2 ms), gyro/accel noise stddev and bias per axis
// (rad/s, m/s^2; default 0), gravity (m/s^2, default 9.81), seed (uint64, default 0).
#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "systems/model/plant_ports.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/primitives/normal_sampler.h"
#include "systems/sensors/imu_sample.h"

namespace braver {

struct ImuConfig {
  double period_s = 2e-3;                                        // s (500 Hz)
  Eigen::Vector3d gyro_noise_stddev = Eigen::Vector3d::Zero();   // rad/s, per axis
  Eigen::Vector3d accel_noise_stddev = Eigen::Vector3d::Zero();  // m/s^2, per axis
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();           // rad/s, IMU frame
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();          // m/s^2, IMU frame
  double gravity = 9.81;                                         // m/s^2 along world -z
  std::uint64_t seed = 0;
};

class ImuModel final : public System {
 public:
  // The current noise draw and the stream it comes from (discrete state "noise").
  struct Noise {
    static constexpr const char* kTypeName = "ImuModel::Noise";
    NormalSampler stream;
    Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   // n_g,k, rad/s
    Eigen::Vector3d accel = Eigen::Vector3d::Zero();  // n_a,k, m/s^2
  };

  // Throws InputError naming the parameter if one is out of range.
  ImuModel(std::string name, const ImuConfig& config = ImuConfig());
  std::string kind() const override { return "ImuModel"; }
  const ImuConfig& config() const { return config_; }

  InputPort<TorsoMotion> torso() const { return torso_; }
  OutputPort<ImuSample> sample() const { return sample_; }

  void Initialize(Context& ctx) const override { ctx.mutable_state(noise_) = FirstDraw(); }
  void Update(Context& ctx) const override { Draw(&ctx.mutable_state(noise_)); }

 private:
  Noise FirstDraw() const;
  void Draw(Noise* n) const;
  void CalcSample(const Context& ctx, ImuSample* out) const;

  ImuConfig config_;
  InputPort<TorsoMotion> torso_;
  OutputPort<ImuSample> sample_;
  StateIndex<Noise> noise_;
};

}  // namespace braver
