#pragma once
// AngularAccelerationKf: the torso's angular acceleration from the IMU, the paper's eqs. 11-16:
// a linear Kalman filter with state X = (phi, omega, omega_dot) (9), all in the world frame,
//   X_k = F X_{k-1} + W~,   Z_k = H X_k + V,   Z = (phi, omega)
//   F = [I  dt I  dt^2/2 I; 0  I  dt I; 0  0  I],   H = [I 0 0; 0 I 0]      (eqs. 13, 14)
// with the input term B U (U the angular jerk) folded into the process noise (eqs. 15, 16):
//   W~ = (W_phi, W_omega, dt U + W_omega_dot),   Q = diag(s_phi^2 I, s_omega^2 I,
//        ((dt j_max)^2 + s_omega_dot^2) I)
// j_max (`max_angular_jerk`, rad/s^3) is the largest angular jerk the estimate must follow
// ("sized from the maximum tolerable disturbance": a torque rate tau_dot on a body of inertia
// I gives j = tau_dot / I; a foot impact of ~40 N rising in ~10 ms at a 0.15 m lever on
// BRAVER's ~0.1 kg m^2 is ~6000 rad/s^3, a 2.5 N m disturbance over ~25 ms ~1000 rad/s^3;
// default 1000 rad/s^3). A larger j_max follows faster changes with more noise: with the
// default gyro noise the estimate's RMSE is ~2 rad/s^2 at 500 rad/s^3, ~4 at 2000 (tests).
// R = diag(sigma_phi^2 I, sigma_omega^2 I): the attitude and gyro noise.
//
// The measurements. omega = R omega_b (the gyro rotated into world). phi: eq. 13 needs
// phi_dot = omega with omega in world, which Euler angles do not satisfy; phi is the integrated
// world-frame attitude: phi_k = phi_{k-1} + log(R_k R_{k-1}'), the sum of the rotation vectors
// of the measured attitude increments (phi_dot = omega to third order in dt). Since only
// differences of phi matter and the filter is linear, the state's phi is kept relative to the
// latest measured attitude (re-based after every update), so it stays small however far the
// robot turns. The first sample initializes X = (0, omega, 0).
// F, H, Q and R act on each world axis alike (F = F1 (x) I, ..., the state ordered by component,
// then axis), and so does the prior: the filter runs as three 3-state filters on
// (phi_a, omega_a, omega_dot_a) that share one 3 x 3 covariance P1 and gain (the 9 x 9 P is
// P1 (x) I exactly). The covariance update uses the Joseph form. A non-finite IMU reading holds the outputs,
// freezes the filter and counts health.bad_samples; the next finite reading re-initializes phi's
// reference (omega and omega_dot are kept).
//
// Ports:
//   input   imu        ImuReading  angular rate (rad/s, IMU frame), R (IMU to world)
//   outputs omega_dot  Vector<3>   rad/s^2, world (feedthrough from imu)
//           omega      Vector<3>   rad/s, world, filtered (feedthrough from imu)
//           health     EstimatorHealth
// Parameters (AngularAccelerationKfConfig): period_s (s), max_angular_jerk (rad/s^3),
// attitude_noise sigma_phi (rad), gyro_noise sigma_omega (rad/s), process noises (>= 0).
#include <string>

#include <Eigen/Core>

#include "systems/estimators/estimator_health.h"
#include "systems/estimators/step_cache.h"
#include "systems/estimators/imu_reading.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

struct AngularAccelerationKfConfig {
  double period_s = 2e-3;            // dt, s
  double max_angular_jerk = 1000.0;  // j_max, rad/s^3 (see the class comment)
  double attitude_noise = 1e-3;      // sigma_phi, rad: the IMU attitude's noise (per sample)
  double gyro_noise = 0.01;          // sigma_omega, rad/s: the gyro's noise (per sample); the
                                     // paper's eq. 32 experiment: 1 rad/s
  double phi_process_noise = 1e-7;   // s_phi, rad per sample (model error of phi_dot = omega)
  double omega_process_noise = 1e-5; // s_omega, rad/s per sample
  double omega_dot_process_noise = 0.0;  // s_omega_dot, rad/s^2 per sample (besides dt j_max)
  double initial_omega_dot_stddev = 100.0;  // rad/s^2, prior of omega_dot at the first sample
};

class AngularAccelerationKf final : public System {
 public:
  using Vector9 = Eigen::Matrix<double, 9, 1>;
  using Matrix9 = Eigen::Matrix<double, 9, 9>;

  struct Memory {
    static constexpr const char* kTypeName = "AngularAccelerationKf::Memory";
    Vector9 x = Vector9::Zero();  // (phi relative to r_prev, omega, omega_dot), world
    Eigen::Matrix3d p = Eigen::Matrix3d::Identity();  // P1: covariance of each axis's (phi, omega, omega_dot)
    Eigen::Matrix3d r_prev = Eigen::Matrix3d::Identity();  // the last measured attitude
    bool started = false;  // x holds a filtered state (omega, omega_dot)
    bool have_attitude = false;  // r_prev is the previous sample's attitude
    EstimatorHealth health;
  };

  AngularAccelerationKf(std::string name, const AngularAccelerationKfConfig& config = {});
  std::string kind() const override { return "AngularAccelerationKf"; }

  InputPort<ImuReading> imu() const { return imu_; }
  OutputPort<Eigen::Vector3d> omega_dot() const { return omega_dot_; }
  OutputPort<Eigen::Vector3d> omega() const { return omega_; }
  OutputPort<EstimatorHealth> health() const { return health_; }
  const AngularAccelerationKfConfig& config() const { return config_; }
  // The matrices of eqs. 13-14 and the noise covariances (9-state; the filter runs per axis).
  const Matrix9& F() const { return f_; }
  const Eigen::Matrix<double, 6, 9>& H() const { return h_; }
  const Matrix9& Q() const { return q_; }
  const Eigen::Matrix<double, 6, 6>& R() const { return r_; }

  void Initialize(Context& ctx) const override;
  void Update(Context& ctx) const override;

 private:
  void Step(const Context& ctx, Memory* next) const;
  // This sample's Step result (computed once per sample, see StepCache).
  const Memory& Current(const Context& ctx) const;
  void CalcOmegaDot(const Context& ctx, Eigen::Vector3d* out) const;
  void CalcOmega(const Context& ctx, Eigen::Vector3d* out) const;
  void CalcHealth(const Context& ctx, EstimatorHealth* out) const;

  AngularAccelerationKfConfig config_;
  Matrix9 f_, q_;
  Eigen::Matrix<double, 6, 9> h_;
  Eigen::Matrix<double, 6, 6> r_;
  // Per axis: F1, H1, Q1, R1 and the prior P1 at the first sample.
  Eigen::Matrix3d f1_, q1_, p01_;
  Eigen::Matrix<double, 2, 3> h1_;
  Eigen::Matrix2d r1_;
  InputPort<ImuReading> imu_;
  OutputPort<Eigen::Vector3d> omega_dot_, omega_;
  OutputPort<EstimatorHealth> health_;
  StateIndex<Memory> memory_;
  StateIndex<StepCache<Memory>> cache_;
};

}  // namespace braver
