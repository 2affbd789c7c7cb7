#include "systems/controllers/robot_model_block.h"

namespace braver {

RobotModelBlock::RobotModelBlock(std::string name, const std::string& urdf_path, double period_s)
    : RobotModelBlock(std::move(name), std::make_unique<RobotModel>(urdf_path), period_s) {}

RobotModelBlock::RobotModelBlock(std::string name, const UrdfModel& urdf, double period_s)
    : RobotModelBlock(std::move(name), std::make_unique<RobotModel>(urdf), period_s) {}

RobotModelBlock::RobotModelBlock(std::string name, std::unique_ptr<RobotModel> owned, double period_s)
    : RobotModelBlock(std::move(name), *owned, period_s) {
  owned_ = std::move(owned);  // the object, and so prototype_, stays where it is
}

RobotModelBlock::RobotModelBlock(std::string name, const RobotModel& prototype, double period_s)
    : System(std::move(name)), prototype_(&prototype) {
  if (prototype.nv() != kNv || prototype.num_feet() != kNumLegs) {
    throw InputError("the walking controller needs a biped with two 3-DoF legs (nv = 12, 2 feet); the model has nv = " +
                     std::to_string(prototype.nv()) + " and " + std::to_string(prototype.num_feet()) + " feet");
  }
  DeclarePeriod(period_s);
  state_ = DeclareInput<RobotState>("state");
  model_ = DeclareOutput<ModelView>("model", "", &RobotModelBlock::CalcModel, {state_.index});
  scratch_ = DeclareScratch<Scratch>("model", [this] {
    return Scratch{RobotModel(prototype_->urdf()), Eigen::VectorXd::Zero(13), Eigen::VectorXd::Zero(12)};
  });
}

void RobotModelBlock::CalcModel(const Context& ctx, ModelView* out) const {
  Scratch& s = ctx.scratch(scratch_);
  const RobotState& x = ctx.input(state_);
  s.q = x.q;  // same sizes: no allocation
  s.v = x.v;
  s.model.Update(s.q, s.v);
  out->model = &s.model;
}

}  // namespace braver
