#pragma once
// RegisterControllerBlocks: the walking controller's block types for text specs. Parameters are
// the fields of each block's config struct (see controller_params.h), plus `period` (s, default
// 0.002) and, where the block needs the robot, `urdf` (default: the shipped BRAVER model):
//   RobotModel {urdf}, GaitScheduler {cycle_s, duty, start_s}, FootPlacement {k_v, ...},
//   SwingTrajectory {lift_height}, TrunkPlanner {com_height, kp_com, ...},
//   WholeBodyPlanner {kp_rot, ...}, KinWBC {..., max_step}, TorqueQP {w1, ..., solver: dense|ipopt},
//   JointFeedback {kp_stance, ..., urdf (effort limits)}.
#include "systems/framework/block_registry.h"

namespace braver {
void RegisterControllerBlocks(BlockRegistry& registry);
}
