#pragma once
// BraverPlant: the simulated robot as a block (a PlantSimulation in the Context: each Context
// has its own simulation). PlantConfig::engine chooses the physics engine, SimbodyPlant or
// MujocoPlant; the ports, units and frames are the same on both. A sampled block of period T (2 ms): at each sample its outputs give the
// true state at that instant; its Update integrates [t, t + T] with the inputs of that instant
// held (internal steps of PlantConfig::integrator.max_step, 0.5 ms). Its outputs read only its
// state (no feedthrough), so a controller fed by them and feeding it closes the loop without an
// algebraic loop.
//
// Divergence: when an input is not finite, the integrator throws (e.g. Simbody's "Inertia matrix
// contains a NaN" under a 1e12 N push) or the state it reaches is not finite or moves faster than
// kMaxSpeed (1000 m/s or rad/s in any component of v: far beyond any motion of this robot, whose
// joints are limited to tens of rad/s, and what a 1e12 N push gives before Simbody fails), the plant stops
// integrating (its outputs keep the state reached) and Divergence() says when and what went
// wrong; a stop condition ends the run with it (diagrams/walk_run.h). Nothing is thrown.
//
// Ports:
//   inputs  tau              Vector<6>   joint torques (N m, q order; clamped to the URDF limits), default 0
//           wrench           Vector<6>   external wrench at the torso CoM [force N; torque N m], world, default 0
//   outputs state            RobotState  q (13), v (12) (project convention)
//           torso            TorsoMotion pose, angular velocity, accelerations (for the IMU)
//           contact          ContactTruth true ground force per foot (world) and contact flags
//           external_wrench  Vector<6>   true external wrench at the whole-robot CoM (world)
//           plant_state      PlantStateView everything else (props, CoM, energies via the plant)
#include <memory>
#include <string>

#include "plants/plant_config.h"
#include "systems/model/plant_ports.h"
#include "plants/plant_simulation.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

class BraverPlant final : public System {
 public:
  static constexpr double kMaxSpeed = 1e3;  // m/s or rad/s, any component of v: beyond it, diverged
  BraverPlant(std::string name, const PlantConfig& config, double period_s = 2e-3);
  // "BraverPlant" on Simbody, "BraverPlant (MuJoCo)" on MuJoCo (what graphs show).
  std::string kind() const override;
  const PlantConfig& config() const { return config_; }
  const UrdfModel& model() const { return prototype_->model(); }
  // The state every run starts from (the plant's configured initial pose at rest).
  const PlantState& initial_state() const { return prototype_->state(); }

  InputPort<Eigen::Matrix<double, 6, 1>> tau() const { return tau_; }
  InputPort<Eigen::Matrix<double, 6, 1>> wrench() const { return wrench_; }
  OutputPort<RobotState> state() const { return state_; }
  OutputPort<TorsoMotion> torso() const { return torso_; }
  OutputPort<ContactTruth> contact() const { return contact_; }
  OutputPort<Eigen::Matrix<double, 6, 1>> external_wrench() const { return external_wrench_; }
  OutputPort<PlantStateView> plant_state() const { return plant_state_; }

  void Initialize(Context& ctx) const override;
  void Update(Context& ctx) const override;
  // Why the simulation in `ctx` diverged ("" while it has not), e.g. "at t = 0.502 s the
  // integrator failed (Inertia matrix contains a NaN) with the external force |f| = 1e+12 N".
  const std::string& Divergence(const Context& ctx) const { return ctx.state(sim_).divergence; }
  // The simulation inside a Context (for tests and energy checks).
  const PlantSimulation& plant(const Context& ctx) const { return *ctx.state(sim_).plant; }

 protected:
  struct Sim {
    std::unique_ptr<PlantSimulation> plant;
    Eigen::VectorXd tau;  // preallocated (6)
    std::string divergence;  // "" until the simulation diverged
  };
  StateIndex<Sim> sim_;

 private:
  void CalcState(const Context& ctx, RobotState* out) const;
  void CalcTorso(const Context& ctx, TorsoMotion* out) const;
  void CalcContact(const Context& ctx, ContactTruth* out) const;
  void CalcWrench(const Context& ctx, Eigen::Matrix<double, 6, 1>* out) const;
  void CalcView(const Context& ctx, PlantStateView* out) const;
  void SetDivergence(Sim& s, double t, const Eigen::Matrix<double, 6, 1>& wrench, const std::string& what) const;

  PlantConfig config_;
  double period_;
  std::unique_ptr<PlantSimulation> prototype_;  // for the model, limits and the initial state
  Eigen::VectorXd q0_, v0_;
  InputPort<Eigen::Matrix<double, 6, 1>> tau_, wrench_;
  OutputPort<RobotState> state_;
  OutputPort<TorsoMotion> torso_;
  OutputPort<ContactTruth> contact_;
  OutputPort<Eigen::Matrix<double, 6, 1>> external_wrench_;
  OutputPort<PlantStateView> plant_state_;
};

}  // namespace braver
