#pragma once
// The plant with its sensors: BraverPlant -> ImuModel (torso motion) and JointEncoders (state),
// PlantTelemetry (true state and contact forces as the standard log columns) and a LogSink;
// optionally a JointPdHold closing the loop from the encoders to the joint torques (the drop
// scenario). `braver graph plant` draws it without the hold, `braver graph drop` with it.
//
// Log columns (DIR/log.csv of `braver run drop`):
//   t; base_x y z, roll pitch yaw, base_vx vy vz; q_<joint>, qd_<joint> (URDF joint names);
//   grf_left_x y z, grf_right_x y z (true contact forces, N, world);
//   imu_fx fy fz (m/s^2), imu_wx wy wz (rad/s) (IMU frame), imu_qw qx qy qz (torso to world);
//   enc_q_<joint> (rad), enc_qd_<joint> (rad/s) (the encoder readings);
//   tau_<joint> (N m, the hold's command; only with the hold).
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "diagrams/joint_pd_hold.h"
#include "plants/braver_plant.h"
#include "systems/framework/context.h"
#include "systems/framework/diagram.h"
#include "systems/framework/log_sink.h"
#include "systems/sensors/imu_model.h"
#include "systems/sensors/joint_encoders.h"

namespace braver {

struct PlantDiagramOptions {
  PlantConfig plant;  // initial_joint_positions empty: BRAVER's nominal stance
  ImuConfig imu;
  JointEncodersConfig encoders;
  bool hold_stance = false;  // add the JointPdHold: encoders.sample -> hold -> plant.tau
  JointPdHoldConfig hold;
  double period_s = 2e-3;        // plant, telemetry and log period
  double log_duration_s = 10.0;  // the log holds this long a run
};

struct PlantDiagram {
  std::unique_ptr<Diagram> diagram;
  // Owned by the diagram:
  const BraverPlant* plant = nullptr;
  const ImuModel* imu = nullptr;
  const JointEncoders* encoders = nullptr;
  const JointPdHold* hold = nullptr;  // nullptr without the hold
  const LogSink* log = nullptr;
};

PlantDiagram BuildPlantDiagram(const PlantDiagramOptions& options = {});

// The drop scenario: BRAVER on the vertical gantry (Gantry::kVerticalOnly: free in z, the
// orientation and x, y held), the legs held in the nominal stance by the PD, the lowest foot
// `clearance_m` above the ground at t = 0.
struct DropOptions {
  PlantEngine engine = PlantEngine::kSimbody;
  std::string urdf_path;     // empty: plants/models/braver.urdf
  double duration_s = 3.0;   // s
  double clearance_m = 0.02;  // m, the torso starts this much higher than standing
  JointPdHoldConfig hold;
};
PlantDiagramOptions DropPlantOptions(const DropOptions& options);

// The figures of a drop, from the plant diagram's log, over its last `window_s`:
//   contact_force_sum  mean over the window of the sum of both feet's true contact forces (N, world)
//   relative_error     |contact_force_sum_z - m g| / (m g)
//   settled            over the window: the torso height varies by < 1 mm, |base_vz| < 0.01 m/s,
//                      and both feet carry load in every sample
struct DropSummary {
  std::string engine = "simbody";      // the plant's physics engine (set by the caller): simbody | mujoco
  double duration_s = 0.0;             // s, simulated
  double initial_torso_height_m = 0.0;
  double final_torso_height_m = 0.0;
  double mass_kg = 0.0;                // whole robot
  double weight_n = 0.0;               // m g
  double window_s = 0.5;
  Eigen::Vector3d contact_force_sum_n = Eigen::Vector3d::Zero();
  double relative_error = 0.0;
  double height_range_m = 0.0;         // max - min torso height over the window
  double max_abs_vz = 0.0;             // m/s, over the window
  bool settled = false;
  bool fell = false;                   // the run was stopped (set by the caller)
  std::string reason;                  // why ("" if it ran to the end)
  double wall_time_s = 0.0;
  double realtime_factor = 0.0;        // simulated s per wall s
};
DropSummary SummarizeDrop(const LogSink& log, const Context& log_context, double mass_kg, double gravity,
                          double window_s = 0.5);
std::string ToJson(const DropSummary& s);

}  // namespace braver
