#pragma once
// ImuReading: what the estimators read from the IMU. It is the IMU model's sample
// (systems/sensors/imu_sample.h): specific force (m/s^2, IMU frame), angular rate (rad/s, IMU
// frame), orientation (IMU frame to world); so an ImuModel output connects directly.
#include "systems/sensors/imu_sample.h"

namespace braver {
using ImuReading = ImuSample;
}
