#pragma once
// CommandRateLimiter: the controller's acceleration limit on the commanded horizontal velocity
// v_d = (vx, vy) (world, m/s); the yaw rate passes unchanged. At each tick k (period T):
//   v_k = clamp(u_k, v_{k-1} - a T, v_{k-1} + a T)      per axis, a = accel (m/s^2)
//   v_0 = clamp(u_0, -step_max, step_max)              the first tick, from standing
// so a command within a T of the last output passes through exactly (bit for bit), and a step
// from standing up to step_max is taken at once (0.3 m/s: measured to start well from rest; starting at 0.5 then ramping to 0.8 fell).
// Why: a speed step of 0.8 m/s from standing overshot (1.07 m/s mean) and fell at 2.1 s; the
// same speed reached by a 2.5 s ramp walked 20 s (measured, README `run walk`).
//
// Ports: input in Vector<3> (vx, vy m/s world; yaw rate rad/s; default zero); output out Vector<3>, the same
// with vx, vy limited; feedthrough from `in`.
#include <string>

#include <Eigen/Core>

#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

struct CommandLimitConfig {
  double accel = 0.3;     // m/s^2, largest change of the commanded vx, vy per second
  double step_max = 0.3;  // m/s, largest |vx|, |vy| taken at once at the first tick
};

class CommandRateLimiter final : public System {
 public:
  // accel > 0, step_max >= 0, period_s > 0. Throws InputError naming the parameter.
  CommandRateLimiter(std::string name, const CommandLimitConfig& c, double period_s);
  std::string kind() const override { return "CommandRateLimiter"; }
  InputPort<Eigen::Vector3d> in() const { return in_; }
  OutputPort<Eigen::Vector3d> out() const { return out_; }
  void Update(Context& ctx) const override;

 private:
  struct Memory {
    bool started = false;
    Eigen::Vector3d last = Eigen::Vector3d::Zero();
  };
  void Calc(const Context& ctx, Eigen::Vector3d* out) const;
  CommandLimitConfig c_;
  double period_;
  InputPort<Eigen::Vector3d> in_;
  OutputPort<Eigen::Vector3d> out_;
  StateIndex<Memory> memory_;
};

}  // namespace braver
