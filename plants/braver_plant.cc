#include "plants/braver_plant.h"

#include <cmath>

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
    return Sim{MakePlantSimulation(config_), Eigen::VectorXd::Zero(6)};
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
}

void BraverPlant::Update(Context& ctx) const {
  Sim& s = ctx.mutable_state(sim_);
  s.tau = ctx.input(tau_);
  s.plant->SetJointTorques(s.tau);
  s.plant->SetExternalWrench(ctx.input(wrench_));
  s.plant->AdvanceTo(ctx.time() + period_);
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
