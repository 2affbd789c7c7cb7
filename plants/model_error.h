#pragma once
// ModelError: how the simulated robot differs from the URDF the controller models (model-error
// studies: the plant is built from the perturbed model, the controller keeps the nominal one).
//   torso (the URDF's root link): mass m' = s_m m and inertia I' = s_m I (the same shape, denser),
//     CoM c' = c + offset (m, torso frame: x forward, y left, z up)
//   legs (every other link with mass): mass m' = s_lm m, inertia I' = s_li I (about the CoM)
// The identity (all scales 1, offset 0) leaves the model as it is.
#include <string>

#include <Eigen/Core>

#include "systems/model/urdf_model.h"

namespace braver {

struct ModelErrorConfig {
  double torso_mass_scale = 1.0;                               // s_m, in [0.2, 5]
  Eigen::Vector3d torso_com_offset = Eigen::Vector3d::Zero();  // m, torso frame, each within +-0.1
  double leg_mass_scale = 1.0;                                 // s_lm, in [0.2, 5]
  double leg_inertia_scale = 1.0;                              // s_li, in [0.2, 5]
  bool identity() const {
    return torso_mass_scale == 1.0 && torso_com_offset.isZero(0.0) && leg_mass_scale == 1.0 && leg_inertia_scale == 1.0;
  }
};

// Throws InputError naming the field when it is out of its range.
void ValidateModelError(const ModelErrorConfig& error);
// The perturbed model (a copy; `model` unchanged).
UrdfModel ApplyModelError(const UrdfModel& model, const ModelErrorConfig& error);
// "torso_mass=1.2,torso_com_x=0.015,torso_com_y=0,torso_com_z=0,leg_mass=1,leg_inertia=1.3"
// (any subset, any order; "none": the identity) over `error`; InputError naming the flag and
// the key otherwise.
void ParseModelError(const std::string& text, ModelErrorConfig* error, const std::string& flag = "--plant-scale");

}  // namespace braver
