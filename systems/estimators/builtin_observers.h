#pragma once
// RegisterBuiltinObservers: the paper's observers and ours, as entries of the observer registry
// (observer_registry.h), in the order users see them:
//   proposed   the paper's estimator (Sec. II, eqs. 2-18; proposed_estimator.h), reads the IMU
//   lowlag     the low-lag estimator (eqs. 2-17 with gait-synchronous noise cancellers;
//              low_lag_estimator.h), reads the IMU
//   gm:f       the generalized-momentum baseline at cut-off f Hz (Sec. I, IV; default 10)
#include "systems/estimators/observer_registry.h"

namespace braver {

void RegisterBuiltinObservers(ObserverRegistry& registry);

}  // namespace braver
