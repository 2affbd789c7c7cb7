#pragma once
// PlantSimulation: what every physics engine behind BraverPlant offers (SimbodyPlant,
// MujocoPlant), plain C++ without the framework. Same coordinates, inputs and outputs on every
// engine; only the contact model and the integrator's details differ (see each engine's header).
//
// Coordinates (the project's convention, systems/model/robot_model.h): q (7 + n) = [torso position (m,
// world), torso quaternion w x y z (torso to world), joints]; v (6 + n) = [torso angular velocity
// (rad/s, world), torso origin velocity (m/s, world), joint rates].
//
// Inputs (held constant over each AdvanceTo call, a zero-order hold): joint torques (N m, q
// order, clamped to +/- the URDF effort limits) and the external wrench at the torso link's CoM
// ([force N; torque N m], world).
//
// Outputs: state() (PlantState), computed at the end of each AdvanceTo / SetState from the
// final state with the inputs held during the call (accelerations and contact forces included).
#include <memory>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "plants/plant_config.h"
#include "systems/model/plant_state.h"
#include "systems/model/urdf_model.h"

namespace braver {

class PlantSimulation {
 public:
  virtual ~PlantSimulation() = default;

  virtual const UrdfModel& model() const = 0;
  virtual const PlantConfig& config() const = 0;
  int num_joints() const { return model().num_joints(); }
  int num_feet() const { return static_cast<int>(model().feet().size()); }

  // tau: num_joints() entries (std::invalid_argument otherwise), clamped to the effort limits.
  virtual void SetJointTorques(const Eigen::VectorXd& tau) = 0;
  virtual void SetExternalWrench(const Eigen::Vector3d& force, const Eigen::Vector3d& torque) = 0;
  // [force (N); torque (N m)], world, at the torso CoM.
  void SetExternalWrench(const Eigen::Matrix<double, 6, 1>& wrench) {
    SetExternalWrench(wrench.head<3>(), wrench.tail<3>());
  }
  // Integrates from time() to t >= time(). Throws std::invalid_argument if t < time().
  virtual void AdvanceTo(double t) = 0;
  // Sets time (s) and the robot's q (7 + n) and v (6 + n). With Gantry::kFixedTorso the torso
  // part is ignored; with kVerticalOnly only its height and vertical velocity are used. A cart
  // is put back at rest behind the torso.
  virtual void SetState(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) = 0;
  // q with the given joint positions, the torso level at x = y = 0 and the lowest foot sphere
  // `clearance` metres above the ground.
  virtual Eigen::VectorXd StandingConfiguration(const Eigen::VectorXd& joint_positions,
                                                double clearance = 0.0) const = 0;

  virtual const PlantState& state() const = 0;
  double time() const { return state().time; }
  // Mechanical energy (J): kinetic, and potential (gravity with zero at z = 0, and the elastic
  // energy the engine models: see each engine).
  virtual double KineticEnergy() const = 0;
  virtual double PotentialEnergy() const = 0;
  virtual long steps_taken() const = 0;  // integrator steps since construction
};

// The engine config.engine names, loading config.urdf_path (BRAVER's model if empty).
// Throws InputError.
std::unique_ptr<PlantSimulation> MakePlantSimulation(const PlantConfig& config);

// Helpers both engines share.
class RobotModel;
// StandingConfiguration on `kinematics` (a RobotModel of `model`); std::invalid_argument when
// joint_positions has the wrong size.
Eigen::VectorXd StandingConfiguration(const UrdfModel& model, RobotModel* kinematics,
                                      const Eigen::VectorXd& joint_positions, double clearance);
// The joint positions every run starts from: config.initial_joint_positions, or 0 clamped into
// each joint's limits when it is empty (InputError when its size is wrong).
Eigen::VectorXd InitialJointPositions(const UrdfModel& model, const PlantConfig& config);
// out = tau clamped to +/- each joint's effort limit; std::invalid_argument naming `who` when
// tau's size is not the model's number of joints.
void ClampJointTorques(const UrdfModel& model, const Eigen::VectorXd& tau, const char* who, Eigen::VectorXd* out);
// The first time after `time` (s) at which the box of `box` comes or goes: its start, or its end
// once started, +infinity after its end or when it is disabled (times within 1e-12 s count as
// reached).
double NextBoxEvent(const BoxConfig& box, double time);
// The box of BoxConfig as a solid box: mass, centre and inertia about it (torso frame).
UrdfInertial BoxInertial(const BoxConfig& box);
// Where the cart's rope end starts (world): on the horizontal plane z = attachment_height,
// straight behind the torso attachment point `a` (world) along the torso's heading `x_axis`
// (the torso frame's x axis in world), at CartConfig::initial_distance (or rope at rest length).
Eigen::Vector3d CartStartPosition(const CartConfig& cart, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& x_axis);
// The force and torque (about the robot CoM c) that a box welded to the torso exerts on it:
//   f = m (g - a_box),  tau = -(I_w alpha + omega x I_w omega) + (p_box - c) x f,
// with a_box the acceleration of the box centre p_box and I_w the box inertia in world axes.
Eigen::Matrix<double, 6, 1> BoxReaction(const UrdfInertial& box, double gravity,
                                        const Eigen::Matrix3d& torso_rotation,
                                        const Eigen::Vector3d& p_box, const Eigen::Vector3d& a_box,
                                        const Eigen::Vector3d& omega, const Eigen::Vector3d& alpha,
                                        const Eigen::Vector3d& com);
// The two engines' outputs from their own quantities:
// out->q and out->v (the coordinates above) from out's torso_position, torso_angular_velocity,
// torso_linear_velocity, joint_positions and joint_velocities, with the torso quaternion `torso`
// (the free root's own coordinates, or that of torso_rotation on a gantry).
void AssembleCoordinates(const Eigen::Quaterniond& torso, PlantState* out);
// PlantState::external_wrench, [force (N); torque about the robot CoM `com` (N m)], world: the
// commanded `force` and `torque` at the torso link's CoM `link_com`, the rope's pull
// `rope_force` on the torso at `rope_point` (zero without a cart) and the box's reaction `box`
// (BoxReaction; zero without the box), all world.
Eigen::Matrix<double, 6, 1> ExternalWrenchAboutCom(const Eigen::Vector3d& force, const Eigen::Vector3d& torque,
                                                   const Eigen::Vector3d& link_com, const Eigen::Vector3d& rope_force,
                                                   const Eigen::Vector3d& rope_point,
                                                   const Eigen::Matrix<double, 6, 1>& box, const Eigen::Vector3d& com);

}  // namespace braver
