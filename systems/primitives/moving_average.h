#pragma once
// MovingAverage<N>: moving-average filter, the paper's eq. 18,
//
//   Y(z) = (1/W) (1 - z^-W) / (1 - z^-1) X(z),
//
// i.e. per component, at the block's k-th sample: y_k = (1/W) sum_{j=k-W+1..k} u_j, the mean of
// the last W = `window` inputs including the current one. The paper picks W so that W dt is a
// multiple of the gait cycle T. While fewer than W samples have arrived (k < W - 1) the output is
// the mean of the k + 1 samples so far (no zeros are averaged in).
//
// Cost: O(1) per sample. A preallocated ring holds the previous W - 1 inputs and a running sum
// S of them: y_k = (S + u_k) / min(k + 1, W). Drift: the running sum would accumulate rounding
// over long runs, so a second accumulator F sums the inputs as they enter the ring; each time
// the ring wraps (every W - 1 samples) F holds an exact re-summation of the ring's contents and
// replaces S. S is thus never more than W - 1 additions and W - 1 updates away from a fresh sum:
// the error of y stays within a small multiple of W eps max|u| (worst case; typically far less)
// however long the run, and no sample costs more than another.
//
// With `enabled` = false the block is a pass-through, y_k = u_k (the paper's MAF switched off),
// with no state.
//
// Ports:
//   input  u  Vector<N>  the signal (any unit)
//   output y  Vector<N>  its moving average, same unit; direct feedthrough from u
// Parameters: window W (samples, >= 1), period dt (s, > 0), enabled.
#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <vector>

#include "systems/framework/context.h"
#include "systems/framework/system.h"
#include "systems/primitives/parameter_checks.h"

namespace braver {

template <int N>
class MovingAverage final : public System {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  // The filter's memory: the previous min(k, W - 1) inputs and their sums.
  struct Memory {
    static constexpr const char* kTypeName = "MovingAverage::Memory";
    std::vector<Vec> ring;    // capacity W - 1, allocated once when the Context is made
    Vec sum = Vec::Zero();    // S: the sum of the ring's entries
    Vec fresh = Vec::Zero();  // F: the sum of the entries written since the ring last wrapped
    int head = 0;             // the slot the next input goes to (it holds the oldest entry)
    int count = 0;            // entries held, <= W - 1
  };

  // window: W, samples (>= 1). period_s: dt, s (> 0). enabled: false makes y = u.
  MovingAverage(std::string name, int window, double period_s, bool enabled = true)
      : System(std::move(name)), window_(window), enabled_(enabled) {
    if (window < 1)
      ThrowParameterError(*this, "window", "be an integer >= 1 (samples)", std::to_string(window));
    CheckPeriod(*this, period_s, true);
    DeclarePeriod(period_s);
    u_ = DeclareInput<Vec>("u");
    y_ = DeclareOutput<Vec>("y", "", &MovingAverage::CalcY, {u_.index}, Vec::Zero());
    if (enabled_) {
      memory_ = DeclareState<Memory>("memory", [cap = window - 1] {
        Memory m;
        m.ring.assign(cap, Vec::Zero());
        return m;
      });
    }
  }

  std::string kind() const override { return "MovingAverage<" + std::to_string(N) + ">"; }
  InputPort<Vec> u() const { return u_; }
  OutputPort<Vec> y() const { return y_; }
  int window() const { return window_; }
  bool enabled() const { return enabled_; }

  void Initialize(Context& ctx) const override {
    if (!enabled_) return;
    Memory& m = ctx.mutable_state(memory_);
    for (Vec& v : m.ring) v.setZero();
    m.sum.setZero();
    m.fresh.setZero();
    m.head = m.count = 0;
  }

  void Update(Context& ctx) const override {
    if (!enabled_) return;
    Memory& m = ctx.mutable_state(memory_);
    const int cap = window_ - 1;
    if (cap == 0) return;
    const Vec& u = ctx.input(u_);
    Vec& slot = m.ring[m.head];  // the oldest entry (zero while the ring is filling)
    m.sum += u - slot;
    m.fresh += u;
    slot = u;
    m.count = std::min(m.count + 1, cap);
    if (++m.head == cap) {  // the ring now holds exactly the inputs summed into `fresh`
      m.head = 0;
      m.sum = m.fresh;
      m.fresh.setZero();
    }
  }

 private:
  void CalcY(const Context& ctx, Vec* y) const {
    if (!enabled_) {
      *y = ctx.input(u_);
      return;
    }
    const Memory& m = ctx.state(memory_);
    *y = (m.sum + ctx.input(u_)) / static_cast<double>(m.count + 1);
  }

  int window_;
  bool enabled_;
  InputPort<Vec> u_;
  OutputPort<Vec> y_;
  StateIndex<Memory> memory_;
};

extern template class MovingAverage<1>;
extern template class MovingAverage<2>;
extern template class MovingAverage<3>;
extern template class MovingAverage<6>;
extern template class MovingAverage<12>;

}  // namespace braver
