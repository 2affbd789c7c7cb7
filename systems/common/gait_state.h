#pragma once
// GaitState: the gait scheduler's output, per leg. A port type shared by the controllers (which
// make it) and the estimators (which read the planned contacts), so it lives below both.
#include "systems/common/robot_dimensions.h"

namespace braver {

struct GaitState {
  static constexpr const char* kTypeName = "GaitState";
  double phase[kNumLegs] = {0, 0};        // position in the leg's gait cycle, [0, 1)
  bool stance[kNumLegs] = {true, true};   // planned contact
  double stance_progress[kNumLegs] = {0.5, 0.5};  // [0, 1] through the stance phase (1 in swing)
  double swing_progress[kNumLegs] = {0, 0};   // [0, 1] through the swing phase (0 in stance)
  double swing_duration = 0.18;           // s
  double stance_duration = 0.22;          // s
  bool walking = false;                   // false during the initial standing period
  double start_in = 0.0;                  // s until the first lift-off (0 once walking)
  int first_leg = 1;                      // the leg that lifts off first (0 left, 1 right)
  double lateral_load = 0.0;              // N, the sensed lateral load while standing (heading frame, + left; 0 once walking)
};

}  // namespace braver
