#pragma once
// FootPlacement: where each swing foot touches down (the paper's "foot point correction"), in
// the ground plane. Forward (heading axis), a Raibert-style velocity feedback with a
// capture-point gain:
//   c_td  = c + c_dot t_rem                     (CoM predicted at touch-down, t_rem = swing time left)
//   p_td  = c_td + c_dot T_st / 2 + k_v (c_dot - v_d) + k_i e_i + R_yaw [0, +-w, 0]'
//   e_i   = integral of (c_dot - v_d) dt, clamped to |e_i| <= max_integral (removes the steady
//           speed error that swing-tracking lag and model errors leave); anti-windup: the
//           integrand is the error low-passed over half a gait cycle and saturated at
//           +-integral_band, so a push does not wind it up
// with T_st the stance duration, v_d the commanded velocity (world), w the lateral offset of
// the feet from the CoM (left +, right -) and R_yaw the torso's heading. For the linear
// inverted pendulum of height z0 the capture point is xi = c + c_dot / omega0 (omega0 =
// sqrt(g / z0)); stepping at c_td + c_dot (T_st / 2 + k_v) puts the foot at the capture point
// when T_st / 2 + k_v = 1 / omega0, so k_v ~ 1/omega0 - T_st/2 (about 0.09 s here) gives
// deadbeat velocity correction; smaller k_v is gentler. Measured trade-off (run walk, the 7 kg
// cart from t = 0, compensation on): 0.12 can lock the drag into a 0.6 s slack-taut rope cycle
// (the taut rope yanks the torso back to -0.15 m/s, the next steps throw it to 0.5 m/s, the
// rope snaps taut again), 0.09 does not enter it at 0.05-0.15 m/s but recovers a 75 N, 0.1 s
// forward push in 2.4 s instead of 0.85 s; the default stays 0.12.
// Lateral (with lip_prediction, the default, and the other foot in stance): laterally the CoM of
// a point-foot biped moves as a linear inverted pendulum about the stance foot p_s (measured in
// closed loop: y_ddot = 19.5 (y - p_s), correlation 0.89; forward it does not, the torso's pitch
// control dominates). With y0, y_dot0 the lateral CoM offset and velocity from p_s now and
// omega = sqrt(g / (c_z - ground)):
//   y_td     = y0 cosh(omega t_rem) + y_dot0 sinh(omega t_rem) / omega          (LIP, eq. of motion
//   y_dot_td = y0 omega sinh(omega t_rem) + y_dot0 cosh(omega t_rem)             y_ddot = omega^2 y)
//   p_td,lat = p_s + y_td +- w + k_y (y_dot_td -+ v* - v_d,lat) + k_i e_i,lat
//   v*       = omega w tanh(omega T_sw / 2)      (the period-2 orbit: landing w beside the CoM
//              moving towards the new foot at v*, the CoM comes back to w with -v* after T_sw)
// the H-LIP step-to-step feedback (Xiong and Ames); k_y ~ coth(omega T_sw) / omega (deadbeat
// for the LIP, 0.25-0.3 s here). Predicting the touch-down state from lift-off keeps the
// target still during the swing even while the CoM accelerates, so the foot does not chase a
// moving target after a push. Without lip_prediction the lateral axis uses the forward rule.
// Disturbance compensation (beyond the paper, which compensates in the trunk planner only): with
// W_ext = [f_ext; tau_ext] the estimated external wrench at the CoM (horizontal part f, times
// k_ext), the LIP under a force f(t) is x_ddot = omega0^2 (x - p - f(t) / (m omega0^2)): a force
// moves the pendulum's equilibrium by f / (m omega0^2) = f z0 / (m g) while it acts. A sustained
// force keeps acting through the next stance, so the foot goes to the capture point of the
// shifted pendulum; a 0.1 s push is over before the foot lands: what it did already shows in
// c_dot (which the velocity terms above answer), and shifting the target by its full equilibrium
// offset counts it twice and throws the foot (measured: with a low-lag estimate the robot fell
// from 40 N forward and 50 N lateral pushes the proposed estimator's lagged quarter-size estimate
// survives). So the force is split and its future over the swing predicted:
//   f_lp = f low-passed over ext_tau (tau_s, first order)
//   f_s  = the part that has persisted: the smaller of f and f_lp when they have the same sign,
//          else 0 (per axis); a force that is gone is gone at once, one held for >> tau_s is all f_s
//   f_t  = f - f_s, the transient, expected to decay: f(s) = f_s + f_t e^{-s / tau_t} (tau_t =
//          ext_transient, s after now)
// and (i) the transient's push over the rest of the swing t_rem enters the touch-down state the
// rules above use: c_td += f_t Y(t_rem) / m and c_dot += f_t Y_dot(t_rem) / m forward (the double
// integrator, like c_td), and the lateral LIP prediction adds the same with omega; (Y, Y_dot) is
// y'' = omega^2 y + e^{-s/tau} from rest (TransientResponse; a = 1/tau, d = a^2 - omega^2):
//   Y = (e^{-a t} - cosh(omega t) + (a/omega) sinh(omega t)) / d,  Y_dot = (a cosh - omega sinh - a e^{-a t}) / d
//   omega = 0: Y = tau (t - tau (1 - e^{-a t})), Y_dot = tau (1 - e^{-a t}); a = omega: the limit;
// (ii) every target moves by the equilibrium of the force expected over the next stance,
// weighted as the divergent component of motion xi = x + x_dot/omega0 (xi_dot = omega0 (xi - p -
// u(t))) weighs a future equilibrium u: p = xi - omega0 int_0^inf e^{-omega0 s} u(t_td + s) ds, so
//   shift = f_s / (m omega0^2) + sat(f_t e^{-t_rem/tau_t} omega0 tau_t / (1 + omega0 tau_t) / (m omega0^2))
// with sat() clipping the transient's term to the norm ext_shift_max (1 cm). That term grows as
// t_rem -> 0, up to 0.2 f_t / (m omega0^2): 6 cm for a 70 N push, added in the last 50 ms of the
// swing. A target that jumps by D that late moves the swing reference by about D, and the swing
// task (critically damped, kp 900 1/s^2, kd 60 1/s: omega_n = 30 1/s) answers a step D with up to
// D omega_n / e of extra foot speed: 0.11 m/s for 1 cm, 0.66 m/s for 6 cm. Measured without the
// clip, with the low-lag estimate (log.csv of the 70 N pushes it fell from while the proposed
// estimator's recovered): the swing foot landed early at 3.5-4.6 m/s horizontally (2.1-2.6 m/s
// with the proposed estimate, whose f_t is a quarter of the size), bounced or slid (|F_xy| / F_z
// at the ground's 0.8, a stance foot at 1-2 m/s under 10-20 N of F_z), and the estimate of those
// impacts (up to 370 N) fed the shift again. The in-swing terms (i) vanish as t_rem -> 0 instead
// (Y, Y_dot -> 0 while c_dot takes the push over) and are not clipped. The clip leaves the cart's
// pull alone (its gait-periodic part above f_lp, 1-2 N, shifts by 2 mm at most; the drag walks of
// tests/diagrams/compensation_comparison_test.cc give the same figures with and without it).
// ext_tau = 0 takes all of f as sustained (the full shift at once); ext_transient = 0 ignores f_t
// (the shift of the persisting part alone). Defaults: tau_s one gait cycle (a force that lasts a
// cycle is a load, not a push; the 0.4 s low pass alone, before the split, took the cart's rope
// at 0.1 m/s with the proposed estimator's compensation from slack 77 % of the time to 2 %: the
// intermittent pull no longer fed a slack-taut cycle), tau_t 0.05 s, what is left on average of a
// 0.1 s push seen at a random moment.
// Measured, the push grid of the README's low-lag section (0.1 s, +-30 ... 70 N forward and
// lateral, four push times over the gait cycle, compensation on, 80 pushes;
// diagrams/sweeps/push_grid.yaml), with max_width 0.30 m (0.28 since: below): the low-lag estimate
// recovers from 77, the proposed one from 64 (72 and 64 unclipped, the proposed cells all the same; 37 and 52 with the full instantaneous
// shift); the low-lag one falls from two pushes the proposed one recovers from (lateral 70 N,
// one as the swing leg on the pushed side lifts off: it lands 0.35 m out at 4.6 m/s, early, and
// bounces); where both recover the low-lag one is 0.26 s sooner on average.
// Tried: ext_tau 0.4 s with f_s = f_lp itself (no overlap rule): after a push f_lp lingers and
// f_t = -f_lp predicts a push back that never comes; forward recoveries took 1.2-1.4 s instead
// of 0.6. On the grid (low-lag estimate; in brackets its falls among the proposed estimator's
// recoveries): unclipped 72 of 80 (6); no transient shift at all (a clip of 0) 78 (1), the
// proposed one's 64 became 67, but the cart drag under the proposed estimator's compensation
// then spread 2.4 times as much over the seeds (pitch RMS 0.856-0.879 deg) and broke
// tests/diagrams/compensation_comparison_test.cc's significance check; ext_transient = 0 (no
// transient terms; with f_lp = f before the gait starts as well) 78 (0) with the proposed one's at
// 61; a rate limit of 0.5, 1, 2 m/s on the force's part of the target, unclipped: 1, 1, 5 of the
// six still fell.
// The step is clamped to |x - c_td,x| <= max_step (forward/back, heading frame) and the lateral
// offset to [min_width, max_width] outward of the CoM so that the feet never cross, and so that
// no catch step asks more friction than the ground gives: a point foot landing d beside the CoM
// asks about d / h of it (h ~ 0.372 m, the CoM over the contact; below), so max_width 0.28 m asks
// ~0.75 of the nominal ground's 0.8. The nominal walk's widest step, the first one's catch, lands
// 0.278 m out, so the clamp leaves it alone: 10 s `run walk` logs are bit for bit those of 0.30 at
// 0.05, 0.3, 0.5 and 1.0 m/s, sideways at 0.2 m/s, on the Mahony state at 0.3 m/s, under a 10 N
// lateral step; they differ (none falls) at -1.0 m/s, turning at 0.3 rad/s, dragging the cart,
// under a 3 N forward load from t = 0 and after the 75 N push. Measured on the push grid
// (diagrams/sweeps/push_grid.yaml, 80 pushes per estimator, compensation on; 2026-12-15, main
// 7255944): max_width 0.30 m: the proposed estimator recovers from 64, the low-lag one from 77;
// 0.29: 68 and 79; 0.28: 78 and 80; 0.26: 76 and 80 (and the nominal first catch clamped). At
// 0.30 the pushes it fell from ended on a catch step landing 0.34-0.36 m out (|F_xy| / F_z at the
// ground's 0.8, the foot sliding); the low-lag estimate, quicker, put that step further out.
// Slippery ground (the slip level s > 0 of SlipDetector: a stance foot slid): the lateral clamp
// is max_width + s (max_width_slip - max_width). A point foot's force points from the foot to the
// CoM, so a foot landing d beside the CoM asks a friction of about d / h (h ~ 0.37 m, the CoM over
// the contact) of the ground; 0.135 m asks ~0.36. The first step from the initial stance falls
// sideways (0.6 m/s towards the swing side) and the foot placement catches it up to 0.35 m out,
// which asked ~0.75 and slid that foot on friction 0.5 (tipping the walk at 0.8-1.1 s). Measured
// 2026-12-15 (20 s `run walk` at 0.05 and 0.3 m/s on the true, estimated and Mahony state): with
// 0.135 m friction 0.45-0.7 walk; 0.15 m left 0.45 and 0.55 falling on the Mahony attitude at
// 0.05 m/s, 0.12 m fell at 0.3 m/s (3-5 s), 0.10 m at 2 s. s = 0: max_width as it is, the walk bit
// for bit the one without the detector. The target
// is frozen after `freeze_after` of the swing. Touch-down height: the foot sphere centre at
// foot_radius + touchdown_z + rise(p_td), rise the height of the ground the stance feet measure
// (input `ground`, GroundEstimator) at the target over the initial stance (0 when unconnected).
//
// Ports: inputs model ModelView, gait GaitState, command Vector<3> (v_d: vx, vy in world, m/s;
//        third entry unused), external_wrench Vector<6> (W_ext, N and N m, world; default 0),
//        ground GroundPlane (default flat), slip double (the slip level s in [0, 1] of
//        SlipDetector, default 0: see below),
//        output targets FootTargets (liftoff and touchdown per leg, world).
// State: the lift-off position of each leg, the last targets, e_i, the low-passed error and f_lp.
#include <string>

#include "systems/controllers/controller_types.h"
#include "systems/controllers/ground_plane.h"
#include "systems/controllers/robot_model_block.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

struct FootPlacementConfig {
  double k_v = 0.12;            // s, velocity-error gain
  double k_i = 0.15;            // (unitless), gain on the integrated velocity error e_i (m)
  double max_integral = 0.4;    // m, clamp of the integrated velocity error
  double integral_band = 0.05;  // m/s, the integrand (error low-passed over T/2) saturates at +-this
  double lateral_offset = 0.12; // w, m, nominal lateral distance of a foot from the CoM
  double min_width = 0.05;      // m, closest a foot may land to the CoM laterally (no crossing)
  double max_width = 0.28;      // m, the widest lateral step: ~0.75 of the friction a foot that far out asks (below)
  double max_width_slip = 0.135;  // m, max_width once the slip level s is 1 (slip_detector.h)
  double max_step = 0.20;       // m, largest forward/backward distance from the predicted CoM
  double freeze_after = 0.85;   // fraction of the swing after which the target is held
  double foot_radius = 0.022;   // m, foot sphere radius (the sphere centre is the foot point)
  double touchdown_z = -0.002;  // m, target height of the sphere's bottom (slightly into the ground)
  bool lip_prediction = true;   // lateral: LIP prediction and P2-orbit feedback (see above), else as forward
  double k_ext = 1.0;           // (-), share of the external-force shift f_ext z0 / (m g) applied
  double k_y = 0.30;            // s, lateral gain on (c_dot_y,td - v*) with lip_prediction (deadbeat ~ coth(w T_ss)/w)
  double ext_tau = 0.4;         // s, tau_s: the low pass whose overlap with f_ext is the sustained part f_s (0: all of f_ext)
  double ext_transient = 0.05;  // s, tau_t: expected decay time of the transient part f_t (0: f_t ignored)
  double ext_shift_max = 0.01;  // m, largest equilibrium shift of the transient part (0: none)
};

class FootPlacement final : public System {
 public:
  FootPlacement(std::string name, const FootPlacementConfig& config, double period_s);
  std::string kind() const override { return "FootPlacement"; }
  InputPort<ModelView> model() const { return model_; }
  InputPort<GaitState> gait() const { return gait_; }
  InputPort<Eigen::Vector3d> command() const { return command_; }
  InputPort<Eigen::Matrix<double, 6, 1>> external_wrench() const { return w_ext_; }
  InputPort<GroundPlane> ground() const { return ground_; }
  InputPort<double> slip() const { return slip_; }
  OutputPort<FootTargets> targets() const { return targets_; }
  void Update(Context& ctx) const override;

  // The LIP y_ddot = omega^2 y from (y0, y_dot0) after t seconds: {y, y_dot} (m, m/s).
  static Eigen::Vector2d LipPredict(double y0, double y_dot0, double omega, double t);
  // v* of the symmetric period-2 lateral orbit with foot offset w (m) and single support T_sw (s).
  static double OrbitVelocity(double w, double omega, double T_sw);
  // The part of a force f that has persisted, given its low pass f_lp: the smaller of the two
  // when they have the same sign, else 0 (N).
  static double Persisting(double f, double f_lp);
  // The response {y, y_dot} (m, m/s) after t seconds of y'' = omega^2 y + e^{-s / tau} from rest
  // (a unit acceleration decaying with tau; omega = 0: the double integrator). See the header.
  static Eigen::Vector2d TransientResponse(double tau, double omega, double t);

 private:
  struct Memory {
    FootTargets targets;
    bool was_stance[kNumLegs] = {true, true};
    bool initialized = false;
    Eigen::Vector2d integral = Eigen::Vector2d::Zero();  // m, integral of (c_dot - v_d)
    Eigen::Vector2d err_filtered = Eigen::Vector2d::Zero();  // m/s, (c_dot - v_d) low-passed over T/2
    Eigen::Vector2d f_ext_filtered = Eigen::Vector2d::Zero();  // N, horizontal f_ext low-passed over ext_tau
  };
  void CalcTargets(const Context& ctx, FootTargets* out) const;

  FootPlacementConfig config_;
  double period_;
  InputPort<ModelView> model_;
  InputPort<GaitState> gait_;
  InputPort<Eigen::Vector3d> command_;
  InputPort<Eigen::Matrix<double, 6, 1>> w_ext_;
  InputPort<GroundPlane> ground_;
  InputPort<double> slip_;
  OutputPort<FootTargets> targets_;
  StateIndex<Memory> memory_;
};

}  // namespace braver
