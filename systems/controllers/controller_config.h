#pragma once
// ControllerConfig: every gain, weight and gait parameter of the walking controller, with the
// shipped defaults (see diagrams/config/controller.yaml for the same values with comments).
#include <string>

#include "systems/controllers/command_rate_limiter.h"
#include "systems/controllers/foot_placement.h"
#include "systems/controllers/gait_scheduler.h"
#include "systems/controllers/ground_estimator.h"
#include "systems/controllers/joint_feedback.h"
#include "systems/controllers/slip_detector.h"
#include "systems/controllers/swing_trajectory.h"
#include "systems/controllers/torque_qp.h"
#include "systems/controllers/trunk_planner.h"
#include "systems/controllers/whole_body_planner.h"

namespace braver {

struct ControllerConfig {
  double period_s = 2e-3;        // 500 Hz
  CommandLimitConfig command_limit;  // acceleration limit on the velocity command
  GaitConfig gait;
  FootPlacementConfig foot_placement;
  double swing_height = 0.05;    // m, lift height of the swing foot
  SwingLeadConfig swing_lead;    // the swing's horizontal lead on long steps
  GroundEstimatorConfig ground;  // the ground plane the trunk height and the touch-down height follow
  TrunkPlannerConfig trunk;
  TaskGains tasks;
  double kinwbc_max_step = 0.3;  // rad, clamp of KinWBC's position correction
  TorqueQpConfig torque_qp;
  JointFeedbackConfig joint_feedback;
  SlipDetectorConfig slip;       // stance-foot slip latches the slippery-ground gains
};

}  // namespace braver
