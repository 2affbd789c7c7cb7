#pragma once
// PushRecovery: how a walking run answered a push, from its log.
//   peak_dv:   largest |v(t) - v0| of the torso velocity along the push axis in the 0.5 s after
//              the push starts, v0 the mean velocity over the gait cycle before the push (m/s)
//   recovery:  the time after the end of the push from which, for at least `hold_s`, the
//              velocity averaged over one gait cycle (0.4 s, trailing) is within `tol_v` of the
//              command along that axis and |pitch| (and |roll|) stay within `tol_angle` (s);
//              -1 if it never recovers within the log.
#include <string>

#include "systems/framework/context.h"
#include "systems/framework/log_sink.h"

namespace braver {

struct PushRecovery {
  double peak_dv = 0.0;      // m/s
  double recovery_s = -1.0;  // s after the end of the push
};

PushRecovery AnalyzePush(const LogSink& log, const Context& ctx, char axis, double start_s, double duration_s,
                         double commanded_velocity, double tol_v = 0.1, double tol_angle = 0.05, double hold_s = 1.0,
                         double cycle_s = 0.4);

}  // namespace braver
