#pragma once
// JointReading: what the estimators read from the joint encoders, the encoders' sample
// (systems/sensors/joint_sample.h): q (rad), qd (rad/s), 6 joints in q order.
#include "systems/sensors/joint_sample.h"

namespace braver {
using JointReading = JointSample;
}
