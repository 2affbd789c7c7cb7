#pragma once
// FootPlacement: where each swing foot touches down (the paper's "foot point correction"), a
// Raibert-style velocity feedback with a capture-point gain, in the ground plane:
//   c_td  = c + c_dot t_rem                     (CoM predicted at touch-down, t_rem = swing time left)
//   p_td  = c_td + c_dot T_st / 2 + k_v (c_dot - v_d) + k_i e_i + R_yaw [0, +-w, 0]'
//   e_i   = integral of (c_dot - v_d) dt, clamped to |e_i| <= max_integral (removes the steady
//           speed error that swing-tracking lag and model errors leave)
// with T_st the stance duration, v_d the commanded velocity (world), w the lateral offset of
// the feet from the CoM (left +, right -) and R_yaw the torso's heading. For the linear
// inverted pendulum of height z0 the capture point is xi = c + c_dot / omega0 (omega0 =
// sqrt(g / z0)); stepping at c_td + c_dot (T_st / 2 + k_v) puts the foot at the capture point
// when T_st / 2 + k_v = 1 / omega0, so k_v ~ 1/omega0 - T_st/2 (about 0.09 s here) gives
// deadbeat velocity correction; smaller k_v is gentler. The step is clamped to
// |x - c_td,x| <= max_step (forward/back, heading frame) and the lateral offset to
// [min_width, max_width] outward of the CoM so that the feet never cross. The target is frozen
// after `freeze_after` of the swing. Touch-down height: the foot sphere centre at
// foot_radius + touchdown_z.
//
// Ports: inputs model ModelView, gait GaitState, command Vector<3> (v_d: vx, vy in world, m/s;
//        third entry unused), output targets FootTargets (liftoff and touchdown per leg, world).
// State: the lift-off position of each leg and the last targets.
#include <string>

#include "systems/controllers/controller_types.h"
#include "systems/controllers/robot_model_block.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

struct FootPlacementConfig {
  double k_v = 0.12;            // s, velocity-error gain
  double k_i = 0.15;            // (unitless), gain on the integrated velocity error e_i (m)
  double max_integral = 0.4;    // m, clamp of the integrated velocity error
  double lateral_offset = 0.12; // w, m, nominal lateral distance of a foot from the CoM
  double min_width = 0.05;      // m, closest a foot may land to the CoM laterally (no crossing)
  double max_width = 0.30;      // m
  double max_step = 0.20;       // m, largest forward/backward distance from the predicted CoM
  double freeze_after = 0.85;   // fraction of the swing after which the target is held
  double foot_radius = 0.022;   // m, foot sphere radius (the sphere centre is the foot point)
  double touchdown_z = -0.002;  // m, target height of the sphere's bottom (slightly into the ground)
};

class FootPlacement final : public System {
 public:
  FootPlacement(std::string name, const FootPlacementConfig& config, double period_s);
  std::string kind() const override { return "FootPlacement"; }
  InputPort<ModelView> model() const { return model_; }
  InputPort<GaitState> gait() const { return gait_; }
  InputPort<Eigen::Vector3d> command() const { return command_; }
  OutputPort<FootTargets> targets() const { return targets_; }
  void Update(Context& ctx) const override;

 private:
  struct Memory {
    FootTargets targets;
    bool was_stance[kNumLegs] = {true, true};
    bool initialized = false;
    Eigen::Vector2d integral = Eigen::Vector2d::Zero();  // m, integral of (c_dot - v_d)
  };
  void CalcTargets(const Context& ctx, FootTargets* out) const;

  FootPlacementConfig config_;
  double period_;
  InputPort<ModelView> model_;
  InputPort<GaitState> gait_;
  InputPort<Eigen::Vector3d> command_;
  OutputPort<FootTargets> targets_;
  StateIndex<Memory> memory_;
};

}  // namespace braver
