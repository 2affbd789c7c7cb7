#pragma once
// Small helpers shared by the estimator blocks: finiteness checks of their inputs (a NaN or an
// Inf in a sample makes a block hold its output, see EstimatorHealth), the rotation vector of
// an attitude increment, the contact trust of a leg from the gait phase, and a leg's 3 x 3
// joint block of its foot Jacobian. None of them allocates.
#include <Eigen/Core>

#include "systems/model/robot_model.h"
#include "systems/common/gait_state.h"
#include "systems/common/robot_dimensions.h"
#include "systems/estimators/imu_reading.h"
#include "systems/estimators/joint_reading.h"

namespace braver {

// Every quantity of the model an estimator reads (q, v, M, h, feet, CoM, inertia, momentum) is
// finite. A null model counts as not finite.
bool ModelIsFinite(const RobotModel* model);
bool ImuIsFinite(const ImuReading& imu);
bool JointsAreFinite(const JointReading& joints);

// The rotation vector (axis times angle, rad) of a rotation matrix: log(R) as a 3-vector.
Eigen::Vector3d RotationVector(const Eigen::Matrix3d& rotation);

// Contact trust of leg `leg` in [0, 1] from the planned gait: 0 in swing; in stance it ramps
// linearly from 0 at touch-down to 1 after the fraction `window` of the stance phase, and back
// to 0 over the last `window` before lift-off. Standing (walking = false) on a stance leg: 1.
// window <= 0: 1 throughout stance.
double ContactTrust(const GaitState& gait, int leg, double window);

// S_leg,i J_i' of eq. 7: the transpose of the columns of foot i's Jacobian (3 x nv) that belong
// to leg i's joints (generalized velocities 6 + 3 i .. 8 + 3 i). nv must be 12.
// at_contact_point = false: the Jacobian of the foot sphere's centre (RobotModel's). true: of
// the sphere's lowest point, where the ground force acts on flat ground (centre - radius z):
// each revolute joint j of the leg adds a_j x (-radius z) to its column (a_j its axis in world,
// from the URDF chain at the model's q). Without it a tangential force F_t looks like a force
// of F_t (1 + radius / leg length) to the abad joint (~6 % on BRAVER).
Eigen::Matrix3d LegJacobianTranspose(const RobotModel& model, int leg, bool at_contact_point = false);

}  // namespace braver
