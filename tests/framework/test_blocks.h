#pragma once
// Small blocks for the framework's own tests (the framework layer cannot use primitives/).
#include <Eigen/Core>

#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver::test {

using Vec1 = Eigen::Matrix<double, 1, 1>;
using Vec3 = Eigen::Vector3d;

// y = u (direct feedthrough), optional period.
template <class T>
class Pass : public System {
 public:
  explicit Pass(std::string name, double period = 0.0) : System(std::move(name)) {
    u = DeclareInput<T>("u");
    y = DeclareOutput<T>("y", "", &Pass::Calc, {u.index});
    DeclarePeriod(period);
  }
  void Calc(const Context& c, T* out) const { *out = c.input(u); }
  InputPort<T> u;
  OutputPort<T> y;
};

// y = k * u with a default input.
class Scale : public System {
 public:
  Scale(std::string name, double k, std::optional<double> def = std::nullopt) : System(std::move(name)), k_(k) {
    u = DeclareInput<double>("u", "m", def);
    y = DeclareOutput<double>("y", "m", &Scale::Calc, {u.index});
  }
  void Calc(const Context& c, double* out) const { *out = k_ * c.input(u); }
  InputPort<double> u;
  OutputPort<double> y;

 private:
  double k_;
};

// y = t (time), at its period.
class Clock : public System {
 public:
  explicit Clock(std::string name, double period = 0.0) : System(std::move(name)) {
    y = DeclareOutput<double>("y", "s", &Clock::Calc, {});
    DeclarePeriod(period);
  }
  void Calc(const Context& c, double* out) const { *out = c.time(); }
  OutputPort<double> y;
};

// Discrete integrator x_{k+1} = x_k + u_k; y = x (no feedthrough). Breaks loops.
class Accumulate : public System {
 public:
  explicit Accumulate(std::string name, double period = 0.0) : System(std::move(name)) {
    u = DeclareInput<double>("u");
    x = DeclareState<double>("x", 0.0);
    y = DeclareOutput<double>("y", "", &Accumulate::Calc, {});
    DeclarePeriod(period);
  }
  void Calc(const Context& c, double* out) const { *out = c.state(x); }
  void Update(Context& c) const override { c.mutable_state(x) += c.input(u); }
  InputPort<double> u;
  StateIndex<double> x;
  OutputPort<double> y;
};

// y = t * (1, 1, ...), every base step.
template <int N>
class VectorClock : public System {
 public:
  explicit VectorClock(std::string name) : System(std::move(name)) {
    y = DeclareOutput<Eigen::Matrix<double, N, 1>>("y", "s", &VectorClock::Calc, {});
  }
  void Calc(const Context& c, Eigen::Matrix<double, N, 1>* out) const { out->setConstant(c.time()); }
  OutputPort<Eigen::Matrix<double, N, 1>> y;
};

// y = t at its period, counting its evaluations (a mutable counter the test reads).
class CountingClock : public System {
 public:
  CountingClock(std::string name, double period) : System(std::move(name)) {
    y = DeclareOutput<double>("y", "s", &CountingClock::Calc, {});
    DeclarePeriod(period);
  }
  void Calc(const Context& c, double* out) const {
    ++evaluations;
    *out = c.time();
  }
  OutputPort<double> y;
  mutable long evaluations = 0;
};

// Records the input seen at each of its samples into a preallocated buffer.
class Recorder : public System {
 public:
  Recorder(std::string name, double period, int capacity) : System(std::move(name)), capacity_(capacity) {
    u = DeclareInput<double>("u");
    seen = DeclareState<std::vector<double>>("seen", [capacity] {
      std::vector<double> v;
      v.reserve(capacity);
      return v;
    });
    DeclarePeriod(period);
  }
  void Update(Context& c) const override {
    auto& v = c.mutable_state(seen);
    if (static_cast<int>(v.size()) < capacity_) v.push_back(c.input(u));
  }
  InputPort<double> u;
  StateIndex<std::vector<double>> seen;

 private:
  int capacity_;
};

}  // namespace braver::test
