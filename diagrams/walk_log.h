#pragma once
// WireWalkLog: the closed loop's log (log.csv of `run walk`), every column group in the order
// the CSV has it, connected to the blocks that produce it:
//   base (base_x..base_vz), joints (q_<joint>, qd_<joint>), grf (true contact forces), tau,
//   feet, com_des, gait (phases, planned contacts), com, cart (with the cart), box (with the box),
//   disturbance (dist_fx..dist_tz: what the disturbance source applies), and with sensors:
//   ext_true (the true external wrench about the CoM), per observer f_ext_<name>_{x,y,z},
//   tau_ext_<name>_{x,y,z} and <name>_{valid,bad_samples,singular}, the first observer's
//   ground reaction estimates grf_est_* (when it has a `forces` output), and the base state
//   estimate base_est_{x,y,z,vx,vy,vz,roll,pitch,yaw,wx,wy,wz}.
// Channels the sensing wires itself (imu, health_attitude, attitude_bias, health_base) and the
// actuators' tau_applied are added before these by BuildWalkLoop.
#include <string>
#include <vector>

#include "diagrams/walk_telemetry.h"
#include "plants/braver_plant.h"
#include "plants/disturbance_source.h"
#include "systems/estimators/base_state_estimator.h"
#include "systems/estimators/estimator_health.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/log_sink.h"

namespace braver {

// One observer as the log sees it.
struct WalkLogObserver {
  std::string name;          // log name: f_ext_<name>_x, ...
  const System* system;      // its diagram (owned by the builder)
  std::string health_port;   // its EstimatorHealth output
};

struct WalkLogSources {
  const BraverPlant* plant = nullptr;
  const System* controller = nullptr;  // outputs tau, body, gait
  const WalkTelemetry* telemetry = nullptr;
  const DisturbanceSource* disturbance = nullptr;
  std::vector<std::string> joint_names;  // the controller's joint order
  bool cart = false, box = false;        // the props the plant carries
  // Empty and null without sensors (the bare loop of Fig. 2).
  std::vector<WalkLogObserver> observers;
  const BaseStateEstimator* base = nullptr;
  double period_s = 2e-3;  // T, s: of the state-estimate adapters
};

void WireWalkLog(DiagramBuilder& b, LogSink& log, const WalkLogSources& s);

}  // namespace braver
