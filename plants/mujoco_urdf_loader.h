#pragma once
// MujocoUrdfLoader: a URDF robot in MuJoCo 2.2.2 with a jointed root and full-precision
// geometry and inertia (the model building of MujocoPlant and of the dynamics check in
// tests/plants; shared/TOOLCHAIN.md).
//
// How: MuJoCo fixes a URDF's root to the world, so the URDF is loaded once as is (fusestatic
// off: every URDF link stays a MuJoCo body, fixed joints included), saved as MJCF, the root
// joint (`root_joint`, e.g. "<freejoint/>") inserted in the root body, `world_xml` (more
// bodies and geoms) at the end of <worldbody> and `model_xml` at the end of <mujoco>, and the
// MJCF reloaded. mj_saveLastXML rounds to
// ~6 digits, so every geometric and inertial field of the robot's bodies, joints and geoms is
// then copied from the first load. MuJoCo's own eigen-decomposition of a full inertia tensor is
// good to ~1e-8 relative only: it is checked against the URDF link's tensor at 1e-6
// (inertia_discrepancy()) and replaced by an accurate decomposition of the URDF's tensor.
//
// fuse_fixed_links: MuJoCo merges the links on fixed joints (fusestatic) in the reload, and the
// merged bodies' poses, inertias, joints and foot spheres are then set from UrdfModel::bodies()
// and feet() (full precision; the other geoms keep the saved MJCF's ~6 digits: they collide
// with nothing in MujocoBuilder's models).
//
// Numbering of the result: body 0 the world, bodies 1 .. robot_bodies() the URDF links (or the
// merged bodies; body 1 the root) in MuJoCo's order, then the bodies of world_xml; joint 0 the root joint (if any),
// then the URDF's joints, then world_xml's; the world's geoms (world_xml's <geom>s directly in
// <worldbody>) come first, then the robot's.
#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "systems/model/urdf_model.h"

namespace braver {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

struct MujocoUrdfOptions {
  std::string root_joint = "<freejoint/>";  // MJCF inserted in the root body; "" welds it
  std::string world_xml;                    // MJCF appended to <worldbody>
  std::string model_xml;                    // MJCF appended to <mujoco> (e.g. a <contact> section)
  // true: the links on fixed joints are merged into their parent bodies (one MuJoCo body per
  // UrdfModel::bodies() entry, the body's first link's name; fewer bodies to step). Needs a
  // root joint (a welded root would be merged into the world).
  bool fuse_fixed_links = false;
};

class MujocoUrdfLoader {
 public:
  // urdf_path: the file `model` was read from. Throws InputError (unreadable file) or
  // std::runtime_error (MuJoCo rejects the model, or its inertias differ from the URDF's).
  MujocoUrdfLoader(const std::string& urdf_path, const UrdfModel& model,
                   const MujocoUrdfOptions& options = {});

  // The model (owned by the caller from here on).
  MjModelPtr Release() { return std::move(model_); }
  const mjModel& model() const { return *model_; }
  int robot_bodies() const { return robot_bodies_; }
  // Largest relative difference of MuJoCo's own link inertia tensors from the URDF's.
  double inertia_discrepancy() const { return inertia_discrepancy_; }

  // The sphere geom of foot `f` in `m` (a model of this loader): on f.link's body, or on its
  // merged body, at f's centre within 0.1 mm. Throws std::runtime_error if there is none.
  static int FootGeom(const mjModel& m, const UrdfModel& model, const FootSphere& f);

  // To call after mj_setConst on a fuse_fixed_links model. MuJoCo's contact softness depends on
  // the body a contact is on: its regularizer scales with body_invweight0, the body's
  // translational mobility at qpos0 (trace(J M^-1 J') / 3, J the Jacobian of the body's CoM). A
  // foot link merged into its parent gets back the weight it has as a body of its own (at its
  // own CoM), so that merging leaves the contacts as they are (the merged body's weight, at the
  // merged CoM, is 2.5x smaller on BRAVER's shanks: its feet would sink 0.30 mm instead of 0.55).
  static void KeepFootWeights(const UrdfModel& model, mjModel* m, mjData* d);

  // Loads MJCF (or URDF) text through a virtual file system; `name` ends in .xml or .urdf.
  static MjModelPtr LoadText(const std::string& name, const std::string& text);

 private:
  // The reloaded merged bodies' fields from `model` (fuse_fixed_links).
  void SetMergedBodies(const UrdfModel& model);

  MjModelPtr model_;
  int robot_bodies_ = 0;
  double inertia_discrepancy_ = 0.0;
};

}  // namespace braver
