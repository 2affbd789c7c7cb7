#include "systems/estimators/builtin_observers.h"

#include <algorithm>
#include <limits>

#include "systems/estimators/low_lag_estimator.h"
#include "systems/estimators/proposed_estimator.h"

namespace braver {
namespace {

// The front end of eqs. 2-17 sampled at the walk's period; the Kalman filter's gyro noise R
// follows the IMU's when that is larger (eq. 32's test); eq. 18's window and the low-lag tables
// follow the controller's gait cycle.
template <class Config>
Config FrontEnd(Config c, const ObserverSetup& s) {
  c.period_s = s.period_s;
  c.kf.gyro_noise = std::max(c.kf.gyro_noise, s.gyro_noise_stddev);
  c.gait_cycle_s = s.gait_cycle_s;
  return c;
}

}  // namespace

void RegisterBuiltinObservers(ObserverRegistry& r) {
  r.Add({.name = "proposed",
         .summary = "the paper's estimator: momentum-based ground forces, IMU acceleration, angular-acceleration KF, "
                    "moving average over a gait cycle (eqs. 2-18)",
         .params = {},
         .reads_imu = true,
         .health_port = "f_ext_health",
         .build = [](const ObserverSetup& s, const std::vector<double>&, const std::string& name) {
           DisturbanceEstimatorConfig c = FrontEnd(DisturbanceEstimatorConfig{}, s);
           c.moving_average = s.moving_average;
           return BuildDisturbanceEstimator(c, name);
         },
         .paper = true});
  r.Add({.name = "lowlag",
         .summary = "the low-lag estimator: the paper's front end (eqs. 2-17) with gait-synchronous noise cancellers "
                    "instead of the moving average (low_lag_estimator.h)",
         .params = {},
         .reads_imu = true,
         .health_port = "f_ext_health",
         .build = [](const ObserverSetup& s, const std::vector<double>&, const std::string& name) {
           return BuildLowLagEstimator(FrontEnd(LowLagEstimatorConfig{}, s), name);
         },
         .block_type = "LowLagObserver"});
  r.Add({.name = "gm",
         .summary = "the generalized-momentum baseline: a first-order centroidal momentum observer (Sec. I, IV)",
         .params = {{.name = "cutoff_hz",
                     .unit = "Hz",
                     .default_value = 10.0,
                     .min = 0.0,
                     .max = std::numeric_limits<double>::infinity(),
                     .doc = "cut-off of the observer's first-order response",
                     .min_exclusive = true}},
         .reads_imu = false,
         .health_port = "observer_health",
         .build = [](const ObserverSetup& s, const std::vector<double>& v, const std::string& name) {
           BaselineEstimatorConfig c;
           c.period_s = s.period_s;
           c.observer.cutoff_hz = v[0];
           return BuildBaselineEstimator(c, name);
         },
         .paper = true});
}

}  // namespace braver
