#pragma once
// GaitScheduler: the periodic walking gait of the paper (Sec. IV: stepping frequency 2.5 Hz,
// duty cycle 0.55). Each leg runs the gait cycle T (0.4 s); leg i's phase is
//   phi_i(t) = frac((t - t_start) / T + offset_i),   offset duty (the first leg), duty - 0.5
// (the other), stance while phi_i < duty, swing after. Stance lasts duty T = 0.22 s, swing
// (1 - duty) T = 0.18 s; with the legs half a cycle apart there are two double-support phases
// of (duty - 0.5) T = 0.02 s per cycle. The offsets make the first leg lift off exactly at
// t_start (the other one half a cycle later). Before t_start both legs stand (walking = false);
// the first leg's stance_progress then ramps from 0.5 to 1 over the last duty T so that its
// planned force ramps down before the first lift-off.
// Start-up under load: standing on two point feet side by side gives no sagittal support;
// the CoM, 1.7 cm ahead of the feet in the nominal stance, diverges as an inverted pendulum
// (omega0 = sqrt(g / z0) ~ 5 1/s), faster under a force present from t = 0: with the default
// 0.3 s stand, 3 N forward reaches 0.35 m/s at the first lift-off and falls at 0.9 s.
// start_s = 0.1 with first_leg = 0 (left) catches it, and puts the right leg's first lift-off
// at 0.3 s, so the gait's phase from then on is the default's. Not the default yet: with it
// the drag experiment under the proposed estimator's compensation (the cart from t = 0)
// settles into a slack-taut rope cycle (mean pull 4.2 N instead of 6.4 N).
//
// Ports: output gait GaitState (reads only time).
// Parameters: cycle_s T (s), duty (0.5, 1), start_s (s), first_leg (0 left, 1 right).
#include <string>

#include "systems/controllers/controller_types.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

struct GaitConfig {
  double cycle_s = 0.4;   // T, s
  double duty = 0.55;     // stance fraction of the cycle
  double start_s = 0.3;   // s of standing on both feet before the first step
  int first_leg = 1;      // the leg that lifts off at start_s: 0 left, 1 right
};

class GaitScheduler final : public System {
 public:
  GaitScheduler(std::string name, const GaitConfig& config, double period_s);
  std::string kind() const override { return "GaitScheduler"; }
  OutputPort<GaitState> gait() const { return gait_; }
  // The gait at time t (what the output port gives).
  GaitState At(double t) const;

 private:
  void CalcGait(const Context& ctx, GaitState* out) const { *out = At(ctx.time()); }
  GaitConfig config_;
  OutputPort<GaitState> gait_;
};

}  // namespace braver
