#include "diagrams/joint_pd_hold.h"

#include <cmath>
#include <sstream>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

void Check(const System& b, const std::string& key, const Eigen::VectorXd& v, bool non_negative,
           const std::string& unit) {
  if (v.allFinite() && (!non_negative || (v.array() >= 0.0).all())) return;
  std::ostringstream o;
  o << "JointPdHold '" << b.name() << "': parameter '" << key << "' must have 6 finite components"
    << (non_negative ? " >= 0 " : " ") << unit << ", got [" << v.transpose() << "]";
  throw InputError(o.str());
}

}  // namespace

JointPdHold::JointPdHold(std::string name, const JointPdHoldConfig& config)
    : System(std::move(name)), config_(config) {
  Check(*this, "q_ref", config_.q_ref, false, "rad");
  Check(*this, "kp", config_.kp, true, "N m/rad");
  Check(*this, "kd", config_.kd, true, "N m s/rad");
  Check(*this, "tau_max", config_.tau_max, true, "N m");
  if (!(std::isfinite(config_.period_s) && config_.period_s >= 0.0)) {
    throw InputError("JointPdHold '" + this->name() + "': parameter 'period' must be a finite number >= 0 s, got " +
                     std::to_string(config_.period_s));
  }
  DeclarePeriod(config_.period_s);
  joints_ = DeclareInput<JointSample>("joints");
  tau_ = DeclareOutput<Vector6>("tau", "N m", &JointPdHold::CalcTau, {joints_.index});
}

void JointPdHold::CalcTau(const Context& ctx, Vector6* tau) const {
  const JointSample& j = ctx.input(joints_);
  *tau = config_.kp.cwiseProduct(config_.q_ref - j.q) - config_.kd.cwiseProduct(j.qd);
  *tau = tau->cwiseMax(-config_.tau_max).cwiseMin(config_.tau_max);
}

}  // namespace braver
