#pragma once
// WalkTelemetry: turns the closed loop's struct-valued ports into the flat vectors the log
// records (the log column groups of the walking scenarios).
//   base    Vector<9>   base_x y z (m), roll pitch yaw (rad, ZYX of the torso), base_vx vy vz (m/s, world)
//   joints  Vector<12>  q_<joint> (rad), qd_<joint> (rad/s)
//   grf     Vector<6>   grf_left_x y z, grf_right_x y z (N, world, true contact forces)
//   com_des Vector<3>   com_des_x y z (m)
//   feet    Vector<6>   foot_left_x y z, foot_right_x y z (m, world, lowest point of each foot sphere)
//   gait_flags Vector<4>   phase_left, phase_right ([0, 1)), contact_left, contact_right (planned, 0/1)
//   com     Vector<3>   com_x y z (m, world, the robot's true CoM, without props)
//   cart    Vector<4>   cart_x y z (m, world, the rope end on the cart), rope_tension (N)
//   box     Vector<1>   box_attached (0/1)
#include <string>

#include "systems/controllers/controller_types.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

// Roll, pitch, yaw (ZYX Euler angles, rad) of a quaternion w x y z.
Eigen::Vector3d RollPitchYaw(double w, double x, double y, double z);

class WalkTelemetry final : public System {
 public:
  WalkTelemetry(std::string name, double period_s);
  std::string kind() const override { return "WalkTelemetry"; }
  InputPort<RobotState> state() const { return state_; }
  InputPort<ContactTruth> contact() const { return contact_; }
  InputPort<BodyReference> body() const { return body_; }
  InputPort<GaitState> gait() const { return gait_; }
  InputPort<PlantStateView> plant_state() const { return plant_state_; }
  OutputPort<Eigen::Matrix<double, 6, 1>> feet() const { return feet_; }
  OutputPort<Eigen::Matrix<double, 9, 1>> base() const { return base_; }
  OutputPort<Eigen::Matrix<double, 12, 1>> joints() const { return joints_; }
  OutputPort<Eigen::Matrix<double, 6, 1>> grf() const { return grf_; }
  OutputPort<Eigen::Vector3d> com_des() const { return com_des_; }
  OutputPort<Eigen::Vector4d> gait_flags() const { return gait_out_; }
  OutputPort<Eigen::Vector3d> com() const { return com_; }
  OutputPort<Eigen::Vector4d> cart() const { return cart_; }
  OutputPort<Eigen::Matrix<double, 1, 1>> box() const { return box_; }

 private:
  void CalcBase(const Context& c, Eigen::Matrix<double, 9, 1>* out) const;
  void CalcJoints(const Context& c, Eigen::Matrix<double, 12, 1>* out) const;
  void CalcGrf(const Context& c, Eigen::Matrix<double, 6, 1>* out) const { *out = c.input(contact_).forces; }
  void CalcComDes(const Context& c, Eigen::Vector3d* out) const { *out = c.input(body_).com; }
  void CalcGait(const Context& c, Eigen::Vector4d* out) const;
  void CalcFeet(const Context& c, Eigen::Matrix<double, 6, 1>* out) const;
  void CalcCom(const Context& c, Eigen::Vector3d* out) const { *out = c.input(plant_state_).state->com_position; }
  void CalcCart(const Context& c, Eigen::Vector4d* out) const;
  void CalcBox(const Context& c, Eigen::Matrix<double, 1, 1>* out) const { (*out)[0] = c.input(plant_state_).state->box_attached; }
  InputPort<PlantStateView> plant_state_;
  OutputPort<Eigen::Matrix<double, 6, 1>> feet_;
  OutputPort<Eigen::Vector3d> com_;
  OutputPort<Eigen::Vector4d> cart_;
  OutputPort<Eigen::Matrix<double, 1, 1>> box_;

  InputPort<RobotState> state_;
  InputPort<ContactTruth> contact_;
  InputPort<BodyReference> body_;
  InputPort<GaitState> gait_;
  OutputPort<Eigen::Matrix<double, 9, 1>> base_;
  OutputPort<Eigen::Matrix<double, 12, 1>> joints_;
  OutputPort<Eigen::Matrix<double, 6, 1>> grf_;
  OutputPort<Eigen::Vector3d> com_des_;
  OutputPort<Eigen::Vector4d> gait_out_;
};

}  // namespace braver
