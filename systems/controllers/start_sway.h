#pragma once
// StartSway: the lateral weight shift in double support before the first lift-off.
// A point foot's force points from the foot to the CoM, so a stance on one foot asks the ground
// for a friction of about |c_lat - p_lat| / (c_z - p_z). BRAVER stands with its CoM between the
// feet, 0.148 m beside each at 0.372 m: lifting one foot from there asks 0.40 at once, and the
// CoM then falls sideways from rest (y = y0 cosh(omega t)) into a catch that asked up to 0.55
// (a friction of 0.35 slid the stance foot at the first lift-off and the walk fell at 0.6-0.8 s).
// In double support the two feet share the lateral force and each asks only m |c_ddot_lat| /
// (2 F_z) ~ |c_ddot_lat| / g, so the CoM is moved there towards the first stance foot and set
// moving towards it: at the lift-off it is `shift` closer to that foot, moving towards it at
// `speed`, close to the lateral H-LIP orbit of the steady gait (foot_placement.h: landing w
// beside the CoM, which moves towards the new foot at v* = omega w tanh(omega T_sw / 2); with
// w = 0.148 - 0.04 = 0.108 m, omega = 5.1 1/s, T_sw = 0.18 s: v* = 0.24 m/s).
// The profile (displacement y along the lateral unit u from the first stance foot's side,
// heading frame, from the CoM where the sway began; s = 1 - r / D, r the time to the lift-off,
// D = duration_s) is the cubic Hermite from rest to (shift, speed):
//   y(s)      = d (3 s^2 - 2 s^3) + v D (s^3 - s^2)
//   y_dot     = (d (6 s - 6 s^2) + v D (3 s^2 - 2 s)) / D
//   y_ddot    = (d (6 - 12 s) + v D (6 s - 2)) / D^2
// (d = shift, v = speed; defaults d 0.04 m, v 0.3 m/s, D 0.25 s: |y_ddot| <= 1.44 m/s^2, a
// lateral force of 0.07 of the weight per foot), tracked by c_ddot^d_lat = y_ddot + kp (y - e_lat) + kd (y_dot -
// e_dot_lat) with e the CoM's lateral displacement since the sway began (TrunkPlanner adds it to
// the CoM wrench and the whole-body planner's CoM task; the CoM task's own kd_com damps towards
// y_dot as well). shift 0 and speed 0: no sway (the walk without it, bit for bit).
// Units: m, m/s, s, 1/s^2, 1/s.
#include <Eigen/Core>

namespace braver {

struct StartSwayConfig {
  double shift = 0.04;       // m, towards the first stance foot at the lift-off (0 with speed 0: off)
  double speed = 0.3;        // m/s, towards the first stance foot at the lift-off
  double duration_s = 0.25;  // s, D: the sway's length, ending at the first lift-off
  double kp = 100.0;         // 1/s^2, tracking stiffness
  double kd = 16.0;          // 1/s, tracking damping (on top of the CoM task's kd_com)
};

class StartSway {
 public:
  // Throws InputError naming the parameter for a negative or non-finite value, or a duration
  // of 0 with a shift or speed.
  explicit StartSway(const StartSwayConfig& config);
  bool enabled() const { return config_.shift != 0.0 || config_.speed != 0.0; }
  const StartSwayConfig& config() const { return config_; }
  // {y, y_dot, y_ddot} (m, m/s, m/s^2) at r s before the lift-off; r >= D: rest at 0, r <= 0:
  // the end state (shift, speed, 0).
  Eigen::Vector3d Profile(double r) const;
  // The lateral acceleration command (m/s^2) for displacement e (m) and velocity e_dot (m/s)
  // along u since the sway began, r s before the lift-off, on the profile scaled by k (in [0, 1]).
  double Command(double r, double e, double e_dot, double k = 1.0) const;

 private:
  StartSwayConfig config_;
};

}  // namespace braver
