#pragma once
// MujocoPlant: the simulated robot in MuJoCo 2.2.2 (behind a pimpl), the second engine behind
// BraverPlant, with the same inputs, outputs, props and conventions as SimbodyPlant
// (plants/plant_simulation.h); the model is built by MujocoBuilder from the same URDF.
//
// What differs from SimbodyPlant
//   Contact: MuJoCo's soft constraint contact (MujocoContactConfig: solref, solimp; elliptic
//     cone by default, friction ContactConfig::friction) solved at every step by MuJoCo's
//     convex solver, instead of the explicit Hunt-Crossley force with an elastic friction
//     anchor. Contact forces act at the middle of the penetration (the sphere's lowest point
//     on the Simbody plant); `contact_points` still reports the sphere's lowest point. A foot
//     is in contact when MuJoCo has a contact for it with a normal force > 0.
//   Energy: PotentialEnergy() is gravity and the rope's elastic energy (MuJoCo's contacts store
//     no energy).
//   Integrators: kSemiExplicitEuler is mjINT_EULER (v += h a(q, v), then q += h v_new with the
//     quaternion integrated on the sphere), kRungeKutta4 is mjINT_RK4; RK-Merson is Simbody's.
//   Forces: joint torques and the wrench act through qfrc_applied / xfrc_applied, held over
//     each step; the rope and the cart's ground friction are computed from the state at the
//     start of each step (exact for Euler, a zero-order hold inside an RK4 step).
// The box (a second MuJoCo model with the box merged into the root body, swapped in and out at
// the window's edges), the cart on its horizontal plane, the gantries and effort clamping are
// those of SimbodyPlant.
#include <memory>

#include <Eigen/Core>

#include "plants/plant_config.h"
#include "plants/plant_simulation.h"
#include "systems/model/plant_state.h"
#include "systems/model/urdf_model.h"

namespace braver {

class MujocoPlant final : public PlantSimulation {
 public:
  // Loads config.urdf_path (BRAVER's model if empty). Throws InputError.
  explicit MujocoPlant(const PlantConfig& config = PlantConfig());
  ~MujocoPlant() override;
  MujocoPlant(const MujocoPlant&) = delete;
  MujocoPlant& operator=(const MujocoPlant&) = delete;

  const UrdfModel& model() const override;
  const PlantConfig& config() const override;
  void SetJointTorques(const Eigen::VectorXd& tau) override;
  void SetExternalWrench(const Eigen::Vector3d& force, const Eigen::Vector3d& torque) override;
  using PlantSimulation::SetExternalWrench;
  void AdvanceTo(double t) override;
  void SetState(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) override;
  Eigen::VectorXd StandingConfiguration(const Eigen::VectorXd& joint_positions,
                                        double clearance = 0.0) const override;
  const PlantState& state() const override;
  double KineticEnergy() const override;
  double PotentialEnergy() const override;
  long steps_taken() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace braver
