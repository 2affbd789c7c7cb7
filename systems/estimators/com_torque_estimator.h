#pragma once
// ComTorqueEstimator: the external torque about the CoM, the paper's eqs. 9 and 17:
//   tau_ext_hat = LPF( d/dt(I omega) - sum_i (p_i - c) x F_r,i )     (eq. 17; LPF = eq. 4)
// with I the centroidal inertia (world), omega, omega_dot the Kalman filter's world-frame
// estimates (AngularAccelerationKf), c the CoM, p_i the contact point of stance foot i and F_r,i
// the ground reaction estimates (eq. 7).
//
// d/dt(I omega). With `leg_motion_correction` = false it is the paper's rigid-body rate
//   I omega_dot + omega x (I omega).
// BRAVER's legs are half its mass, and a swinging leg carries angular momentum that the rigid
// body misses. With `leg_motion_correction` = true (default) the rate of the whole robot's
// centroidal angular momentum L = I omega + L_rel is used:
//   dL/dt = I_k omega_dot + (I_k - I_{k-1}) / dt omega + (L_rel,k - L_rel,k-1) / dt
// where L_rel = L - I omega_m (from the model: L its centroidal momentum, omega_m its torso
// angular velocity) depends on the joint rates only, so no gyro signal is differentiated; the
// middle term is omega x (I omega) for a rigid robot plus the change of I with the joint
// angles. At the first sample (no previous sample) the rigid-body rate is used.
// p_i: the foot sphere centre minus its radius along world z (the contact point on flat
// ground; the radii are read from the model's URDF).
//
// The filter starts at its first input. A non-finite input holds the output, freezes the
// filter and counts health.bad_samples; the differences restart at the next finite sample.
//
// Ports:
//   inputs  model      ModelView   centroidal inertia and momentum, CoM, foot positions
//           forces     Vector<6>   [F_left; F_right], N, world, ground on foot
//           omega      Vector<3>   rad/s, world (the Kalman filter's)
//           omega_dot  Vector<3>   rad/s^2, world (the Kalman filter's)
//   outputs tau_ext    Vector<3>   N m, world, external torque about the CoM (feedthrough from all)
//           health     EstimatorHealth
// Parameters (ComTorqueEstimatorConfig): cutoff_hz (Hz, > 0), period_s (s, > 0),
// leg_motion_correction.
#include <string>

#include <Eigen/Core>

#include "systems/common/model_view.h"
#include "systems/estimators/estimator_health.h"
#include "systems/estimators/step_cache.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

struct ComTorqueEstimatorConfig {
  double cutoff_hz = 500.0;           // f_c of eq. 17's filter, Hz
  double period_s = 2e-3;             // dt, s
  bool leg_motion_correction = true;  // false: the paper's rigid-body d/dt(I omega)
};

class ComTorqueEstimator final : public System {
 public:
  using Vector6 = Eigen::Matrix<double, 6, 1>;

  struct Memory {
    static constexpr const char* kTypeName = "ComTorqueEstimator::Memory";
    Eigen::Vector3d y = Eigen::Vector3d::Zero();  // filter state = last tau_ext, N m
    Eigen::Matrix3d inertia_prev = Eigen::Matrix3d::Zero();  // I_{k-1}, kg m^2
    Eigen::Vector3d l_rel_prev = Eigen::Vector3d::Zero();    // L_rel,k-1, N m s
    bool filter_started = false;
    bool have_prev = false;
    EstimatorHealth health;
  };

  ComTorqueEstimator(std::string name, const ComTorqueEstimatorConfig& config = {});
  std::string kind() const override { return "ComTorqueEstimator"; }

  InputPort<ModelView> model() const { return model_; }
  InputPort<Vector6> forces() const { return forces_; }
  InputPort<Eigen::Vector3d> omega() const { return omega_; }
  InputPort<Eigen::Vector3d> omega_dot() const { return omega_dot_; }
  OutputPort<Eigen::Vector3d> tau_ext() const { return tau_ext_; }
  OutputPort<EstimatorHealth> health() const { return health_; }
  const ComTorqueEstimatorConfig& config() const { return config_; }

  void Initialize(Context& ctx) const override;
  void Update(Context& ctx) const override;

 private:
  void Step(const Context& ctx, Memory* next) const;
  // This sample's Step result (computed once per sample, see StepCache).
  const Memory& Current(const Context& ctx) const;
  void CalcTauExt(const Context& ctx, Eigen::Vector3d* out) const;
  void CalcHealth(const Context& ctx, EstimatorHealth* out) const;

  ComTorqueEstimatorConfig config_;
  double gamma_ = 0.0;
  InputPort<ModelView> model_;
  InputPort<Vector6> forces_;
  InputPort<Eigen::Vector3d> omega_, omega_dot_;
  OutputPort<Eigen::Vector3d> tau_ext_;
  OutputPort<EstimatorHealth> health_;
  StateIndex<Memory> memory_;
  StateIndex<StepCache<Memory>> cache_;
};

}  // namespace braver
