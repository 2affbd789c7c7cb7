#pragma once
// ModelView: a read-only view of the robot model (systems/model/robot_model.h: M, h, foot Jacobians and
// J-dot v, CoM, centroidal inertia) evaluated at this tick's state. Made by the controllers'
// RobotModelBlock and read by controllers and estimators alike (no copies of the matrices).
#include "systems/model/robot_model.h"

namespace braver {

struct ModelView {
  static constexpr const char* kTypeName = "ModelView";
  const RobotModel* model = nullptr;  // updated at this tick's state
};

}  // namespace braver
