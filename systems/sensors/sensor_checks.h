#pragma once
// Parameter checks of the sensor blocks. Each throws braver::InputError naming the block (kind
// and name), the parameter, what was expected and what was given, e.g.
//   "ImuModel 'imu': parameter 'gyro_noise_stddev' must have finite components >= 0 rad/s,
//    got [0.1, -1, 0]"
#include <Eigen/Core>
#include <string>

#include "systems/framework/system.h"

namespace braver {

[[noreturn]] void ThrowSensorParameterError(const System& block, const std::string& key,
                                            const std::string& expected, const std::string& got);
std::string FormatSensorValue(const Eigen::Ref<const Eigen::VectorXd>& v);

// Every component finite (and >= 0 when `non_negative`).
void CheckSensorVector(const System& block, const std::string& key,
                       const Eigen::Ref<const Eigen::VectorXd>& v, bool non_negative,
                       const std::string& unit);
// A sample period: finite and >= 0 s (0: every base step of the simulator).
void CheckSensorPeriod(const System& block, double period_s);

}  // namespace braver
