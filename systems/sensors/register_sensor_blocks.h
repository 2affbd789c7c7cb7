#pragma once
// RegisterSensorBlocks: the sensor blocks a text spec can name.
//   ImuModel       period (s, 0.002), gyro_noise_stddev (rad/s), accel_noise_stddev (m/s^2),
//                  gyro_bias (rad/s), accel_bias (m/s^2) (each a number or a list of 3, default 0),
//                  gravity (m/s^2, 9.81), seed (integer, 0)
//   JointEncoders  period (s, 0.002), position_noise_stddev (rad), velocity_noise_stddev (rad/s)
//                  (each a number or a list of 6, default 0), counts_per_revolution (0: none),
//                  seed (integer, 0)
#include "systems/framework/block_registry.h"

namespace braver {
void RegisterSensorBlocks(BlockRegistry& registry);
}
