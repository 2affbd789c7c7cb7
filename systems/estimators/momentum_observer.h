#pragma once
// MomentumObserver: the generalized-momentum (GM) disturbance observer at the CoM, the baseline
// the paper compares against (Sec. I, IV-B, IV-C; Focchi et al. / Engelsberger et al.): the
// centroidal momentum balance with a first-order observer, no acceleration measured.
//   linear:  r_k = K (P_k - P_0 - sum_{j=1..k} (sum_i F_i,j + m g + r_{j-1}) dt),  P = m c_dot
//   angular: s_k = K (L_k - L_0 - sum_{j=1..k} (sum_i (p_i - c) x F_i,j + s_{j-1}) dt)
// with m g = (0, 0, -m g), L the centroidal angular momentum, F_i the ground reaction
// estimates (eq. 7), p_i the contact points (foot centre minus its radius along z).
// Since P_k - P_{k-1} = (sum F + m g + f_ext) dt, r_k = r_{k-1} + K dt (f_ext - r_{k-1}): a
// first-order low pass of f_ext with gain K = 2 pi f_c. The integral runs inside the feedback
// loop, so its rounding does not accumulate.
//
// Discrete gain: with `exact_discrete_pole` (default) K is replaced by
// K_d = (1 - exp(-K dt)) / dt, so that r_k = gamma r_{k-1} + (1 - gamma) f_ext with
// gamma = exp(-K dt), the same pole as eq. 4's filter: the step response is exactly
// 1 - exp(-K t_k) at the samples (63 % at t = 1 / K), and cut-offs up to and beyond the sample
// rate are stable (K dt = 2.5 at the paper's 200 Hz and 500 Hz sampling; the literal K
// diverges for K dt > 2, which the literal option rejects).
//
// The first sample sets P_0, L_0 (r = 0). A non-finite input holds the outputs and counts
// health.bad_samples; at the next finite sample the integrals restart from the held estimate.
//
// Ports:
//   inputs  model    ModelView   total mass, CoM, centroidal momentum, foot positions
//           forces   Vector<6>   [F_left; F_right], N, world, ground on foot
//   outputs f_ext    Vector<3>   N, world, external force at the CoM (feedthrough from all)
//           tau_ext  Vector<3>   N m, world, external torque about the CoM (feedthrough from all)
//           health   EstimatorHealth
// Parameters (MomentumObserverConfig): cutoff_hz (Hz, > 0), angular_cutoff_hz (Hz; <= 0: the
// same), period_s (s, > 0), gravity (m/s^2), exact_discrete_pole.
#include <string>

#include <Eigen/Core>

#include "systems/common/model_view.h"
#include "systems/estimators/estimator_health.h"
#include "systems/estimators/step_cache.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

struct MomentumObserverConfig {
  double cutoff_hz = 10.0;          // f_c, Hz: K = 2 pi f_c (the paper compares 0.1 .. 200 Hz)
  double angular_cutoff_hz = 0.0;   // Hz for the angular part; <= 0: cutoff_hz
  double period_s = 2e-3;           // dt, s
  double gravity = 9.81;            // m/s^2
  bool exact_discrete_pole = true;  // K_d = (1 - exp(-K dt)) / dt instead of K
};

class MomentumObserver final : public System {
 public:
  using Vector6 = Eigen::Matrix<double, 6, 1>;

  struct Memory {
    static constexpr const char* kTypeName = "MomentumObserver::Memory";
    // D = P_0 + sum_j (...) dt, so that r = K (P - D); likewise for the angular part.
    Eigen::Vector3d d_lin = Eigen::Vector3d::Zero(), d_ang = Eigen::Vector3d::Zero();
    Eigen::Vector3d r_lin = Eigen::Vector3d::Zero(), r_ang = Eigen::Vector3d::Zero();
    bool started = false;
    EstimatorHealth health;
  };

  MomentumObserver(std::string name, const MomentumObserverConfig& config = {});
  std::string kind() const override { return "MomentumObserver"; }

  InputPort<ModelView> model() const { return model_; }
  InputPort<Vector6> forces() const { return forces_; }
  OutputPort<Eigen::Vector3d> f_ext() const { return f_ext_; }
  OutputPort<Eigen::Vector3d> tau_ext() const { return tau_ext_; }
  OutputPort<EstimatorHealth> health() const { return health_; }
  const MomentumObserverConfig& config() const { return config_; }
  // The gains used, 1/s: K_d (or K) for the linear and the angular part.
  double linear_gain() const { return k_lin_; }
  double angular_gain() const { return k_ang_; }

  void Initialize(Context& ctx) const override;
  void Update(Context& ctx) const override;

 private:
  void Step(const Context& ctx, Memory* next) const;
  // This sample's Step result (computed once per sample, see StepCache).
  const Memory& Current(const Context& ctx) const;
  void CalcFext(const Context& ctx, Eigen::Vector3d* out) const;
  void CalcTauExt(const Context& ctx, Eigen::Vector3d* out) const;
  void CalcHealth(const Context& ctx, EstimatorHealth* out) const;

  MomentumObserverConfig config_;
  double k_lin_ = 0.0, k_ang_ = 0.0;
  InputPort<ModelView> model_;
  InputPort<Vector6> forces_;
  OutputPort<Eigen::Vector3d> f_ext_, tau_ext_;
  OutputPort<EstimatorHealth> health_;
  StateIndex<Memory> memory_;
  StateIndex<StepCache<Memory>> cache_;
};

}  // namespace braver
