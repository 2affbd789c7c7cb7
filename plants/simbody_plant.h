#pragma once
// SimbodyPlant: the simulated robot (Simbody behind a pimpl), plain C++ without the framework.
//
// What it models
//   The URDF robot (UrdfModel; a free-floating torso unless a gantry holds it) under gravity,
//   with its foot spheres in compliant contact with the ground plane z = 0
//   (FootContactModel: Hunt-Crossley normal force, stick-slip friction with an elastic anchor
//   bounded by the Coulomb cone; the anchors are updated after every step), joint torques
//   and an external wrench as inputs, and the props of PlantConfig: a cart dragged by a
//   tension-only rope (Rope) from the back of the torso, and a box welded on the torso during a
//   time window. Joint position limits are reported, not enforced (no joint stops).
//
// Inputs (held constant over each AdvanceTo call, i.e. a zero-order hold)
//   joint torques tau (n, N m or N, q order), clamped to +/- the URDF effort limits;
//   external wrench at the torso CoM (the CoM of the torso body: the root link and the links
//   fixed to it, not a box): force (N) and torque (N m), world frame.
//
// Integration (PlantConfig::integrator)
//   kSemiExplicitEuler (default): fixed steps of max_step (0.5 ms): u += h u_dot(q, u), then
//     q += h q_dot(q, u_new), quaternion renormalized; one dynamics evaluation per step.
//   kRungeKutta4: fixed steps, classical RK4 (4 evaluations per step).
//   kRungeKuttaMerson: Simbody's error-controlled integrator, steps <= max_step.
//   AdvanceTo(t) takes whole steps and shortens the last one to land exactly on t (and on the
//   box's attach and release times); it is meant to be called at the controller rate (2 ms).
//
// Outputs: state() (PlantState), computed at the end of each AdvanceTo / SetState from the
// final state with the inputs that were held during the call (accelerations included).
#include <memory>

#include <Eigen/Core>

#include "plants/plant_config.h"
#include "plants/plant_simulation.h"
#include "systems/model/plant_state.h"
#include "systems/model/urdf_model.h"

namespace braver {

class SimbodyPlant final : public PlantSimulation {
 public:
  // Loads config.urdf_path (BRAVER's model if empty). Throws InputError.
  explicit SimbodyPlant(const PlantConfig& config = PlantConfig());
  SimbodyPlant(const UrdfModel& model, const PlantConfig& config);
  ~SimbodyPlant() override;
  SimbodyPlant(const SimbodyPlant&) = delete;
  SimbodyPlant& operator=(const SimbodyPlant&) = delete;

  const UrdfModel& model() const override;
  const PlantConfig& config() const override;

  void SetJointTorques(const Eigen::VectorXd& tau) override;
  void SetExternalWrench(const Eigen::Vector3d& force, const Eigen::Vector3d& torque) override;
  using PlantSimulation::SetExternalWrench;

  // Integrates from time() to t >= time(). Throws std::invalid_argument if t < time().
  void AdvanceTo(double t) override;

  // See PlantSimulation::SetState.
  void SetState(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) override;

  Eigen::VectorXd StandingConfiguration(const Eigen::VectorXd& joint_positions,
                                        double clearance = 0.0) const override;

  const PlantState& state() const override;
  // Mechanical energy of the whole system (robot, props) in J: kinetic, and potential
  // (gravity with zero at z = 0, elastic energy of contact and rope).
  double KineticEnergy() const override;
  double PotentialEnergy() const override;
  long steps_taken() const override;  // integrator steps since construction

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace braver
