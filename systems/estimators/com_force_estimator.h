#pragma once
// ComForceEstimator: the external force at the CoM from the measured acceleration, the paper's
// eqs. 8 and 10:
//   f_ext_hat = LPF( M (c_ddot - a_G) - sum_i F_r,i )        (eq. 10; LPF = eq. 4, cut-off f_c)
// with M the total mass, a_G = (0, 0, -g) and F_r,i the ground reaction estimates (eq. 7).
//
// The CoM acceleration c_ddot. The IMU measures the specific force f at the torso origin, so
//   a_o = R f + g_world                                  (torso-origin acceleration, world)
// The paper takes c_ddot = a_o (`leg_motion_correction` = false). But the CoM is not at the
// torso origin (on BRAVER ~3 cm ahead of it at the nominal stance) and the legs are half the
// mass: a torque that spins the torso, or a swinging leg, changes a_o without any external
// force (in the tests, in flight: 6.7 N RMS of error under the paper's 2.5 N m roll torque,
// 17.5 N with the legs swinging at 2.5 Hz; 0.03 N and 0.2 N with the correction). With `leg_motion_correction` = true (the default) the block adds the
// acceleration of the CoM relative to the torso origin, r = c - p_o = R r_b(theta):
//   c_ddot = a_o + omega_dot x r + omega x (omega x r) + 2 omega x (R r_b_dot) + R r_b_ddot
// where r_b = R' r is the CoM in the torso frame (a function of the joint angles only),
// r_b_dot = R' (c_dot - v_o - omega_m x r) is exact from the model (it does not depend on the
// base velocity, and the model's own omega cancels), r_b_ddot is its backward difference over
// one sample (0 at the first sample), and omega, omega_dot are the Kalman filter's world-frame
// estimates (AngularAccelerationKf), so that no gyro signal is differentiated here.
// Then M (c_ddot - a_G) = M (R f + correction): gravity cancels and is not needed.
//
// The filter starts at its first input (y_{-1} = x_0, no start-up transient). A non-finite
// input holds the output, freezes the filter and counts health.bad_samples; the difference of
// r_b_dot restarts at the next finite sample.
//
// Ports:
//   inputs  imu        ImuReading  f (m/s^2, IMU frame), R (IMU to world)
//           forces     Vector<6>   [F_left; F_right], N, world, ground on foot (eq. 7)
//           model      ModelView   total mass, CoM position and velocity, torso pose
//           omega      Vector<3>   rad/s, world (only with leg_motion_correction)
//           omega_dot  Vector<3>   rad/s^2, world (only with leg_motion_correction)
//   outputs f_ext      Vector<3>   N, world, external force at the CoM (feedthrough from all inputs)
//           c_ddot     Vector<3>   m/s^2, world, the CoM acceleration used (feedthrough from all)
//           health     EstimatorHealth
// Parameters (ComForceEstimatorConfig): cutoff_hz (Hz, > 0), period_s (s, > 0),
// leg_motion_correction, gravity (m/s^2, > 0).
#include <string>

#include <Eigen/Core>

#include "systems/common/model_view.h"
#include "systems/estimators/estimator_health.h"
#include "systems/estimators/step_cache.h"
#include "systems/estimators/imu_reading.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

struct ComForceEstimatorConfig {
  double cutoff_hz = 500.0;           // f_c of eq. 10's filter, Hz (the paper's 500 Hz)
  double period_s = 2e-3;             // dt, s
  bool leg_motion_correction = true;  // false: the paper's c_ddot = IMU acceleration
  double gravity = 9.81;              // m/s^2 (g_world = (0, 0, -g) = a_G)
};

class ComForceEstimator final : public System {
 public:
  using Vector6 = Eigen::Matrix<double, 6, 1>;

  struct Memory {
    static constexpr const char* kTypeName = "ComForceEstimator::Memory";
    Eigen::Vector3d y = Eigen::Vector3d::Zero();         // filter state = last f_ext, N
    Eigen::Vector3d c_ddot = Eigen::Vector3d::Zero();    // last c_ddot, m/s^2
    Eigen::Vector3d rb_dot_prev = Eigen::Vector3d::Zero();  // r_b_dot at the previous sample, m/s
    bool filter_started = false;
    bool have_prev = false;  // rb_dot_prev is from the previous sample
    EstimatorHealth health;
  };

  ComForceEstimator(std::string name, const ComForceEstimatorConfig& config = {});
  std::string kind() const override { return "ComForceEstimator"; }

  InputPort<ImuReading> imu() const { return imu_; }
  InputPort<Vector6> forces() const { return forces_; }
  InputPort<ModelView> model() const { return model_; }
  // Only with leg_motion_correction (throws std::logic_error otherwise).
  InputPort<Eigen::Vector3d> omega() const;
  InputPort<Eigen::Vector3d> omega_dot() const;
  OutputPort<Eigen::Vector3d> f_ext() const { return f_ext_; }
  OutputPort<Eigen::Vector3d> c_ddot() const { return c_ddot_; }
  OutputPort<EstimatorHealth> health() const { return health_; }
  const ComForceEstimatorConfig& config() const { return config_; }

  void Initialize(Context& ctx) const override;
  void Update(Context& ctx) const override;

 private:
  void Step(const Context& ctx, Memory* next) const;
  // This sample's Step result (computed once per sample, see StepCache).
  const Memory& Current(const Context& ctx) const;
  void CalcFext(const Context& ctx, Eigen::Vector3d* out) const;
  void CalcCddot(const Context& ctx, Eigen::Vector3d* out) const;
  void CalcHealth(const Context& ctx, EstimatorHealth* out) const;

  ComForceEstimatorConfig config_;
  double gamma_ = 0.0;
  InputPort<ImuReading> imu_;
  InputPort<Vector6> forces_;
  InputPort<ModelView> model_;
  InputPort<Eigen::Vector3d> omega_, omega_dot_;
  OutputPort<Eigen::Vector3d> f_ext_, c_ddot_;
  OutputPort<EstimatorHealth> health_;
  StateIndex<Memory> memory_;
  StateIndex<StepCache<Memory>> cache_;
};

}  // namespace braver
