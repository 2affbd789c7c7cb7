#pragma once
// GaitScheduler: the periodic walking gait of the paper (Sec. IV: stepping frequency 2.5 Hz,
// duty cycle 0.55). Each leg runs the gait cycle T (0.4 s); leg i's phase is
//   phi_i(t) = frac((t - t_start) / T + offset_i),   offset duty (the first leg), duty - 0.5
// (the other), stance while phi_i < duty, swing after. Stance lasts duty T = 0.22 s, swing
// (1 - duty) T = 0.18 s; with the legs half a cycle apart there are two double-support phases
// of (duty - 0.5) T = 0.02 s per cycle. The offsets make the first leg lift off exactly at
// t_start (the other one half a cycle later). Before t_start both legs stand (walking = false);
// the first leg's stance_progress then ramps from 0.5 to 1 over the last duty T so that its
// planned force ramps down before the first lift-off. While standing the output also says when
// the first lift-off comes (start_in = t_start - t, s; 0 once walking), which leg (first_leg) and
// the lateral component of the sensed load (lateral_load, N, heading frame, + left; the last
// sample's, whatever load_force; 0 once walking or without a finite load).
// Start-up under load: standing on two point feet side by side gives no sagittal support;
// the CoM, 1.7 cm ahead of the feet in the nominal stance, diverges as an inverted pendulum
// (omega0 = sqrt(g / z0) ~ 5 1/s), faster under a forward force present from t = 0: with the
// 0.3 s stand, 3 N forward reaches 0.35 m/s at the first lift-off and falls at 0.9 s (10 N tilts
// the torso over before it). The stand itself holds backward forces (-10 N) and lateral ones
// (+-10 N: the feet are 0.3 m apart), the cart and the box (measured, 0 and 0.3 m/s). So the
// start follows the sensed load (input `load`, the disturbance estimate W_ext in world, whether
// or not it is compensated; unconnected: zero): while standing, the first sample whose
// forward component (the torso's heading, from the `model` input) exceeds load_force moves the
// start to max(load_start_s, t + one period) (never later than start_s), and the first leg is
// the one on the side away from the sensed lateral force (the robot stands on the foot the
// force pushes towards: +y right first, -y left first, neither: left first, so the right
// leg's first lift-off is at 0.3 s as without a load). Without a load (and whenever load_force
// = 0) the gait is the time-only one: nothing differs from a gait without the inputs. Only a
// forward load moves the start: the short stand as the default (start_s 0.1 for every walk)
// puts the drag experiment under the proposed estimator's compensation (the cart from t = 0)
// into a slack-taut rope cycle (mean pull 4.1 N instead of 6.4 N, slack 77 % of the time).
//
// Ports: inputs load Vector<6> (W_ext estimate, N and N m, world; default zero), model
// ModelView (the heading; default none: world x); output gait GaitState (from time and the
// latched start; no direct feedthrough, so the estimators may read the gait).
// Parameters: cycle_s T (s), duty (0.5, 1), start_s (s), first_leg (0 left, 1 right),
// load_force (N, >= 0; 0: off), load_start_s (s, >= 0; at or after start_s: no early start).
#include <string>

#include "systems/common/model_view.h"
#include "systems/controllers/controller_types.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

struct GaitConfig {
  double cycle_s = 0.4;   // T, s
  double duty = 0.55;     // stance fraction of the cycle
  double start_s = 0.3;   // s of standing on both feet before the first step
  int first_leg = 1;      // the leg that lifts off at start_s: 0 left, 1 right
  double load_force = 2.0;   // N, a sensed forward force above this before start_s starts early (0: off)
  double load_start_s = 0.1; // s, the earliest start under a load
};

class GaitScheduler final : public System {
 public:
  GaitScheduler(std::string name, const GaitConfig& config, double period_s);
  std::string kind() const override { return "GaitScheduler"; }
  InputPort<Eigen::Matrix<double, 6, 1>> load() const { return load_; }
  InputPort<ModelView> model() const { return model_; }
  OutputPort<GaitState> gait() const { return gait_; }
  // The gait at time t without a sensed load (start_s, first_leg).
  GaitState At(double t) const { return At(t, config_.start_s, config_.first_leg); }
  // The gait at time t for a start at t_start (s) with `first_leg` lifting off then.
  GaitState At(double t, double t_start, int first_leg) const;
  void Update(Context& ctx) const override;

 private:
  struct Start {
    double t_start = 0.0;  // s
    int first_leg = 1;
    bool sensed = false;  // a load moved the start
    double lateral = 0.0;  // N, the last sample's lateral load (heading frame, + left)
  };
  void CalcGait(const Context& ctx, GaitState* out) const;
  GaitConfig config_;
  double period_;
  InputPort<Eigen::Matrix<double, 6, 1>> load_;
  InputPort<ModelView> model_;
  OutputPort<GaitState> gait_;
  StateIndex<Start> start_;
};

}  // namespace braver
