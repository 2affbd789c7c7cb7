#pragma once
// Helpers for the controller tests: the BRAVER model, robot states with known kinematics, and a
// source block that outputs a test-owned value (so that a test can change a block's inputs
// between ticks).
#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "systems/model/plant_ports.h"
#include "systems/model/robot_model.h"
#include "systems/controllers/controller_types.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/framework/data_path.h"

namespace braver::test {

constexpr double kG = 9.81;
constexpr double kFootRadius = 0.022;
constexpr double kPeriod = 2e-3;  // the controllers' 500 Hz

inline const std::string& BraverUrdf() {
  static const std::string path = DataPath("plants/models/braver.urdf");
  return path;
}

// One model for the whole test binary (RobotModelBlock keeps a reference to its prototype).
inline const RobotModel& Prototype() {
  static const RobotModel model(BraverUrdf());
  return model;
}

// y = *value (no inputs, no state). The value lives in the test and may change between ticks.
template <class T>
class ValueSource final : public System {
 public:
  ValueSource(std::string name, const T* value, double period_s = 0.0) : System(std::move(name)), value_(value) {
    DeclarePeriod(period_s);
    y_ = DeclareOutput<T>("y", "", &ValueSource::Calc, {});
  }
  OutputPort<T> y() const { return y_; }

 private:
  void Calc(const Context&, T* out) const { *out = *value_; }
  const T* value_;
  OutputPort<T> y_;
};

// Torso orientation from roll, pitch, yaw (world-fixed x, y, z: R = Rz(yaw) Ry(pitch) Rx(roll)).
inline Eigen::Quaterniond Rpy(double roll, double pitch, double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

inline Vector6d NominalJoints() { return (Vector6d() << 0.0, -0.7, 1.3, 0.0, -0.7, 1.3).finished(); }

// A state: torso at `base_xy`, orientation `quat`, joints `joints`, its origin at the height that
// puts the lower foot sphere on the ground (z = radius); velocities v.
inline RobotState MakeState(const Vector6d& joints, const Eigen::Quaterniond& quat = Eigen::Quaterniond::Identity(),
                            const Vector12d& v = Vector12d::Zero(),
                            const Eigen::Vector2d& base_xy = Eigen::Vector2d::Zero()) {
  RobotState s;
  s.q.head<3>() << base_xy.x(), base_xy.y(), 0.0;
  s.q.segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
  s.q.tail<6>() = joints;
  s.v = v;
  static RobotModel m(BraverUrdf());  // scratch model (tests are single-threaded)
  const Eigen::VectorXd q = s.q, vv = s.v;
  m.Update(q, vv);
  s.q(2) = kFootRadius - std::min(m.foot_position(0).z(), m.foot_position(1).z());
  return s;
}

// A model updated at state s.
inline void UpdateModel(RobotModel* m, const RobotState& s) {
  const Eigen::VectorXd q = s.q, v = s.v;
  m->Update(q, v);
}

inline Eigen::Matrix3d Skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d S;
  S << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return S;
}

// exp of a rotation vector.
inline Eigen::Matrix3d ExpSo3(const Eigen::Vector3d& w) {
  const double a = w.norm();
  if (a < 1e-300) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

// Integrates a configuration q by a generalized displacement dq (v layout: world rotation
// vector, world translation of the torso origin, joints): q (+) dq.
inline Eigen::Matrix<double, 13, 1> Integrate(const Eigen::Matrix<double, 13, 1>& q, const Vector12d& dq) {
  Eigen::Matrix<double, 13, 1> out = q;
  out.head<3>() += dq.segment<3>(3);
  const Eigen::Quaterniond q0(q(3), q(4), q(5), q(6));
  const Eigen::Quaterniond q1(ExpSo3(dq.head<3>()) * q0.normalized().toRotationMatrix());
  out.segment<4>(3) << q1.w(), q1.x(), q1.y(), q1.z();
  out.tail<6>() += dq.tail<6>();
  return out;
}

}  // namespace braver::test
