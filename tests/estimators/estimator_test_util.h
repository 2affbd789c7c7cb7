#pragma once
// Helpers for the estimator tests: small test-only blocks (robot model view, a joint PD,
// exact IMU and encoder readings from the plant's truth, a function source) and statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "systems/model/plant_ports.h"
#include "systems/model/robot_model.h"
#include "systems/controllers/controller_types.h"
#include "systems/controllers/robot_model_block.h"
#include "systems/estimators/imu_reading.h"
#include "systems/estimators/joint_reading.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver::test {

constexpr double kDt = 2e-3;  // s, the estimators' period
constexpr double kG = 9.81;
using V3 = Eigen::Vector3d;
using V6 = Eigen::Matrix<double, 6, 1>;

// The robot model at the input state (what systems/controllers' RobotModelBlock does; that
// block lives in another library).
class ModelBlock final : public System {
 public:
  ModelBlock(std::string name, const RobotModel& prototype) : System(std::move(name)), prototype_(prototype) {
    DeclarePeriod(kDt);
    state_ = DeclareInput<RobotState>("state");
    model_ = DeclareOutput<ModelView>("model", "", &ModelBlock::Calc, {state_.index});
    scratch_ = DeclareScratch<Scratch>("model", [this] {
      return Scratch{RobotModel(prototype_.urdf()), Eigen::VectorXd::Zero(13), Eigen::VectorXd::Zero(12)};
    });
  }
  InputPort<RobotState> state() const { return state_; }
  OutputPort<ModelView> model() const { return model_; }

 private:
  struct Scratch {
    RobotModel model;
    Eigen::VectorXd q, v;
  };
  void Calc(const Context& ctx, ModelView* out) const {
    Scratch& s = ctx.scratch(scratch_);
    s.q = ctx.input(state_).q;
    s.v = ctx.input(state_).v;
    s.model.Update(s.q, s.v);
    out->model = &s.model;
  }
  const RobotModel& prototype_;
  InputPort<RobotState> state_;
  OutputPort<ModelView> model_;
  StateIndex<Scratch> scratch_;
};

// Joint PD written for the tests: tau = kp (q_d(t) - q) + kd (q_d_dot(t) - q_dot), with
// q_d(t) = q0 + amplitude sin(2 pi f t) per joint, clamped to BRAVER's effort limit (40 N m) so
// that the commanded torque is the one the plant applies.
class JointPd final : public System {
 public:
  JointPd(std::string name, const V6& q0, double kp, double kd, const V6& amplitude = V6::Zero(),
          double frequency_hz = 0.0)
      : System(std::move(name)), q0_(q0), amp_(amplitude), f_(frequency_hz), kp_(kp), kd_(kd) {
    DeclarePeriod(kDt);
    state_ = DeclareInput<RobotState>("state");
    tau_ = DeclareOutput<V6>("tau", "N m", &JointPd::Calc, {state_.index});
  }
  // q_d(t) = target(t), q_d_dot = 0.
  JointPd(std::string name, std::function<V6(double)> target, double kp, double kd)
      : JointPd(std::move(name), V6(V6::Zero()), kp, kd) {
    target_ = std::move(target);
  }
  InputPort<RobotState> state() const { return state_; }
  OutputPort<V6> tau() const { return tau_; }

 private:
  void Calc(const Context& ctx, V6* out) const {
    const RobotState& x = ctx.input(state_);
    const double w = 2.0 * M_PI * f_;
    const V6 qd = target_ ? target_(ctx.time()) : V6(q0_ + amp_ * std::sin(w * ctx.time()));
    const V6 qd_dot = target_ ? V6::Zero() : V6(amp_ * w * std::cos(w * ctx.time()));
    *out = (kp_ * (qd - x.q.tail<6>()) + kd_ * (qd_dot - x.v.tail<6>())).cwiseMax(-40.0).cwiseMin(40.0);
  }
  V6 q0_, amp_;
  double f_, kp_, kd_;
  std::function<V6(double)> target_;
  InputPort<RobotState> state_;
  OutputPort<V6> tau_;
};

// The IMU reading an ideal IMU at the torso origin gives: f = R' (a - g), omega_b = R' omega,
// R; optionally with white gyro and accelerometer noise N(0, stddev^2) per axis (seeded, drawn
// in Update).
class ExactImu final : public System {
 public:
  ExactImu(std::string name, double gyro_stddev = 0.0, double accel_stddev = 0.0, unsigned seed = 1)
      : System(std::move(name)), stddev_(gyro_stddev), accel_stddev_(accel_stddev), seed_(seed) {
    DeclarePeriod(kDt);
    torso_ = DeclareInput<TorsoMotion>("torso");
    imu_ = DeclareOutput<ImuReading>("imu", "", &ExactImu::Calc, {torso_.index});
    noise_ = DeclareState<Noise>("noise", [seed] { return Noise{std::mt19937(seed), V3::Zero(), V3::Zero()}; });
  }
  InputPort<TorsoMotion> torso() const { return torso_; }
  OutputPort<ImuReading> imu() const { return imu_; }
  void Initialize(Context& ctx) const override {
    ctx.mutable_state(noise_) = Noise{std::mt19937(seed_), V3::Zero(), V3::Zero()};
  }
  void Update(Context& ctx) const override {
    Noise& n = ctx.mutable_state(noise_);
    std::normal_distribution<double> d(0.0, 1.0);
    for (int i = 0; i < 3; ++i) n.gyro[i] = stddev_ * d(n.gen);
    for (int i = 0; i < 3; ++i) n.accel[i] = accel_stddev_ * d(n.gen);
  }

 private:
  struct Noise {
    std::mt19937 gen;
    V3 gyro, accel;
  };
  void Calc(const Context& ctx, ImuReading* out) const {
    const TorsoMotion& t = ctx.input(torso_);
    out->rotation = t.rotation;
    out->specific_force = t.rotation.transpose() * (t.linear_acceleration - V3(0, 0, -kG)) + ctx.state(noise_).accel;
    out->angular_rate = t.rotation.transpose() * t.angular_velocity + ctx.state(noise_).gyro;
  }
  double stddev_, accel_stddev_;
  unsigned seed_;
  InputPort<TorsoMotion> torso_;
  OutputPort<ImuReading> imu_;
  StateIndex<Noise> noise_;
};

// Exact encoder readings from the true state.
class Encoders final : public System {
 public:
  explicit Encoders(std::string name) : System(std::move(name)) {
    DeclarePeriod(kDt);
    state_ = DeclareInput<RobotState>("state");
    joints_ = DeclareOutput<JointReading>("joints", "", &Encoders::Calc, {state_.index});
  }
  InputPort<RobotState> state() const { return state_; }
  OutputPort<JointReading> joints() const { return joints_; }

 private:
  void Calc(const Context& ctx, JointReading* out) const {
    out->q = ctx.input(state_).q.tail<6>();
    out->qd = ctx.input(state_).v.tail<6>();
  }
  InputPort<RobotState> state_;
  OutputPort<JointReading> joints_;
};

// y(t) = f(t) (any value type).
template <class T>
class FunctionSource final : public System {
 public:
  FunctionSource(std::string name, std::function<T(double)> f, double period_s = kDt)
      : System(std::move(name)), f_(std::move(f)) {
    DeclarePeriod(period_s);
    y_ = DeclareOutput<T>("y", "", &FunctionSource::Calc, {}, f_(0.0));
  }
  OutputPort<T> y() const { return y_; }

 private:
  void Calc(const Context& ctx, T* out) const { *out = f_(ctx.time()); }
  std::function<T(double)> f_;
  OutputPort<T> y_;
};

inline GaitState Standing() {
  GaitState g;
  g.stance[0] = g.stance[1] = true;
  g.stance_progress[0] = g.stance_progress[1] = 0.5;
  g.walking = false;
  return g;
}

inline GaitState Flying() {
  GaitState g;
  g.stance[0] = g.stance[1] = false;
  g.stance_progress[0] = g.stance_progress[1] = 1.0;
  return g;
}

inline V6 NominalStance() {
  V6 q;
  q << 0.0, -0.7, 1.3, 0.0, -0.7, 1.3;
  return q;
}

// Root mean square of the norms of a list of errors.
template <class V>
double Rms(const std::vector<V>& errors) {
  double s = 0.0;
  for (const V& e : errors) s += e.squaredNorm();
  return errors.empty() ? 0.0 : std::sqrt(s / static_cast<double>(errors.size()));
}

// Prints a measured number so that it shows in the test log.
inline void Report(const std::string& what, double value) {
  std::printf("[ measured ] %s = %.4g\n", what.c_str(), value);
  ::testing::Test::RecordProperty(what, std::to_string(value));
}

}  // namespace braver::test
