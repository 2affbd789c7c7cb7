#pragma once
// MujocoBuilder: the MuJoCo model of MujocoPlant from a UrdfModel and a PlantConfig (the
// engine-specific model building; the URDF conversion itself is MujocoUrdfLoader's).
//
// What it adds to the URDF robot
//   root joint   Gantry::kNone: a free joint; kVerticalOnly: a slide joint along world z (the
//                torso level at x = y = 0); kFixedTorso: none (the root body welded at height
//                PlantConfig::initial_torso_height or standing).
//   ground       the plane z = 0 ("braver_ground"); only the foot spheres collide with it
//                (contype/conaffinity), no other pair collides, as in the Simbody plant.
//   contact      condim 3, friction ContactConfig::friction, solref (timeconst, dampratio) and
//                solimp of MujocoContactConfig on both geoms; pyramidal or elliptic cone.
//   cart         CartConfig enabled: a body "braver_cart" at z = attachment_height with two
//                slide joints (world x, y), its mass and the 0.4 x 0.3 x 0.2 m block inertia of
//                the Simbody plant's cart (it cannot tip or rotate: its rope end is its origin).
//   box          with_box: the box's mass and inertia merged into the root body (BoxConfig).
//   options      timestep = integrator.max_step, Euler (MuJoCo's semi-implicit Euler: v += h a,
//                then q += h v_new, the same scheme as the Simbody plant's) or RK4, gravity
//                (0, 0, -gravity_magnitude) or off, contact off when contact.enabled is false;
//                joint limits are not enforced (like the Simbody plant); no passive forces
//                (the URDF's joints have no damping or springs).
//   collisions   only the predefined pairs (mjCOL_PAIR): ground with each foot sphere, with the
//                contact parameters above (no broadphase: nothing else may collide).
#include "plants/mujoco_urdf_loader.h"
#include "plants/plant_config.h"
#include "systems/model/urdf_model.h"

namespace braver {

class MujocoBuilder {
 public:
  // urdf_path: the file `model` was read from. `torso_height` is the root's height for
  // Gantry::kFixedTorso (m).
  MujocoBuilder(const std::string& urdf_path, const UrdfModel& model, const PlantConfig& config,
                double torso_height);

  // Throws std::runtime_error if MuJoCo rejects the model.
  MjModelPtr Build(bool with_box) const;

 private:
  std::string urdf_path_;
  const UrdfModel& model_;
  PlantConfig config_;
  double torso_height_;
};

}  // namespace braver
