#pragma once
// ActuatorModel: what stands between a controller's torque command and the joints: a transport
// delay of N samples, additive white torque noise and a torque limit (fault injection and
// robustness studies; the identity with the defaults).
//
//   tau_k = clamp(u_(k-N) + n_k, -f tau_max, f tau_max)   per joint, sample k of period T
//
// u the command (N m), N = delay_samples (0..kMaxDelay; u_(k-N) = 0 for k < N: nothing has
// arrived yet), n_k ~ N(0, noise_stddev^2) white per joint and sample, tau_max the nominal
// effort limits (N m, per joint), f = limit_fraction in (0, 1].
// With N >= 1 the output reads only the state (the last N commands, a ring buffer): no
// feedthrough. With N = 0 it reads u directly (feedthrough).
// Randomness: as ImuModel, the stream (NormalSampler seeded with `seed`) and the current draw
// are discrete state; Update draws n_(k+1) and stores u_k. A non-finite command propagates (the
// plant's divergence detector stops the run). No heap allocation per tick.
//
// Ports:
//   input  command  Vector<6>  u, N m (q order)
//   output tau      Vector<6>  what the joints receive, N m
#include <array>
#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/primitives/normal_sampler.h"

namespace braver {

struct ActuatorModelConfig {
  int delay_samples = 0;        // N, samples of period_s, in [0, kMaxDelay]
  double noise_stddev = 0.0;    // N m, >= 0
  double limit_fraction = 1.0;  // f, in (0, 1]
  double period_s = 2e-3;       // T, s
  std::uint64_t seed = 0;
  bool identity() const { return delay_samples == 0 && noise_stddev == 0.0 && limit_fraction == 1.0; }
};

class ActuatorModel final : public System {
 public:
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  static constexpr int kMaxDelay = 50;
  struct Line {
    static constexpr const char* kTypeName = "ActuatorModel::Line";
    std::array<Vector6, kMaxDelay> past;  // the last N commands, oldest at `head` (zeroed by Fresh)
    int head = 0;
    NormalSampler stream;
    Vector6 noise = Vector6::Zero();  // n_k, N m
  };

  // effort_limits: tau_max (N m, > 0 per joint). Throws InputError naming the parameter.
  ActuatorModel(std::string name, const ActuatorModelConfig& config, const Vector6& effort_limits);
  std::string kind() const override { return "ActuatorModel"; }
  const ActuatorModelConfig& config() const { return config_; }
  // f tau_max, N m.
  const Vector6& limits() const { return limits_; }

  InputPort<Vector6> command() const { return command_; }
  OutputPort<Vector6> tau() const { return tau_; }

  void Initialize(Context& ctx) const override { ctx.mutable_state(line_) = Fresh(); }
  void Update(Context& ctx) const override;

 private:
  Line Fresh() const;
  void Draw(Line* l) const;
  void CalcTau(const Context& ctx, Vector6* out) const;

  ActuatorModelConfig config_;
  Vector6 limits_;
  InputPort<Vector6> command_;
  OutputPort<Vector6> tau_;
  StateIndex<Line> line_;
};

}  // namespace braver
