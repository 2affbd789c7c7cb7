#pragma once
// MahonyFilter: an on-board attitude filter (Mahony, Hamel and Pflimlin, "Nonlinear
// complementary filters on the special orthogonal group", IEEE TAC 2008, the explicit
// complementary filter with bias estimation), giving the IMU's orientation from its gyro and
// accelerometer instead of the exact orientation the IMU model reports.
//
// With R^ (IMU to world), b^ (gyro bias, rad/s, IMU frame), per sample k of period T, after the
// alignment below:
//   m   = (1/N) sum_(j=k-N+1..k) R^_j f_j - (v_k - v_(k-N)) / (N T)      (world, m/s^2)
//         the accelerometer averaged over a window of W = N T s (one gait cycle), less the mean
//         acceleration over it from the velocity aid v (the base state estimator's torso
//         velocity, world; 0 when unconnected): m = g e_z for the true R whatever the gait's
//         periodic sway (a point-foot biped's f points along its legs, not along gravity)
//   e   = R^' (m / |m| x e_z)   if | |m| - g | <= accel_gate g, else 0
//   w   = omega_k - b^ + k_P e             (rad/s)
//   b^ <- b^ - k_I e T
//   R^ <- R^ exp([w]x T)                   (Rodrigues; R^ re-orthonormalized)
// With N = 1 and no aid, e = f_k / |f_k| x R^' e_z: the explicit complementary filter as published.
// For a small tilt error the correction decays as exp(-k_P t) (N = 1; the window adds a delay of
// about W / 2); a constant gyro bias b leaves a steady tilt error b / k_P with k_I = 0 and none
// with k_I > 0 (b^ -> b on the horizontal axes). An accelerometer bias b_a tilts R^ by |b_a| / g
// (indistinguishable from a tilt).
// Yaw is not observed (the accelerometer sees gravity only): it follows the integrated gyro, and a
// gyro bias on the vertical axis drifts it at that rate.
// Initialization (coarse alignment over the first `align_window_s` of finite samples): the
// gyro propagates a relative attitude D (frame of sample k to that of the first sample, D_0 = I,
// D_(k+1) = D_k exp([omega_k]x T)) and the gated f_k (| |f_k| - g | <= accel_gate g) are summed
// in the first frame, less the aid's velocity change over them:
//   s = sum over gated k of D_k f_k,   R0 = roll and pitch (AttitudeFromAccel, yaw 0) of
//   s - n R0' (v_last - v_first) / (t_last - t_first) (a fixed point, iterated),  R^ = R0 D at the end,
// (n gated samples), R^ = D (level, the prior) before it, b^ = 0. s is n R0' (mean world acceleration +
// g e_z), so the start-up transients (the first sample of a robot starting on its feet reads
// f ~ 0; the next ones the controller's first pushes, |a| of several m/s^2) average out where one
// sample set the attitude 0.2 rad off. After it the window starts full of g e_z at velocity
// the current velocity (the aligned attitude taken as right). With align_window_s = 0 the first gated sample
// alone sets R0.
// The output at sample k is R^ from the samples before it.
// A non-finite sample (a lost IMU packet) leaves R^ and b^ unchanged (counted in
// health.bad_samples, health.valid false); its f and omega pass through as they are.
// The angular rate is output bias-corrected (omega - b^, the rate the filter integrates).
//
// Ports:
//   inputs imu     ImuSample        f (m/s^2), omega (rad/s), IMU frame; R ignored
//          state   RobotState       the velocity aid: only v.segment(3, 3), the torso origin's
//                                   velocity (m/s, world), is read, in Update (no feedthrough);
//                                   unconnected: v = 0; a non-finite v repeats the last one
//   output sample  ImuSample        f of the input, omega - b^ (feedthrough), R = R^ (the
//                                   attitude estimated from samples before this one)
//          bias    Vector<3>        b^, rad/s (no feedthrough)
//          health  EstimatorHealth  valid, bad_samples (no feedthrough)
// Parameters (MahonyFilterConfig), see the struct; InputError names a bad one. No heap allocation per tick.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "systems/model/plant_ports.h"
#include "systems/estimators/estimator_health.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/sensors/imu_sample.h"

namespace braver {

struct MahonyFilterConfig {
  double kp = 2.0;           // k_P, 1/s: tilt correction rate (time constant 0.5 s)
  double ki = 1.0;           // k_I, 1/s^2: bias integration (time constant k_P / k_I = 2 s)
  double accel_gate = 0.5;   // fraction of g: |f| outside g (1 +- gate) is not used
  double align_window_s = 0.1;  // s: coarse alignment at the start (see above)
  double window_s = 0.4;     // W, s: the accelerometer's averaging window (one gait cycle)
  double gravity = 9.81;     // m/s^2
  double period_s = 2e-3;    // T, s
};

class MahonyFilter final : public System {
 public:
  struct Estimate {
    static constexpr const char* kTypeName = "MahonyFilter::Estimate";
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // R^
    Eigen::Vector3d bias = Eigen::Vector3d::Zero();          // b^, rad/s
    bool initialized = false;  // the alignment is over
    Eigen::Matrix3d relative = Eigen::Matrix3d::Identity();  // D_k (alignment)
    Eigen::Vector3d aligned_force = Eigen::Vector3d::Zero();   // m, m/s^2 (sum, first frame)
    Eigen::Vector3d align_velocity[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // the aid's v at the first, last gated sample
    double align_first_s = 0.0, align_last_s = 0.0;  // their times from the first finite sample
    int aligned_samples = 0;
    double align_time_s = 0.0;
    std::vector<Eigen::Vector3d> window;  // the last N R^_j f_j (world, m/s^2), a ring
    Eigen::Vector3d window_sum = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> window_velocity;  // the aid's v_j (world, m/s), same ring
    int window_next = 0;  // the ring's oldest entry
    bool valid = false;  // the last sample was finite
    int bad_samples = 0;
  };

  // Throws InputError naming the parameter (k_P, k_I >= 0, gate in (0, 1], g > 0, T > 0).
  MahonyFilter(std::string name, const MahonyFilterConfig& config = MahonyFilterConfig());
  std::string kind() const override { return "MahonyFilter"; }
  const MahonyFilterConfig& config() const { return config_; }

  InputPort<ImuSample> imu_in() const { return in_; }
  InputPort<RobotState> state_in() const { return velocity_in_; }
  OutputPort<ImuSample> imu() const { return out_; }
  OutputPort<Eigen::Vector3d> bias() const { return bias_; }
  OutputPort<EstimatorHealth> health() const { return health_; }

  void Initialize(Context& ctx) const override { ctx.mutable_state(est_) = InitialEstimate(); }
  void Update(Context& ctx) const override;

  // The attitude with yaw 0 whose roll and pitch put gravity along f (IMU frame): R e_z || f...
  // precisely R' e_z = f / |f|.
  static Eigen::Matrix3d AttitudeFromAccel(const Eigen::Vector3d& f);
  // r exp([phi]x), re-orthonormalized (Rodrigues).
  static Eigen::Matrix3d Propagate(const Eigen::Matrix3d& r, const Eigen::Vector3d& phi);

 private:
  Estimate InitialEstimate() const;
  void CalcImu(const Context& ctx, ImuSample* out) const;
  void CalcBias(const Context& ctx, Eigen::Vector3d* out) const { *out = ctx.state(est_).bias; }
  void CalcHealth(const Context& ctx, EstimatorHealth* out) const;

  MahonyFilterConfig config_;
  InputPort<ImuSample> in_;
  InputPort<RobotState> velocity_in_;
  OutputPort<ImuSample> out_;
  OutputPort<Eigen::Vector3d> bias_;
  OutputPort<EstimatorHealth> health_;
  StateIndex<Estimate> est_;
};

}  // namespace braver
