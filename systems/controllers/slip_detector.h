#pragma once
// SlipDetector: a stance foot sliding over the ground, seen from the controller's own state
// (kinematics: the true or the estimated state, whatever the controller reads), and the
// controller's answer to it, a latched "slippery ground" level s in [0, 1].
// A point foot's ground force points from the foot to the CoM, so a stance needs a friction of
// about |c_xy - p_xy| / (c_z - p_z): BRAVER starts with its CoM ~0.15 m beside each foot at
// 0.38 m height (0.39 at the first lift-off) and the first lateral swings ask up to 0.55; on a
// ground of friction 0.35-0.6 the stance foot slides in the first steps (measured on the true
// state at friction 0.5: 0.4-0.7 m/s at 0.32-0.38 s, the cone's edge |F_xy| / F_z = 0.50).
// Per leg i in single support (i in stance, the other leg in swing) and in its stance between
// stance progress `settle` and 1 - `settle` (clear of the touch-down impact and the lift-off),
// with the foot-centre velocity v_i = J_i v of the model (m/s, world):
//   slipping_i  <=>  |v_i,xy| > speed  and  |v_i,z| < vertical_speed     (sliding along the ground)
// and `persist_s` s of uninterrupted slipping within the first `arm_s` s of walking (from the gait's
// start; 0.4 s, one gait cycle: the first stance of each leg) latch the level,
// which then ramps up linearly over ramp_s and stays at 1:
//   s(t) = min(1, (t - t_latch) / ramp_s)       (0 before the latch; ramp_s 0, the default: a step)
// The consumer: the foot placement's lateral clamp max_width -> max_width + s (max_width_slip -
// max_width) (foot_placement.h), identical to the walk without the detector while s = 0. Armed
// during the first gait cycle only: the first lift-off (the CoM ~0.15 m beside the stance foot)
// and the first step's catch are where the walk asks most of the ground's friction, a low
// friction shows there; later slides are other events (a hard push's recovery step slides a foot
// on any ground, 1-2 m/s after 70 N; a 5 deg slope to the right on the Mahony attitude slides the
// left foot at 0.9 m/s at 0.74 s, and the narrowed steps then tipped that walk at 2.6 s, while it
// walks 20 s without them).
// Measured 2026-12-15 (`run walk`, the controller's own J_i v in single support): on friction
// 0.6-0.8 the first stance's foot moves at <= 0.043 m/s and the later ones' at <= 0.081 m/s (true,
// estimated, Mahony state, encoder noise 0.002 rad); friction 0.5 slides the first stance foot at
// 0.15-0.37 m/s from 0.33 s, friction 0.55 and 0.6 the second one (the first step's catch) at
// 0.18-0.6 m/s from 0.52 s. A foot that bounced off after a scuff (the -10 N lateral start) moves
// at 0.6-1.3 m/s but rises or falls at 0.05-0.8 m/s, and passes |v_z| < 0.05 for 3 samples at most.
// With speed 0.1 and settle 0.1, none of 20 10-s walks on the nominal ground latched (the nominal
// walk, cart, box, pushes of 70 and 75 N, +-1.1 m/s, a lateral walk, a turn, MuJoCo, ...: each log
// bit for bit the one with speed 0); speed 0.15 or settle 0.2 latched friction 0.55 too late (fell
// at 1.0 s). persist_s 0.02: a 10 N lateral load from t = 0 (0.3 m/s, uncompensated) slides a foot
// for ~18 ms on friction 0.8; with 0.01 that latched and the narrowed steps tipped the walk at
// 2.2 s; 0.025 lost friction 0.45 on the estimated state.
// speed 0: no detector (s stays 0).
//
// Ports: inputs model ModelView, gait GaitState; output level double (s, from the state).
#include <string>

#include "systems/controllers/controller_types.h"
#include "systems/controllers/robot_model_block.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

struct SlipDetectorConfig {
  double speed = 0.1;       // m/s, horizontal stance-foot speed that counts as slipping; 0: off
  double vertical_speed = 0.05;  // m/s, a sliding foot's |v_z| stays below this (it does not leave the ground)
  double settle = 0.1;      // fraction of the stance at each end that is not watched
  double persist_s = 0.02;  // s of uninterrupted slipping that latch the level
  double arm_s = 0.4;       // s, the detector watches the first this of the walk (from the gait's start)
  double ramp_s = 0.0;      // s, the level's rise from 0 to 1 once latched (0: a step)
};

class SlipDetector final : public System {
 public:
  SlipDetector(std::string name, const SlipDetectorConfig& config, double period_s);
  std::string kind() const override { return "SlipDetector"; }
  InputPort<ModelView> model() const { return model_; }
  InputPort<GaitState> gait() const { return gait_; }
  OutputPort<double> level() const { return level_; }
  void Update(Context& ctx) const override;

 private:
  struct Memory {
    double t = 0.0;          // s since the first sample
    double walking_s = 0.0;  // s of walking (the gait started)
    double slip_s = 0.0;     // s the current slip has lasted
    double latched_at = -1;  // s, the latch time (< 0: not latched)
    double level = 0.0;
  };
  void CalcLevel(const Context& ctx, double* out) const { *out = ctx.state(memory_).level; }

  SlipDetectorConfig config_;
  double period_;
  InputPort<ModelView> model_;
  InputPort<GaitState> gait_;
  OutputPort<double> level_;
  StateIndex<Memory> memory_;
};

}  // namespace braver
