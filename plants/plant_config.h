#pragma once
// PlantConfig: every option of the plants (SimbodyPlant, MujocoPlant), as plain data with units. The defaults are the
// project's BRAVER set-up; where a figure is ours rather than the paper's, the comment says
// "assumed" (see also plants/models/braver.urdf and shared/braver.md).
#include <string>

#include <Eigen/Core>

#include "plants/model_error.h"
#include "plants/terrain.h"

namespace braver {

// How the torso is held (for tests and tuning, not for experiments).
enum class Gantry {
  kNone,          // free-floating torso (6 DoF)
  kFixedTorso,    // torso welded to the world at its initial pose
  kVerticalOnly,  // torso free to move along world z only (orientation and x, y held)
};

// Integration of the plant's equations of motion between two caller returns.
enum class PlantIntegrator {
  // Fixed step `max_step`, semi-explicit (symplectic) Euler: u += h udot(q, u); q += h qdot(u).
  // One dynamics evaluation per step: fast, first order, bounded energy error. Default.
  kSemiExplicitEuler,
  // Fixed step `max_step`, classical 4th-order Runge-Kutta (4 evaluations per step).
  kRungeKutta4,
  // Simbody's error-controlled Runge-Kutta-Merson with relative `accuracy`, steps no longer than
  // `max_step`. For accuracy tests (energy conservation), slow with stiff contact.
  kRungeKuttaMerson,
};

struct IntegratorConfig {
  PlantIntegrator kind = PlantIntegrator::kSemiExplicitEuler;
  double max_step = 0.5e-3;  // s: the fixed step, or the largest step of kRungeKuttaMerson
  double accuracy = 1e-6;    // relative local error target of kRungeKuttaMerson
};

// Foot-ground contact: each foot sphere (radius R) against the plane z = 0; the laws are in
// plants/foot_contact_model.h. Normal: Hunt-Crossley, f_n = k d^(3/2) (1 + (3/2) c d_dot) with
// k = (4/3) E sqrt(R). Friction: stick-slip with an elastic anchor (spring k_t, damper d_t),
// bounded by the Coulomb cone mu f_n. The defaults are chosen so that fixed 0.5 ms explicit
// steps are stable on BRAVER's light shanks (effective foot mass down to ~0.06 kg).
struct ContactConfig {
  bool enabled = true;
  double stiffness = 1e7;     // E, Pa: effective plane-strain modulus of foot and ground (assumed;
                              // ~0.8 mm penetration under half of BRAVER's weight)
  double dissipation = 1.0;   // c, s/m: Hunt-Crossley dissipation (assumed)
  double friction = 0.8;      // mu (static = dynamic), braver.md's assumed ground friction
  double tangential_stiffness = 2e4;  // k_t, N/m (assumed: 0.5 mm of stick for 10 N)
  double tangential_damping = 30.0;   // d_t, N s/m (assumed)
};

// The physics engine that simulates the plant (plants/plant_simulation.h).
enum class PlantEngine {
  kSimbody,  // SimbodyPlant: Hunt-Crossley contact with an elastic friction anchor (ContactConfig)
  kMujoco,   // MujocoPlant: MuJoCo 2.2.2's soft constraint contact (MujocoContactConfig)
};

// MuJoCo's contact between each foot sphere and the ground plane (condim 3: normal and two
// tangential directions, no torsional or rolling friction). Friction mu is
// ContactConfig::friction (0.8), the same on both engines. The constraint's reference
// acceleration is
//   a_ref = -b v - k r,  k = 1 / (d_max^2 timeconst^2 dampratio^2),  b = 2 / (d_max timeconst)
// for a penetration r (m) and its rate v; its impedance d(r) rises from solimp[0] at r = 0 to
// solimp[1] at r >= solimp[2] m (d = 1 would be a hard contact). At rest the penetration is
// about ((1 - d) / d) a0 / k, a0 the foot's acceleration the contact prevents (large on
// BRAVER's light shanks): MuJoCo's default time constant of 20 ms sinks the feet of the
// standing robot 3.1 mm, 5 ms 0.55 mm (measured: the drop of tests/plants/plant_simulation_test.cc), near the
// Simbody plant's 0.8 mm; 5 ms is 10 plant steps, above MuJoCo's stability floor of 2 steps.
struct MujocoContactConfig {
  double timeconst = 0.005;  // s, solref[0] (assumed, see above)
  double dampratio = 1.0;   // solref[1], 1 = critically damped
  double solimp[3] = {0.9, 0.95, 0.001};  // d_min, d_max, width (m)
  // true: elliptic cone |f_t| <= mu f_n, the Simbody plant's circular Coulomb bound. false:
  // MuJoCo's default pyramidal cone (4 edges): with it the robot fell after the 75 N forward
  // push of 0.1 s at t = 5, 5.05, 5.1 and 5.2 s (measured with `run walk --engine mujoco`); on
  // the elliptic cone it recovers at 5, 5.1 and 5.2 s.
  bool elliptic_cone = true;
};

// A cart on the ground (mass `mass`, sliding friction `friction` against the ground) pulled by
// a tension-only rope from a point at the back of the torso.
//   Rope: length L between the attachment points; tension T = k (L - L0) + b L_dot when
//   L > L0, clamped at >= 0 (a rope cannot push); T = 0 when L <= L0 (slack).
//   The cart moves in the horizontal plane z = `attachment_height` (its rope end), so its weight
//   is carried by the ground: normal force N = m g - T_z (>= 0), friction -mu N along the
//   velocity (regularized Coulomb below `transition_velocity`, FootContactModel::Friction).
//   At the start it stands on the ground straight behind the torso attachment point, at
//   horizontal distance `initial_distance` (default: so that the rope is exactly at rest length).
struct CartConfig {
  bool enabled = false;
  double mass = 7.0;          // kg (paper: a 7 kg load on a wheeled base)
  double friction = 0.1;      // rolling/sliding resistance coefficient (assumed: wheeled cart)
  double transition_velocity = 0.01;  // m/s (assumed)
  double rope_rest_length = 0.5;      // L0, m (assumed)
  double rope_stiffness = 2000.0;     // k, N/m (assumed: a stiff-ish rope with some stretch)
  double rope_damping = 20.0;         // b, N s/m (assumed)
  // Rope attachment on the torso, torso frame (m): back face of the assumed 0.20 m long torso,
  // at the height of the torso CoM (assumed).
  Eigen::Vector3d torso_attachment{-0.10, 0.0, 0.0635};
  double attachment_height = 0.15;  // m above the ground, rope end on the cart (assumed)
  double initial_distance = -1.0;   // m; < 0: rope exactly at rest length at the start
};

// A box welded on top of the torso during [start, start + duration] (s, plant time). Inside the
// window its mass is part of the torso body; at `start` it appears with the torso's velocity
// (no impact); at the end it is removed (it no longer interacts with anything). The window
// should not straddle the start of a simulation.
struct BoxConfig {
  bool enabled = false;
  double mass = 2.0;      // kg (paper: a 2 kg box on the "head")
  double start = 5.0;     // s
  double duration = 10.0;  // s (paper: "approximately 10 s")
  // Centre of the box in the torso frame (m): on top of the assumed 0.13 m high torso.
  Eigen::Vector3d center{0.0, 0.0, 0.19};
  Eigen::Vector3d size{0.12, 0.12, 0.12};  // m, edge lengths (solid box inertia)
};

// braver.md's nominal stance in BRAVER's joint order and sign conventions (rad): abad 0,
// hip -0.7, knee +1.3 on both legs. For PlantConfig::initial_joint_positions with braver.urdf.
inline Eigen::VectorXd BraverNominalStance() {
  Eigen::VectorXd q(6);
  q << 0.0, -0.7, 1.3, 0.0, -0.7, 1.3;
  return q;
}

struct PlantConfig {
  PlantEngine engine = PlantEngine::kSimbody;
  std::string urdf_path;    // empty: plants/models/braver.urdf
  bool gravity = true;
  double gravity_magnitude = 9.81;  // m/s^2 along -z
  Gantry gantry = Gantry::kNone;
  ContactConfig contact;         // enabled and friction apply to both engines, the rest to Simbody
  MujocoContactConfig mujoco;    // MuJoCo only
  CartConfig cart;
  BoxConfig box;
  IntegratorConfig integrator;
  // The ground (Simbody only; default flat z = 0) and how the simulated robot differs from its
  // URDF (Simbody only; the controller keeps the URDF): plants/terrain.h, plants/model_error.h.
  TerrainConfig terrain;
  ModelErrorConfig model_error;
  // Initial joint positions (rad or m, q order); empty: 0 clamped into each joint's limits.
  Eigen::VectorXd initial_joint_positions;
  // The torso starts level at x = y = 0, its origin at this height (m); < 0: the height at
  // which the lowest foot sphere just touches the ground (on a terrain: its highest point under
  // the feet). The gantries hold it at this pose.
  double initial_torso_height = -1.0;
};

// Checks the ranges of every field that is in use (InputError naming the field otherwise).
void ValidatePlantConfig(const PlantConfig& config);

// "simbody" | "mujoco" (the --engine flag); anything else is an InputError listing both.
PlantEngine ParsePlantEngine(const std::string& name);
const char* PlantEngineName(PlantEngine engine);  // "simbody" | "mujoco"

}  // namespace braver
