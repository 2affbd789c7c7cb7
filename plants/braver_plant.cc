#include "plants/braver_plant.h"

#include <cmath>
#include <cstdio>
#include <exception>

namespace braver {

BraverPlant::BraverPlant(std::string name, const PlantConfig& config, double period_s)
    : System(std::move(name)), config_(config), period_(period_s) {
  if (!(period_s > 0.0)) throw InputError("plant '" + this->name() + "': period must be > 0 s");
  prototype_ = MakePlantSimulation(config_);
  if (prototype_->num_joints() != 6 || prototype_->num_feet() != 2) {
    throw InputError("plant '" + this->name() + "': the model has " + std::to_string(prototype_->num_joints()) +
                     " joints and " + std::to_string(prototype_->num_feet()) +
                     " feet; this project drives point-foot bipeds with 6 joints and 2 feet");
  }
  q0_ = prototype_->state().q;
  v0_ = prototype_->state().v;
  DeclarePeriod(period_s);
  using V6 = Eigen::Matrix<double, 6, 1>;
  tau_ = DeclareInput<V6>("tau", "N m", V6::Zero());
  wrench_ = DeclareInput<V6>("wrench", "N, N m", V6::Zero());
  state_ = DeclareOutput<RobotState>("state", "", &BraverPlant::CalcState, {});
  torso_ = DeclareOutput<TorsoMotion>("torso", "", &BraverPlant::CalcTorso, {});
  contact_ = DeclareOutput<ContactTruth>("contact", "N", &BraverPlant::CalcContact, {});
  external_wrench_ = DeclareOutput<V6>("external_wrench", "N, N m", &BraverPlant::CalcWrench, {});
  plant_state_ = DeclareOutput<PlantStateView>("plant_state", "", &BraverPlant::CalcView, {});
  sim_ = DeclareState<Sim>("simulation", [this] {
    return Sim{MakePlantSimulation(config_), Eigen::VectorXd::Zero(6), std::string()};
  });
}

std::string BraverPlant::kind() const {
  return config_.engine == PlantEngine::kMujoco ? "BraverPlant (MuJoCo)" : "BraverPlant";
}

void BraverPlant::Initialize(Context& ctx) const {
  Sim& s = ctx.mutable_state(sim_);
  s.plant->SetJointTorques(Eigen::VectorXd::Zero(6));
  s.plant->SetExternalWrench(Eigen::Matrix<double, 6, 1>::Zero());
  s.plant->SetState(0.0, q0_, v0_);
  s.divergence.clear();
}

namespace {
// One line: exception texts (Simbody's) span several.
std::string OneLine(const std::string& text) {
  std::string line;
  for (char c : text) {
    const bool space = c == '\n' || c == '\r' || c == '\t' || c == ' ';
    if (space && (line.empty() || line.back() == ' ')) continue;
    line += space ? ' ' : c;
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}
}  // namespace

void BraverPlant::SetDivergence(Sim& s, double t, const Eigen::Matrix<double, 6, 1>& w, const std::string& what) const {
  char head[40], tail[160];
  std::snprintf(head, sizeof head, "at t = %.4f s ", t);
  std::snprintf(tail, sizeof tail, " (external force |f| = %.3g N, torque |tau| = %.3g N m, joint torques |tau_j| = %.3g N m)",
                w.head<3>().norm(), w.tail<3>().norm(), s.tau.norm());
  s.divergence = head + what + tail;
}

void BraverPlant::Update(Context& ctx) const {
  Sim& s = ctx.mutable_state(sim_);
  if (!s.divergence.empty()) return;  // diverged: integrate no further
  s.tau = ctx.input(tau_);
  const Eigen::Matrix<double, 6, 1>& wrench = ctx.input(wrench_);
  if (!s.tau.allFinite()) return SetDivergence(s, ctx.time(), wrench, "the joint torque input is not finite");
  if (!wrench.allFinite()) return SetDivergence(s, ctx.time(), wrench, "the external wrench input is not finite");
  s.plant->SetJointTorques(s.tau);
  s.plant->SetExternalWrench(wrench);
  try {
    s.plant->AdvanceTo(ctx.time() + period_);
  } catch (const std::exception& e) {
    return SetDivergence(s, ctx.time(), wrench, "the integrator failed (" + OneLine(e.what()) + ")");
  }
  const PlantState& p = s.plant->state();
  if (!p.q.allFinite()) return SetDivergence(s, ctx.time() + period_, wrench, "the generalized positions q became non-finite");
  if (!p.v.allFinite()) return SetDivergence(s, ctx.time() + period_, wrench, "the generalized velocities v became non-finite");
  if (const double v = p.v.cwiseAbs().maxCoeff(); v > kMaxSpeed) {
    char what[120];
    std::snprintf(what, sizeof what, "the generalized velocities v left any physical range (max |v_i| = %.3g > %.0f m/s or rad/s)",
                  v, kMaxSpeed);
    return SetDivergence(s, ctx.time() + period_, wrench, what);
  }
}

void BraverPlant::CalcState(const Context& ctx, RobotState* out) const {
  const PlantState& p = ctx.state(sim_).plant->state();
  out->q = p.q;
  out->v = p.v;
}

void BraverPlant::CalcTorso(const Context& ctx, TorsoMotion* out) const {
  const PlantState& p = ctx.state(sim_).plant->state();
  out->rotation = p.torso_rotation;
  out->position = p.torso_position;
  out->angular_velocity = p.torso_angular_velocity;
  out->linear_acceleration = p.torso_linear_acceleration;
  out->angular_acceleration = p.torso_angular_acceleration;
}

void BraverPlant::CalcContact(const Context& ctx, ContactTruth* out) const {
  const PlantState& p = ctx.state(sim_).plant->state();
  for (int i = 0; i < 2; ++i) {
    out->forces.segment<3>(3 * i) = p.contact_forces[i];
    out->in_contact[i] = p.in_contact[i];
  }
}

void BraverPlant::CalcWrench(const Context& ctx, Eigen::Matrix<double, 6, 1>* out) const {
  *out = ctx.state(sim_).plant->state().external_wrench;
}

void BraverPlant::CalcView(const Context& ctx, PlantStateView* out) const {
  out->state = &ctx.state(sim_).plant->state();
}

}  // namespace braver
