#pragma once
// FaultSummary: the figures of a walking run that the robustness matrix adds to WalkSummary,
// from the run's log (columns of walk_loop.h). Figures after `settle_s` ignore the start-up.
//   torques_finite              every logged torque (tau_<joint>, and tau_applied_<joint> when
//                               the actuators are modelled) is finite in every row
//   max_torque_ratio            max over rows and joints of |tau_j| / tau_max,j (the controller's
//                               command against the URDF effort limit; <= 1 is within limits)
//   max_applied_torque_ratio    the same for what the actuators delivered, against the actuators'
//                               limit (f tau_max); 0 without an actuator model
//   base_est_bad_samples        samples the base state estimator held (non-finite inputs)
//   attitude_bad_samples        samples the attitude filter held (0 with --attitude exact)
//   observer_bad_samples        the first observer's count (the disturbance estimator's health)
//   base_est_vel_rms            m/s, RMS over rows after settle of |v_est - v| (torso origin, world)
//   height_above_ground_min     m, min after settle of the torso origin above the terrain
#include <string>

#include "diagrams/walk_loop.h"
#include "diagrams/walk_run.h"
#include "plants/terrain.h"
#include "systems/framework/context.h"

namespace braver {

struct FaultSummary {
  bool torques_finite = true;
  double max_torque_ratio = 0.0;
  double max_applied_torque_ratio = 0.0;
  long base_est_bad_samples = 0;
  long attitude_bad_samples = 0;
  long observer_bad_samples = 0;
  double base_est_vel_rms = 0.0;
  double height_above_ground_min = 0.0;
};

// `actuator_limit_fraction`: f of the run's ActuatorModelConfig (1 without one).
FaultSummary SummarizeFaults(const WalkLoop& loop, const Context& log_context, const Terrain& terrain,
                             double actuator_limit_fraction, double settle_s = 1.0);
// `json` (an object ending in "}\n") with the summary's fields added before its closing brace.
std::string AppendFaultSummary(const std::string& json, const FaultSummary& s);
// summary.json of a walking run as `braver run walk` and the Python module write it: the
// WalkSummary with the FaultSummary of its log (the run's terrain and actuator limit), without the
// push fields the command adds for pushes. `log_context`: the context of loop.log.
std::string WalkRunSummaryJson(const WalkOptions& o, const WalkLoop& loop, const Context& log_context,
                               const WalkSummary& summary);

}  // namespace braver
