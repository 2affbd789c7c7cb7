#pragma once
// CheckControllerConfig: validates a whole ControllerConfig before any block is built, so that a
// bad value read from a file is reported with the file's name and the key (the loader prefixes
// the file; see diagrams/controller_config_file.h) rather than later by a block that knows
// neither. The blocks' own checks are reused by constructing them (GaitScheduler, FootPlacement,
// TrunkPlanner, SwingTrajectory, KinWbc); the rest is checked here:
//   period_s          > 0 s, at most 0.1 s and an integer multiple of the diagram's base step
//   tasks             gains >= 0, damping > 0
//   trunk             gains >= 0, weights q1 >= 0
//   torque_qp         weights w1, w2, w_force, w_eps, w_eta > 0, mu > 0, fz_max > 0 N
//   joint_feedback    gains >= 0
// Throws InputError "<section>: <key> must be ..., got <value>".
#include "systems/controllers/controller_config.h"

namespace braver {

void CheckControllerConfig(const ControllerConfig& config, double base_step_s);

}  // namespace braver
