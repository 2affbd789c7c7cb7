#include "systems/controllers/foot_placement.h"

#include <algorithm>
#include <cmath>

namespace braver {

FootPlacement::FootPlacement(std::string name, const FootPlacementConfig& c, double period_s)
    : System(std::move(name)), config_(c), period_(period_s) {
  if (!(c.max_width > c.min_width && c.min_width >= 0.0)) {
    throw InputError("foot placement: need 0 <= min_width < max_width, got " + std::to_string(c.min_width) + ", " +
                     std::to_string(c.max_width));
  }
  if (!(c.max_step > 0.0)) throw InputError("foot placement: max_step must be > 0 m");
  if (!(c.integral_band >= 0.0)) throw InputError("foot placement: integral_band must be >= 0 m/s, got " + std::to_string(c.integral_band));
  if (!(c.max_integral >= 0.0)) throw InputError("foot placement: max_integral must be >= 0 m, got " + std::to_string(c.max_integral));
  if (!(c.k_ext >= 0.0 && c.k_ext <= 2.0)) throw InputError("foot placement: k_ext must be in [0, 2], got " + std::to_string(c.k_ext));
  if (!(c.ext_tau >= 0.0 && c.ext_tau <= 10.0)) throw InputError("foot placement: ext_tau must be in [0, 10] s, got " + std::to_string(c.ext_tau));
  if (!(c.ext_transient >= 0.0 && c.ext_transient <= 1.0)) {
    throw InputError("foot placement: ext_transient must be in [0, 1] s (the expected decay time of a push), got " +
                     std::to_string(c.ext_transient));
  }
  if (!(c.ext_shift_max >= 0.0 && c.ext_shift_max <= 1.0)) {
    throw InputError("foot placement: ext_shift_max must be in [0, 1] m (the transient's largest equilibrium shift), got " +
                     std::to_string(c.ext_shift_max));
  }
  if (!(c.max_width_slip > c.min_width && c.max_width_slip <= c.max_width)) {
    throw InputError("foot placement: max_width_slip must be in (min_width, max_width] m, got " + std::to_string(c.max_width_slip));
  }
  if (!(c.k_y >= 0.0 && c.k_y < 1.0)) throw InputError("foot placement: k_y must be in [0, 1) s, got " + std::to_string(c.k_y));
  DeclarePeriod(period_s);
  model_ = DeclareInput<ModelView>("model");
  gait_ = DeclareInput<GaitState>("gait");
  command_ = DeclareInput<Eigen::Vector3d>("command", "m/s", Eigen::Vector3d::Zero());
  w_ext_ = DeclareInput<Eigen::Matrix<double, 6, 1>>("external_wrench", "N, N m", Eigen::Matrix<double, 6, 1>::Zero());
  ground_ = DeclareInput<GroundPlane>("ground", "m", GroundPlane{});
  slip_ = DeclareInput<double>("slip", "", 0.0);
  targets_ = DeclareOutput<FootTargets>("targets", "m", &FootPlacement::CalcTargets,
                                        {model_.index, gait_.index, command_.index, w_ext_.index, ground_.index, slip_.index});
  memory_ = DeclareState<Memory>("memory", Memory{});
}

void FootPlacement::CalcTargets(const Context& ctx, FootTargets* out) const {
  const RobotModel& m = *ctx.input(model_).model;
  const GaitState& g = ctx.input(gait_);
  const Memory& mem = ctx.state(memory_);
  const Eigen::Vector3d& vd = ctx.input(command_);
  const Eigen::Vector3d c = m.com_position(), cd = m.com_velocity();
  const Eigen::Matrix3d& R = m.torso_rotation();
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  // The external force split into its sustained part f_s (f_ext low-passed over ext_tau; all of
  // it without) and its transient part f_t = f_ext - f_s, both times k_ext (see the header).
  const Eigen::Vector2d f_in = ctx.input(w_ext_).head<2>();
  const bool finite = f_in.allFinite();  // a non-finite estimate: no transient, the last good f_s held
  Eigen::Vector2d f_s = config_.k_ext * (config_.ext_tau > 0.0 ? mem.f_ext_filtered : f_in), f_t = Eigen::Vector2d::Zero();
  if (!finite) {
    if (!(config_.ext_tau > 0.0)) f_s.setZero();
  } else {
    for (int k = 0; k < 2; ++k) f_s(k) = Persisting(config_.k_ext * f_in(k), f_s(k));
    f_t = config_.k_ext * f_in - f_s;
  }
  const double mass = m.total_mass(), omega0 = std::sqrt(m.gravity() / std::max(c.z(), 0.05));  // kg, 1/s
  const double tau_t = config_.ext_transient;
  const Eigen::Vector2d heading(std::cos(yaw), std::sin(yaw)), left(-std::sin(yaw), std::cos(yaw));
  const double s_slip = std::isfinite(ctx.input(slip_)) ? std::clamp(ctx.input(slip_), 0.0, 1.0) : 0.0;
  const double max_width = config_.max_width + s_slip * (config_.max_width_slip - config_.max_width);  // s = 0: exactly max_width
  *out = mem.targets;
  for (int i = 0; i < kNumLegs; ++i) {
    if (g.stance[i] || !mem.initialized) {
      // In stance the foot is where it is; it lifts off from there.
      out->liftoff[i] = m.foot_position(i);
      out->touchdown[i] = m.foot_position(i);
      continue;
    }
    if (mem.was_stance[i]) out->liftoff[i] = m.foot_position(i);  // this tick lifts off
    if (g.swing_progress[i] > config_.freeze_after && !mem.was_stance[i]) continue;  // held
    const double t_rem = (1.0 - g.swing_progress[i]) * g.swing_duration;
    // The transient's push over the rest of the swing (double integrator, like c_td) and the
    // equilibrium shift of the force expected over the next stance (DCM-weighted), the
    // transient's share of it saturated at ext_shift_max (what the swing can still follow).
    const Eigen::Vector2d dbl = TransientResponse(tau_t, 0.0, t_rem);
    const Eigen::Vector2d c_td = c.head<2>() + cd.head<2>() * t_rem + f_t * (dbl(0) / mass);
    const Eigen::Vector2d v = cd.head<2>() + f_t * (dbl(1) / mass);
    const double decay = tau_t > 0.0 ? std::exp(-t_rem / tau_t) * omega0 * tau_t / (1.0 + omega0 * tau_t) : 0.0;
    Eigen::Vector2d shift_t = decay * f_t / (mass * omega0 * omega0);
    const double n_t = shift_t.norm();
    if (n_t > config_.ext_shift_max) shift_t *= config_.ext_shift_max / n_t;
    const Eigen::Vector2d shift = f_s / (mass * omega0 * omega0) + shift_t;
    const Eigen::Vector2d step = v * (0.5 * g.stance_duration) + config_.k_v * (v - vd.head<2>()) + config_.k_i * mem.integral;
    // Heading-frame clamps: forward/back length, lateral offset outward of the CoM.
    const double fwd = std::clamp(step.dot(heading), -config_.max_step, config_.max_step);
    const double side = i == 0 ? 1.0 : -1.0;
    double lat = side * config_.lateral_offset + step.dot(left);
    const int j = 1 - i;  // the stance leg: laterally the CoM swings about it as a LIP
    double lat_td = 0.0;  // m, LIP-predicted minus constant-velocity lateral CoM at touch-down
    if (config_.lip_prediction && g.stance[j]) {
      const Eigen::Vector3d ps = m.foot_position(j);
      const double height = std::max(c.z() - (ps.z() - config_.foot_radius), 0.05);  // m, CoM over the contact
      const double w = std::sqrt(m.gravity() / height);
      const double y0 = (c.head<2>() - ps.head<2>()).dot(left), vy = cd.head<2>().dot(left);
      const Eigen::Vector2d td = LipPredict(y0, vy, w, t_rem) + TransientResponse(tau_t, w, t_rem) * (f_t.dot(left) / mass);
      lat_td = td(0) - (y0 + vy * t_rem) - f_t.dot(left) * (dbl(0) / mass);  // minus c_td's lateral offset from p_s
      const double v_star = OrbitVelocity(config_.lateral_offset, w, g.swing_duration);
      lat = side * config_.lateral_offset + config_.k_y * (td(1) - side * v_star - vd.head<2>().dot(left)) +
            config_.k_i * mem.integral.dot(left);
    }
    lat = side * std::clamp(side * lat, config_.min_width, max_width);
    const Eigen::Vector2d p = c_td + lat_td * left + fwd * heading + lat * left + shift;
    const double rise = ctx.input(ground_).Rise(p.x(), p.y());
    out->touchdown[i] << p.x(), p.y(), config_.foot_radius + config_.touchdown_z + (std::isfinite(rise) ? rise : 0.0);
  }
}

Eigen::Vector2d FootPlacement::LipPredict(double y0, double y_dot0, double omega, double t) {
  const double ch = std::cosh(omega * t), sh = std::sinh(omega * t);
  return {y0 * ch + y_dot0 * sh / omega, y0 * omega * sh + y_dot0 * ch};
}

double FootPlacement::Persisting(double f, double f_lp) {
  if (f * f_lp <= 0.0) return 0.0;
  return std::abs(f) < std::abs(f_lp) ? f : f_lp;
}

Eigen::Vector2d FootPlacement::TransientResponse(double tau, double omega, double t) {
  if (!(tau > 0.0) || !(t > 0.0)) return Eigen::Vector2d::Zero();
  const double a = 1.0 / tau, e = std::exp(-a * t);
  if (omega <= 0.0) return {tau * (t - tau * (1.0 - e)), tau * (1.0 - e)};  // y'' = e^{-a s}
  const double ch = std::cosh(omega * t), sh = std::sinh(omega * t);
  if (std::abs(a - omega) < 1e-8 * omega) {  // resonant, a = omega: y_p = -s e^{-omega s} / (2 omega) (error ~1e-8)
    return {sh / (2.0 * omega * omega) - t * e / (2.0 * omega), (ch - e * (1.0 - omega * t)) / (2.0 * omega)};
  }
  const double d = a * a - omega * omega;
  return {(e - ch + a * sh / omega) / d, (a * ch - omega * sh - a * e) / d};
}

double FootPlacement::OrbitVelocity(double w, double omega, double T_sw) { return omega * w * std::tanh(0.5 * omega * T_sw); }

void FootPlacement::Update(Context& ctx) const {
  Memory& mem = ctx.mutable_state(memory_);
  CalcTargets(ctx, &mem.targets);
  const GaitState& g = ctx.input(gait_);
  for (int i = 0; i < kNumLegs; ++i) mem.was_stance[i] = g.stance[i];
  mem.initialized = true;
  const Eigen::Vector2d f_ext = ctx.input(w_ext_).head<2>();
  if (config_.ext_tau > 0.0 && f_ext.allFinite()) {  // a non-finite estimate is skipped (the last good one is held)
    mem.f_ext_filtered += (f_ext - mem.f_ext_filtered) * (period_ / (config_.ext_tau + period_));
  }
  if (g.walking) {
    const Eigen::Vector2d err = ctx.input(model_).model->com_velocity().head<2>() - ctx.input(command_).head<2>();
    // Anti-windup: the integrand is the error low-passed over half a gait cycle (which removes
    // the in-step sway of about +-0.25 m/s), saturated at integral_band per axis; a push's large
    // transient is the proportional terms' job and would otherwise wind the integral up.
    const double tau = 0.5 * (g.stance_duration + g.swing_duration);  // s
    mem.err_filtered += (err - mem.err_filtered) * (period_ / (tau + period_));
    const Eigen::Vector2d rate = mem.err_filtered.cwiseMax(-config_.integral_band).cwiseMin(config_.integral_band);
    mem.integral = (mem.integral + rate * period_).cwiseMax(-config_.max_integral).cwiseMin(config_.max_integral);
  }
}

}  // namespace braver
