#pragma once
// SimbodyBuilder: turns a UrdfModel into Simbody bodies, mobilizers and gravity.
//
// What it builds (into subsystems that the caller owns)
//   One Simbody body per UrdfBody (links on fixed joints are already merged), created in
//   UrdfModel::bodies() order, so MobilizedBodyIndex = body index + 1 and the joint coordinates
//   follow the project's joint order. The root body is mobilized from Ground by
//     Gantry::kNone          a Free mobilizer: q = [quaternion w x y z, position],
//                            u = [angular velocity (ground), velocity of the root origin (ground)];
//     Gantry::kFixedTorso    a Weld at `root_pose` (no coordinates);
//     Gantry::kVerticalOnly  a Slider along ground z at `root_pose`'s x, y and orientation,
//                            q = height of the root origin above z = 0 (m), u = its rate (m/s).
//   Revolute and continuous joints become Pins, prismatic joints Sliders, their mobilizer frames
//   rotated so that the Pin's z (the Slider's x) is the URDF axis. Gravity (optional) is a
//   uniform field of `gravity` m/s^2 along -z.
//   `extra_root_mass` (kg, CoM in the root frame, inertia about that CoM) is added to the root
//   body, e.g. a box welded on the torso.
//
// Only plants/*.cc files may call Build(): this header names Simbody types only by forward
// declaration, so it can be included anywhere, but Simbody itself must stay behind plants/.
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "plants/plant_config.h"
#include "systems/model/urdf_model.h"

namespace SimTK {
class SimbodyMatterSubsystem;
class GeneralForceSubsystem;
}  // namespace SimTK

namespace braver {

struct SimbodyBuildOptions {
  bool gravity = true;
  double gravity_magnitude = 9.81;  // m/s^2, along world -z
  Gantry gantry = Gantry::kNone;
  // World pose of the root frame for the gantries (for kVerticalOnly its z is ignored).
  Eigen::Isometry3d root_pose = Eigen::Isometry3d::Identity();
  UrdfInertial extra_root_mass;  // mass 0 = nothing added
};

// Where the robot ended up in the Simbody system (plain integers, Simbody-free).
struct SimbodyRobotIndices {
  std::vector<int> mobod;  // MobilizedBodyIndex of each UrdfModel body
  int root_nq = 0;         // coordinates of the root mobilizer (7, 1 or 0)
  int root_nu = 0;         // speeds of the root mobilizer (6, 1 or 0)
  // Joint i (q order) has Simbody coordinate root_nq + i and speed root_nu + i.
};

class SimbodyBuilder {
 public:
  SimbodyBuilder(const UrdfModel& model, const SimbodyBuildOptions& options);

  // Adds the robot to `matter` (and gravity to `forces`). Call before realizeTopology().
  SimbodyRobotIndices Build(SimTK::SimbodyMatterSubsystem& matter,
                            SimTK::GeneralForceSubsystem& forces) const;

 private:
  const UrdfModel& model_;
  SimbodyBuildOptions options_;
};

}  // namespace braver
