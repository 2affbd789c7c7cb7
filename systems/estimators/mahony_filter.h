#pragma once
// MahonyFilter: an on-board attitude filter (Mahony, Hamel and Pflimlin, "Nonlinear
// complementary filters on the special orthogonal group", IEEE TAC 2008, the explicit
// complementary filter with bias estimation), giving the IMU's orientation from its gyro and
// accelerometer instead of the exact orientation the IMU model reports.
//
// With R^ (IMU to world), b^ (gyro bias, rad/s, IMU frame), per sample k of period T:
//   v^  = R^' e_z                          gravity's direction predicted in the IMU frame
//   a   = f_k / |f_k|                      measured (at rest f = R' (0, 0, g))
//   e   = a x v^   if | |f_k| - g | <= accel_gate g, else 0   (no correction under impacts)
//   w   = omega_k - b^ + k_P e             (rad/s)
//   b^ <- b^ - k_I e T
//   R^ <- R^ exp([w]x T)                   (Rodrigues; R^ re-orthonormalized)
// For a small tilt error the correction decays as exp(-k_P t); a constant gyro bias b leaves a
// steady tilt error b / k_P with k_I = 0 and none with k_I > 0 (b^ -> b on the horizontal axes).
// Yaw is not observed (the accelerometer sees gravity only): it follows the integrated gyro.
// Initialization: R^ = I (level), b^ = 0; at the first sample whose |f| passes the gate R^ = the
// roll and pitch of f (yaw 0). (Not from any f: a robot dropped onto its feet reads f ~ 0 at
// first, whose direction is noise.) The output at sample k is R^ from the samples before it.
// A non-finite sample (a lost IMU packet) leaves R^ and b^ unchanged (counted in
// health.bad_samples, health.valid false); its f and omega pass through as they are.
//
// Ports:
//   input  imu     ImuSample        f (m/s^2), omega (rad/s), IMU frame; R ignored
//   output sample  ImuSample        f and omega of the input (feedthrough), R = R^ (the attitude
//                                   estimated from samples before this one)
//          bias    Vector<3>        b^, rad/s (no feedthrough)
//          health  EstimatorHealth  valid, bad_samples (no feedthrough)
// Parameters (MahonyFilterConfig), see the struct. No heap allocation per tick.
#include <string>

#include <Eigen/Core>

#include "systems/estimators/estimator_health.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/sensors/imu_sample.h"

namespace braver {

struct MahonyFilterConfig {
  double kp = 2.0;           // k_P, 1/s: tilt correction rate (time constant 0.5 s)
  double ki = 0.1;           // k_I, 1/s^2: bias integration
  double accel_gate = 0.5;   // fraction of g: |f| outside g (1 +- gate) is not used
  double gravity = 9.81;     // m/s^2
  double period_s = 2e-3;    // T, s
};

class MahonyFilter final : public System {
 public:
  struct Estimate {
    static constexpr const char* kTypeName = "MahonyFilter::Estimate";
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // R^
    Eigen::Vector3d bias = Eigen::Vector3d::Zero();          // b^, rad/s
    bool initialized = false;
    bool valid = false;  // the last sample was finite
    int bad_samples = 0;
  };

  // Throws InputError naming the parameter (k_P, k_I >= 0, gate in (0, 1], g > 0, T > 0).
  MahonyFilter(std::string name, const MahonyFilterConfig& config = MahonyFilterConfig());
  std::string kind() const override { return "MahonyFilter"; }
  const MahonyFilterConfig& config() const { return config_; }

  InputPort<ImuSample> imu_in() const { return in_; }
  OutputPort<ImuSample> imu() const { return out_; }
  OutputPort<Eigen::Vector3d> bias() const { return bias_; }
  OutputPort<EstimatorHealth> health() const { return health_; }

  void Initialize(Context& ctx) const override { ctx.mutable_state(est_) = Estimate{}; }
  void Update(Context& ctx) const override;

  // The attitude with yaw 0 whose roll and pitch put gravity along f (IMU frame): R e_z || f...
  // precisely R' e_z = f / |f|.
  static Eigen::Matrix3d AttitudeFromAccel(const Eigen::Vector3d& f);

 private:
  void CalcImu(const Context& ctx, ImuSample* out) const;
  void CalcBias(const Context& ctx, Eigen::Vector3d* out) const { *out = ctx.state(est_).bias; }
  void CalcHealth(const Context& ctx, EstimatorHealth* out) const;

  MahonyFilterConfig config_;
  InputPort<ImuSample> in_;
  OutputPort<ImuSample> out_;
  OutputPort<Eigen::Vector3d> bias_;
  OutputPort<EstimatorHealth> health_;
  StateIndex<Estimate> est_;
};

}  // namespace braver
