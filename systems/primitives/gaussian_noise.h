#pragma once
// GaussianNoise<N>: additive white Gaussian noise, y_k = u_k + n_k, n_k,i ~ N(0, stddev_i^2)
// independent across components and samples.
//
// The random stream lives in the Context (state "noise": a NormalSampler seeded with `seed` and
// the current sample n_k), so a fresh Context, or Initialize(), with the same seed repeats the
// run exactly, and runs in several Contexts are independent of each other. n_0 is drawn when the
// state is made (and again by Initialize); Update draws n_{k+1}; the output only reads it.
// Two blocks given the same seed draw the same numbers: give each its own seed.
// The numbers are the same on every standard library (see NormalSampler); no allocation per tick.
//
// Ports:
//   input  u  Vector<N>  the clean signal (any unit)
//   output y  Vector<N>  u plus noise, same unit; direct feedthrough from u
// Parameters: stddev (per component, >= 0, unit of u), seed (uint64), period (s, >= 0).
#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/primitives/normal_sampler.h"
#include "systems/primitives/parameter_checks.h"

namespace braver {

template <int N>
class GaussianNoise final : public System {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  struct Noise {
    static constexpr const char* kTypeName = "GaussianNoise::Noise";
    NormalSampler sampler;
    Vec n = Vec::Zero();  // the current sample n_k
  };

  GaussianNoise(std::string name, double stddev, std::uint64_t seed, double period_s = 0.0)
      : GaussianNoise(std::move(name), Vec::Constant(stddev), seed, period_s) {}
  GaussianNoise(std::string name, const Vec& stddev, std::uint64_t seed, double period_s = 0.0)
      : System(std::move(name)), stddev_(stddev), seed_(seed) {
    CheckNonNegative(*this, "stddev", stddev_);
    CheckPeriod(*this, period_s, false);
    DeclarePeriod(period_s);
    u_ = DeclareInput<Vec>("u");
    y_ = DeclareOutput<Vec>("y", "", &GaussianNoise::CalcY, {u_.index}, Vec::Zero());
    noise_ = DeclareState<Noise>("noise", [this] { return FirstSample(); });
  }

  std::string kind() const override { return "GaussianNoise<" + std::to_string(N) + ">"; }
  InputPort<Vec> u() const { return u_; }
  OutputPort<Vec> y() const { return y_; }
  const Vec& stddev() const { return stddev_; }
  std::uint64_t seed() const { return seed_; }

  void Initialize(Context& ctx) const override { ctx.mutable_state(noise_) = FirstSample(); }
  void Update(Context& ctx) const override { Draw(&ctx.mutable_state(noise_)); }

 private:
  Noise FirstSample() const {
    Noise s{NormalSampler(seed_)};
    Draw(&s);
    return s;
  }
  void Draw(Noise* s) const {
    for (int i = 0; i < N; ++i) s->n[i] = stddev_[i] * s->sampler.Next();
  }
  void CalcY(const Context& ctx, Vec* y) const { *y = ctx.input(u_) + ctx.state(noise_).n; }

  Vec stddev_;
  std::uint64_t seed_;
  InputPort<Vec> u_;
  OutputPort<Vec> y_;
  StateIndex<Noise> noise_;
};

extern template class GaussianNoise<1>;
extern template class GaussianNoise<2>;
extern template class GaussianNoise<3>;
extern template class GaussianNoise<6>;
extern template class GaussianNoise<12>;

}  // namespace braver
