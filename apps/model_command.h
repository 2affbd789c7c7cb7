#pragma once
// `braver model`: the controller-side robot model (systems/model/robot_model.h) evaluated at one state,
// printed as one JSON object, for checking the dynamics against another engine or tool.
//
//   braver model --random SEED --json [--urdf FILE]   a seeded random state
//   braver model --state FILE --json [--urdf FILE]    the state in FILE: {"q": [...], "v": [...]}
//
// Fields (world frame, SI units, numbers printed with %.17g so they read back exactly):
//   urdf         the model file
//   q (7 + n)    torso position (m), torso quaternion w x y z (torso to world), n joint angles (rad)
//   v (6 + n)    torso angular velocity (rad/s, world), linear velocity of the torso origin
//                (m/s, world), n joint rates (rad/s)
//   joint_names  the n URDF joint names in q order
//   mass         total mass (kg)
//   M            mass matrix (6 + n) x (6 + n), row-major nested lists, for v above
//   h            bias forces C(q, v) v + g(q) (6 + n), gravity 9.81 m/s^2 along -z
//   com, J_com   centre of mass (3) and its Jacobian (3 x (6 + n)): c_dot = J_com v
//   p_left_foot, p_right_foot         foot sphere centres (3)
//   J_left_foot, J_right_foot         their Jacobians (3 x (6 + n)): p_dot = J v
//   Jdotv_left_foot, Jdotv_right_foot J_dot v (3): p_ddot = J v_dot + J_dot v
//   foot_links   the URDF links carrying the left and right foot spheres
// --random SEED: base position x, y uniform in [-1, 1] m and z in [0, 1] m, a uniformly random
// unit quaternion (Shoemake), joint angles uniform within the URDF limits ([-pi, pi] where a
// joint has none), every velocity uniform in [-1, 1]; from std::mt19937_64(SEED) with our own
// uniform transform, so the state is the same on every standard library.
// --state FILE: JSON (or YAML) with numeric lists "q" (7 + n) and "v" (6 + n); other fields are
// ignored, so a --random output reads back as its own state. The quaternion must be unit
// (|norm - 1| <= 1e-9). A missing or malformed file, a wrong length or a non-finite entry is an
// InputError (exit status 2) naming the file, the field and the expected length.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace braver {

class RobotModel;

int ModelCommand(const std::vector<std::string>& args);
// The state in `text` (the contents of `file`, named in errors) for `model`. Throws InputError.
void ReadModelState(const RobotModel& model, const std::string& text, const std::string& file, Eigen::VectorXd* q,
                    Eigen::VectorXd* v);
// Throws InputError (naming `file`) when M, h, the CoM or a foot's Jacobian or J_dot v evaluated
// at the model's current state has a non-finite entry (a finite state whose entries are too
// large), so that braver model never prints nan or inf.
void CheckModelFinite(const RobotModel& model, const std::string& file);

}  // namespace braver
