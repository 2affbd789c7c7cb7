#pragma once
// JointEncoders: the six joint encoders (position) and the drives' velocity readings.
//
// Model (per joint i, sample k; q, qd the true joint angles and rates from RobotState):
//   q_meas,k  = Quantize(q_k + n_q,k),   Quantize(x) = s round(x / s),  s = 2 pi / counts
//               (counts = counts_per_revolution; 0: no quantization, Quantize(x) = x)
//   qd_meas,k = qd_k + n_qd,k
// n_q,k ~ N(0, position_stddev^2), n_qd,k ~ N(0, velocity_stddev^2): white, independent per joint
// and per sample. The rate is not quantized (a drive reports a filtered velocity). With the
// defaults (no noise, no quantization) the sample equals the true state exactly.
//
// Randomness: as in ImuModel, the stream (NormalSampler seeded with `seed`) and the current draw
// are discrete state; n_0 is drawn when the state is made and by Initialize, Update draws n_(k+1)
// (positions of joints 0..5, then rates 0..5); the output is a pure function of state and input.
// Non-finite inputs propagate. No heap allocation per tick.
//
// Ports:
//   input  state   RobotState   the robot state; joint angles q[7:13] (rad), rates v[6:12] (rad/s)
//   output sample  JointSample  q (6, rad), qd (6, rad/s), q order; direct feedthrough from `state`
// Parameters (JointEncodersConfig): period (s, default 2 ms), position/velocity noise stddev
// per joint (rad, rad/s; default 0), counts_per_revolution (>= 0, default 0), seed (uint64).
#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "systems/model/plant_ports.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/primitives/normal_sampler.h"
#include "systems/sensors/joint_sample.h"

namespace braver {

struct JointEncodersConfig {
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  double period_s = 2e-3;                               // s (500 Hz)
  Vector6 position_noise_stddev = Vector6::Zero();      // rad, per joint
  Vector6 velocity_noise_stddev = Vector6::Zero();      // rad/s, per joint
  long counts_per_revolution = 0;                       // 0: no quantization
  std::uint64_t seed = 0;
};

class JointEncoders final : public System {
 public:
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  struct Noise {
    static constexpr const char* kTypeName = "JointEncoders::Noise";
    NormalSampler stream;
    Vector6 position = Vector6::Zero();  // n_q,k, rad
    Vector6 velocity = Vector6::Zero();  // n_qd,k, rad/s
  };

  // Throws InputError naming the parameter if one is out of range.
  JointEncoders(std::string name, const JointEncodersConfig& config = JointEncodersConfig());
  std::string kind() const override { return "JointEncoders"; }
  const JointEncodersConfig& config() const { return config_; }
  // The quantization step 2 pi / counts (rad), 0 without quantization.
  double step() const { return step_; }

  InputPort<RobotState> state() const { return state_; }
  OutputPort<JointSample> sample() const { return sample_; }

  void Initialize(Context& ctx) const override { ctx.mutable_state(noise_) = FirstDraw(); }
  void Update(Context& ctx) const override { Draw(&ctx.mutable_state(noise_)); }

 private:
  Noise FirstDraw() const;
  void Draw(Noise* n) const;
  void CalcSample(const Context& ctx, JointSample* out) const;

  JointEncodersConfig config_;
  double step_ = 0.0;
  InputPort<RobotState> state_;
  OutputPort<JointSample> sample_;
  StateIndex<Noise> noise_;
};

}  // namespace braver
