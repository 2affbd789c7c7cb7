#pragma once
// TrunkPlanner: the paper's trunk planner (Sec. III-A, eqs. 19-23) with disturbance
// compensation, and the trunk references of Fig. 2.
//
// References (BodyReference): c^d = (c_x, c_y, z0 + rise(c_x, c_y)) (z0 = com_height, or the CoM
// height at the first sample when com_height <= 0; rise: how far the ground the stance feet
// measure, input `ground` (GroundEstimator), is above the initial stance at the CoM, 0 when
// unconnected: on a slope the CoM keeps its height above the ground) (the horizontal CoM is
// steered by the foot placement, not by the stance forces of a point-foot biped), c_dot^d = (v_d,x, v_d,y, 0),
// R^d = Rz(yaw^d) level, omega^d = 0; yaw^d integrates the commanded yaw rate from the initial
// heading.
// Desired CoM wrench, eq. 21 (world, torque about the CoM):
//   W^d = [ m (Kp_c dc + Kd_c dc_dot) + m g ;  I_c (Kp_R e_R + Kd_R (omega^d - omega)) ] - W_ext
//   dc = c^d - c, e_R = vee(log(R^d R')) (world), I_c the centroidal inertia, W_ext = [f_ext;
//   tau_ext] the estimated disturbance (input port, zero when compensation is off).
// Force distribution QP, eq. 22, over the stance feet's forces F (3 per stance foot, world):
//   min_F 1/2 ||A F - W^d||^2_Q1 + 1/2 ||F||^2_Q2,   A = [I ... I ; [p_i - c]x ...]  (eq. 19)
//   s.t.  -mu Fz <= Fx <= mu Fz,  -mu Fz <= Fy <= mu Fz,  Fz_min <= Fz <= Fz_max(t)
// with Fz_max ramped up over the first `ramp` of a stance and down over its last (no force
// jumps at touch-down and lift-off); swing feet carry no force. Output F* and
// W*_com,d = A F* (eq. 23). A failed solve keeps the last good plan and is counted.
//
// The start's sway (start_sway.h; beyond the paper): while standing, over the last sway_s
// before the first lift-off, c_dot^d gets the profile's lateral velocity u y_dot and the
// reference a lateral acceleration c_ddot^d = u StartSway::Command(...) (BodyReference::com_acc),
// u the heading-frame lateral unit towards the first stance foot; W^d gets m c_ddot^d. The sway
// runs only when it can run whole: a start that a sensed load moved earlier (gait_scheduler.h)
// has none, and one moved during the sway ends it. A sensed lateral load f towards the first
// stance foot (GaitState::lateral_load, the disturbance estimate whether compensated or not) moves
// the stance's pendulum equilibrium by f z0 / (m g) towards that foot, as the sway does, so the
// profile is scaled by k = clamp(1 - f z0 / (m g shift), 0, 1) (10 N: none; a load away from
// that foot: k = 1). Measured: +10 N to the left from t = 0 (the left foot the first stance)
// with the full sway fell at 1.07-1.08 s at 0.3 m/s.
//
// Ports: inputs model ModelView, gait GaitState, command Vector<3> (vx, vy m/s world; yaw rate
// rad/s), external_wrench Vector<6> (W_ext, N and N m, default 0), ground GroundPlane (default
// flat: no rise); outputs plan ContactPlan,
// body BodyReference.
#include <memory>
#include <string>

#include "solvers/dense_qp_solver.h"
#include "systems/controllers/controller_types.h"
#include "systems/controllers/ground_plane.h"
#include "systems/controllers/robot_model_block.h"
#include "systems/controllers/start_sway.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

struct TrunkPlannerConfig {
  double com_height = -1.0;                               // z0, m; <= 0: the initial CoM height
  Eigen::Vector3d kp_com{0.0, 0.0, 300.0};                // 1/s^2
  Eigen::Vector3d kd_com{4.0, 4.0, 30.0};                 // 1/s
  Eigen::Vector3d kp_rot{250.0, 250.0, 60.0};             // 1/s^2 (roll, pitch, yaw)
  Eigen::Vector3d kd_rot{25.0, 25.0, 12.0};               // 1/s
  // Wrench weights [fx fy fz tx ty tz]: the linear force first (a point-foot biped keeps its torso
  // level through the whole-body planner's internal motion, not through the CoM torque).
  Vector6d q1 = (Vector6d() << 5.0, 5.0, 50.0, 0.5, 0.5, 0.1).finished();
  double q2 = 1e-4;                                        // force regularization weight
  double mu = 0.6;                                         // friction used by the plan (< ground 0.8)
  double fz_min = 2.0;                                     // N
  double fz_max = 250.0;                                   // N
  double ramp = 0.1;                                       // fraction of stance for the Fz_max ramps
  StartSwayConfig sway;                                    // the start's lateral weight shift (start_sway.h)
};

class TrunkPlanner final : public System {
 public:
  TrunkPlanner(std::string name, const TrunkPlannerConfig& config, double period_s);
  std::string kind() const override { return "TrunkPlanner"; }
  InputPort<ModelView> model() const { return model_; }
  InputPort<GaitState> gait() const { return gait_; }
  InputPort<Eigen::Vector3d> command() const { return command_; }
  InputPort<Vector6d> external_wrench() const { return w_ext_; }
  InputPort<GroundPlane> ground() const { return ground_; }
  OutputPort<ContactPlan> plan() const { return plan_; }
  OutputPort<BodyReference> body() const { return body_; }
  void Initialize(Context& ctx) const override;
  void Update(Context& ctx) const override;

 private:
  struct Memory {
    double yaw_d = 0.0;
    bool yaw_set = false;  // the heading and (com_height <= 0) the CoM height are latched at the first update
    double z0 = 0.0;
    ContactPlan last;
    int sway = 0;                                        // 0 not begun, 1 running, 2 over (or none)
    Eigen::Vector2d sway_c0 = Eigen::Vector2d::Zero();   // m, world: the CoM where the sway began
    Eigen::Vector2d sway_u = Eigen::Vector2d::Zero();    // lateral unit towards the first stance foot
    double sway_r = 0.0;                                 // s, start_in at the last update
  };
  bool SwayRunning(const Memory& mem, const GaitState& g) const;
  double SwayScale(const GaitState& g, const Memory& mem, double mass) const;
  struct Work {
    QpProblem problem[4];  // by stance mask: 1 left, 2 right, 3 both
    DenseQpSolver solver[4];
    Eigen::VectorXd x[4];
  };
  void CalcBody(const Context& ctx, BodyReference* out) const;
  void CalcPlan(const Context& ctx, ContactPlan* out) const;

  TrunkPlannerConfig config_;
  StartSway sway_;
  double period_;
  InputPort<ModelView> model_;
  InputPort<GaitState> gait_;
  InputPort<Eigen::Vector3d> command_;
  InputPort<Vector6d> w_ext_;
  InputPort<GroundPlane> ground_;
  OutputPort<ContactPlan> plan_;
  OutputPort<BodyReference> body_;
  StateIndex<Memory> memory_;
  StateIndex<Work> work_;
};

// vee(log(Ra Rb')): the rotation vector (world) that takes Rb to Ra.
Eigen::Vector3d RotationError(const Eigen::Matrix3d& Ra, const Eigen::Matrix3d& Rb);
// Fz_max(t) of a foot at `progress` through its stance (ramps of `ramp` at both ends).
double RampedFzMax(double progress, double ramp, double fz_min, double fz_max);

}  // namespace braver
