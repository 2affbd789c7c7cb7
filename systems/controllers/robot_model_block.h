#pragma once
// RobotModelBlock: evaluates the controller's robot model (systems/model/robot_model.h: M, h, foot
// Jacobians and J-dot v, CoM, centroidal inertia) once per tick from the robot state, and
// passes a read-only view of it to every controller block (no copies of the matrices). Each
// Context gets its own RobotModel made from the prototype's URDF model.
//
// Ports: input  state  RobotState (q, v; see controller_types.h)
//        output model  ModelView  (feedthrough from state)
#include <memory>
#include <string>

#include "systems/model/robot_model.h"
#include "systems/common/model_view.h"
#include "systems/controllers/controller_types.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

class RobotModelBlock final : public System {
 public:
  RobotModelBlock(std::string name, const RobotModel& prototype, double period_s);
  // Owns its own model, from a URDF file (InputError if it cannot) or a parsed URDF model.
  RobotModelBlock(std::string name, const std::string& urdf_path, double period_s);
  RobotModelBlock(std::string name, const UrdfModel& urdf, double period_s);
  const RobotModel& prototype() const { return *prototype_; }
  std::string kind() const override { return "RobotModel"; }
  InputPort<RobotState> state() const { return state_; }
  OutputPort<ModelView> model() const { return model_; }

 private:
  struct Scratch {
    RobotModel model;
    Eigen::VectorXd q, v;
  };
  RobotModelBlock(std::string name, std::unique_ptr<RobotModel> owned, double period_s);
  void CalcModel(const Context& ctx, ModelView* out) const;

  std::unique_ptr<RobotModel> owned_;
  const RobotModel* prototype_;
  InputPort<RobotState> state_;
  OutputPort<ModelView> model_;
  StateIndex<Scratch> scratch_;
};

}  // namespace braver
