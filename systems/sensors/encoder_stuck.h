#pragma once
// EncoderStuck: one joint's encoder stuck during a window (fault injection). Inside [start,
// start + duration) (s, sample time) joint j's reading (q_j rad and qd_j rad/s) repeats the last
// reading before the window; the other joints and every sample outside the window pass
// unchanged.
//
// State: the last reading of joint j taken outside the window (Update stores it each sample).
// Ports:
//   input  in   JointSample  the encoders' sample
//   output out  JointSample  the same with joint j held inside the window; feedthrough from `in`
#include <string>

#include <Eigen/Core>

#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/sensors/joint_sample.h"

namespace braver {

class EncoderStuck final : public System {
 public:
  // joint in [0, 6), start_s >= 0, duration_s >= 0, period_s > 0 (s). Throws InputError naming
  // the parameter.
  EncoderStuck(std::string name, int joint, double start_s, double duration_s, double period_s = 2e-3);
  std::string kind() const override { return "EncoderStuck"; }
  InputPort<JointSample> in() const { return in_; }
  OutputPort<JointSample> out() const { return out_; }
  bool Stuck(double t) const { return t >= start_ - 1e-9 && t < end_ - 1e-9; }

  void Initialize(Context& ctx) const override { ctx.mutable_state(held_).setConstant(kUnset); }
  void Update(Context& ctx) const override;

 private:
  static constexpr double kUnset = 1e300;  // no reading yet (a window at t = 0 passes the first)
  void Calc(const Context& c, JointSample* out) const;
  int joint_;
  double start_, end_;
  InputPort<JointSample> in_;
  OutputPort<JointSample> out_;
  StateIndex<Eigen::Vector2d> held_;  // q_j, qd_j
};

}  // namespace braver
