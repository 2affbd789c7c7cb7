#pragma once
// Reading the controller blocks' configurations from text (a YAML map through Params): one
// function per config struct, shared by the controller YAML file (diagrams/controller_config_file)
// and the block factories of text specs (register_controller_blocks). Keys are the struct field
// names; keys not given keep the struct's current value.
#include "systems/controllers/controller_config.h"
#include "systems/framework/params.h"

namespace braver {

void ReadParams(const Params& p, GaitConfig* c);
void ReadParams(const Params& p, CommandLimitConfig* c);
void ReadParams(const Params& p, FootPlacementConfig* c);
void ReadParams(const Params& p, SwingLeadConfig* c);
void ReadParams(const Params& p, TrunkPlannerConfig* c);
void ReadParams(const Params& p, GroundEstimatorConfig* c);
void ReadParams(const Params& p, TaskGains* c);
void ReadParams(const Params& p, TorqueQpConfig* c);
void ReadParams(const Params& p, JointFeedbackConfig* c);
void ReadParams(const Params& p, SlipDetectorConfig* c);

}  // namespace braver
