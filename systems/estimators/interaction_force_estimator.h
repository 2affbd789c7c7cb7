#pragma once
// InteractionForceEstimator: the ground reaction force on each stance foot from joint torques
// and the robot's motion only (no foot sensors), the paper's eqs. 2-7: the discrete
// generalized-momentum observer of Bledt et al. (ICRA 2018) on the joint rows, then a 3 x 3
// solve per stance leg.
//
// Eq. 6, per sample k (dt = period, gamma = exp(-2 pi f_c dt), beta = (1 - gamma) / (gamma dt)):
//   rho_k   = S_theta M_k v_k                       joint rows of the generalized momentum (eq. 5)
//   u_k     = beta rho_k + tau_{k-1} + (C' v - g)_k
//   y_k     = gamma y_{k-1} + (1 - gamma) u_k       eq. 4's low-pass filter
//   tau_d_k = beta rho_k - y_k                      the estimate of S_theta J_st' F_r (eq. 3)
// which is the same as tau_d_k = LPF((rho_k - rho_{k-1}) / dt - tau_{k-1} - (C' v - g)_k).
//   C' v - g: rho_dot = M_dot v + M v_dot = S' tau + J' F + (M_dot v - h) with h = C v + g, so
//     C' v - g = M_dot v - h exactly (for any factorization of h). Over the sample interval
//     [t_{k-1}, t_k] it is taken as the trapezoid (M_k - M_{k-1}) (v_k + v_{k-1}) / (2 dt)
//     - (h_k + h_{k-1}) / 2 (joint rows only), so that the observer's input is the mean
//     generalized force over the interval, second-order accurate:
//     tau_d = LPF(S_theta [(M_k + M_{k-1}) / 2 (v_k - v_{k-1}) / dt + (h_k + h_{k-1}) / 2] - tau_{k-1}).
//   tau_{k-1}: the torque applied over [t_{k-1}, t_k] is the one commanded at the previous
//     sample (the plant holds it), so the block keeps the `tau` input of the previous sample;
//     `tau` has no direct feedthrough and a controller fed by this block does not make an
//     algebraic loop.
// Eq. 7 per stance leg i: F_i = (S_leg,i J_i')^-1 S_leg,i tau_d with J_i the Jacobian of the
//   contact point of foot i, the lowest point of its sphere (`at_contact_point`; or of the
//   sphere's centre), columns of leg i's joints. A stance leg whose 3 x 3 matrix has a condition
//   number above `max_condition` (a straight knee) is near singular: its force is held at its
//   last value and health.singular gets bit i.
// Which legs carry force (`contact`, ContactPolicy):
//   kPlanned          the gait's stance flags; planned swing legs get zero force (the paper's
//                     "per supporting leg")
//   kPlannedOrLoaded  (default) also a planned swing leg whose estimate pushes up with more than
//                     `contact_threshold` (Bledt et al.'s fusion of the plan with the force
//                     estimate): a foot that touches down early or lifts off late keeps its
//                     force. With kPlanned, walking on the plant, that missing support shows up
//                     in eq. 10 as a ~10 N upward bias of f_ext.
//   kAllLegs          every leg's estimate (~0 for a foot in the air when the model is right:
//                     0.01 N RMS in flight in the tests)
//
// First sample, and the first finite sample after a non-finite one: there is no previous sample
// to difference, so the filter starts from the held estimate (y = beta rho - tau_d_held; the
// paper's rho(0) = 0 start is the case of a robot at rest) and the held forces are output with
// health.valid = false. A non-finite input (NaN / Inf anywhere in the model quantities read or
// in tau) holds the forces, freezes the filter and counts health.bad_samples.
//
// Ports:
//   inputs  model   ModelView     the robot model at this sample's state (M, h, v, foot Jacobians)
//           tau     Vector<6>     joint torques commanded at this sample (N m, q order); no feedthrough
//           gait    GaitState     planned stance per leg
//   outputs forces  Vector<6>     [F_left; F_right], N, world, force of the ground on the foot
//                                 (feedthrough from model, gait)
//           tau_d   Vector<6>     the joint-space estimate tau_d of eq. 6, N m (feedthrough from model)
//           contact Vector<2>     1 for a leg treated as in contact at this sample, else 0
//           health  EstimatorHealth  valid, bad_samples, singular legs (feedthrough from model, gait)
// Parameters (InteractionForceEstimatorConfig): cutoff_hz f_c (Hz, > 0; the paper's proposed
// estimator uses 500 Hz), period_s dt (s, > 0), max_condition (> 1), contact (ContactPolicy),
// contact_threshold (N, >= 0), at_contact_point (default true).
#include <string>

#include <Eigen/Core>

#include "systems/common/gait_state.h"
#include "systems/common/robot_dimensions.h"
#include "systems/common/model_view.h"
#include "systems/estimators/estimator_health.h"
#include "systems/estimators/step_cache.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

// Which legs' force estimates are used (see the class comment).
enum class ContactPolicy { kPlanned, kPlannedOrLoaded, kAllLegs };

struct InteractionForceEstimatorConfig {
  double cutoff_hz = 500.0;     // f_c of eq. 4, Hz (paper, Sec. IV-B: 500 Hz)
  double period_s = 2e-3;       // dt, s (500 Hz)
  double max_condition = 50.0;  // cond(S_leg J') above which a leg counts as singular (BRAVER's
                                // legs: 3.6 at the nominal stance, ~5 / knee angle when bent
                                // less: 10 at the knee limit 0.5 rad, 50 at ~0.1 rad)
  ContactPolicy contact = ContactPolicy::kPlannedOrLoaded;
  bool at_contact_point = true;  // J_i of the sphere's lowest point (where the plant's ground
                                 // force acts), not of its centre (see LegJacobianTranspose)
  double contact_threshold = 15.0;  // N: upward force that marks a planned swing leg as in
                                    // contact (~18 % of BRAVER's weight; assumed)
};

class InteractionForceEstimator final : public System {
 public:
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  using Vector12 = Eigen::Matrix<double, 12, 1>;
  using Matrix6x12 = Eigen::Matrix<double, 6, 12>;

  // The observer's memory (discrete state "memory").
  struct Memory {
    static constexpr const char* kTypeName = "InteractionForceEstimator::Memory";
    Matrix6x12 mj_prev = Matrix6x12::Zero();  // S_theta M_{k-1}
    Vector12 v_prev = Vector12::Zero();       // v_{k-1}
    Vector6 hj_prev = Vector6::Zero();        // S_theta h_{k-1}
    Vector6 tau_prev = Vector6::Zero();       // tau_{k-1}, N m
    Vector6 y = Vector6::Zero();              // the low-pass filter's state
    Vector6 tau_d = Vector6::Zero();          // the last estimate of eq. 6, N m
    Vector6 forces = Vector6::Zero();         // the last output, N
    Eigen::Vector2d contact = Eigen::Vector2d::Zero();  // legs treated as in contact
    bool started = false;                     // a previous finite sample exists
    EstimatorHealth health;
  };

  InteractionForceEstimator(std::string name, const InteractionForceEstimatorConfig& config = {});
  std::string kind() const override { return "InteractionForceEstimator"; }

  InputPort<ModelView> model() const { return model_; }
  InputPort<Vector6> tau() const { return tau_; }
  InputPort<GaitState> gait() const { return gait_; }
  OutputPort<Vector6> forces() const { return forces_; }
  OutputPort<Vector6> tau_d() const { return tau_d_out_; }
  OutputPort<Eigen::Vector2d> contact() const { return contact_; }
  OutputPort<EstimatorHealth> health() const { return health_; }
  const InteractionForceEstimatorConfig& config() const { return config_; }
  double gamma() const { return gamma_; }

  void Initialize(Context& ctx) const override;
  void Update(Context& ctx) const override;

 private:
  // The memory after this sample, from the memory before it and this sample's inputs.
  void Step(const Context& ctx, Memory* next) const;
  // This sample's Step result (computed once per sample, see StepCache).
  const Memory& Current(const Context& ctx) const;
  void CalcForces(const Context& ctx, Vector6* out) const;
  void CalcTauD(const Context& ctx, Vector6* out) const;
  void CalcContact(const Context& ctx, Eigen::Vector2d* out) const;
  void CalcHealth(const Context& ctx, EstimatorHealth* out) const;

  InteractionForceEstimatorConfig config_;
  double gamma_ = 0.0, beta_ = 0.0;
  InputPort<ModelView> model_;
  InputPort<Vector6> tau_;
  InputPort<GaitState> gait_;
  OutputPort<Vector6> forces_, tau_d_out_;
  OutputPort<Eigen::Vector2d> contact_;
  OutputPort<EstimatorHealth> health_;
  StateIndex<Memory> memory_;
  StateIndex<StepCache<Memory>> cache_;
};

}  // namespace braver
