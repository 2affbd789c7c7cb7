#include "systems/estimators/gait_noise_canceller.h"

#include <algorithm>
#include <cmath>

#include "systems/primitives/parameter_checks.h"

namespace braver {
namespace {

int Wrap(int i, int n) { return ((i % n) + n) % n; }

}  // namespace

GaitNoiseCanceller::GaitNoiseCanceller(std::string name, const GaitNoiseCancellerConfig& c)
    : System(std::move(name)), config_(c) {
  CheckPeriod(*this, c.period_s, true);
  CheckPositive(*this, "gait_cycle_s", c.gait_cycle_s, "s");
  const double m = c.gait_cycle_s / c.period_s;
  if (!std::isfinite(m) || std::abs(m - std::round(m)) > 1e-6 * m || std::round(m) < 4) {
    ThrowParameterError(*this, "gait_cycle_s",
                        "be a whole number (>= 4) of periods of " + FormatValue(c.period_s) +
                            " s, so that each sample of the gait cycle has its bin (set gait.cycle_s, e.g. 0.4)",
                        FormatValue(c.gait_cycle_s));
  }
  bins_ = static_cast<int>(std::lround(m));
  lag_ = bins_ / 2;
  span_ = 2 * lag_ + 1;
  CheckFinite(*this, "smoothing_s", c.smoothing_s, "s");
  CheckNonNegative(*this, "smoothing_s", c.smoothing_s, "s");
  for (int i = 0; i < 3; ++i) {
    windows_[i] = std::max(1, static_cast<int>(std::lround(c.smoothing_s[i] / c.period_s)));
    if (windows_[i] > bins_) {
      ThrowParameterError(*this, "smoothing_s", "be at most one gait cycle (" + FormatValue(c.gait_cycle_s) + " s) per axis",
                          FormatValue(c.smoothing_s));
    }
  }
  max_window_ = windows_.maxCoeff();
  if (!(c.learning_rate > 0.0 && c.learning_rate <= 1.0))
    ThrowParameterError(*this, "learning_rate", "be in (0, 1]", FormatValue(c.learning_rate));
  CheckFinite(*this, "clip", c.clip, "");
  CheckNonNegative(*this, "clip", c.clip, "");
  CheckFinite(*this, "clip_floor", c.clip_floor, "");
  CheckPositive(*this, "clip_floor", c.clip_floor, "");
  DeclarePeriod(c.period_s);
  u_ = DeclareInput<Vec>("u");
  gait_ = DeclareInput<GaitState>("gait");
  y_ = DeclareOutput<Vec>("y", "", &GaitNoiseCanceller::CalcY, {u_.index, gait_.index}, Vec::Zero());
  memory_ = DeclareState<Memory>("memory", [ring = max_window_ - 1, span = span_, bins = bins_] {
    Memory m;
    m.unwalked = span;
    m.inputs.assign(ring, Vec::Zero());
    m.smoothed.assign(span, Vec::Zero());
    m.bins.assign(span, -1);
    m.table.assign(bins, Vec::Zero());
    m.updates.assign(bins, 0);
    return m;
  });
}

void GaitNoiseCanceller::Initialize(Context& ctx) const {
  Memory& m = ctx.mutable_state(memory_);
  for (Vec& v : m.inputs) v.setZero();
  for (Vec& v : m.smoothed) v.setZero();
  for (Vec& v : m.table) v.setZero();
  std::fill(m.bins.begin(), m.bins.end(), -1);
  std::fill(m.updates.begin(), m.updates.end(), 0);
  m.input_sum.setZero();
  m.smoothed_sum.setZero();
  m.table_sum.setZero();
  m.scale.setZero();
  m.input_head = m.input_count = m.smoothed_head = m.smoothed_count = m.bins_learnt = 0;
  m.unwalked = span_;
}

int GaitNoiseCanceller::Bin(const GaitState& g) const {
  const double cycle = g.stance_duration + g.swing_duration;
  if (!g.walking || !std::isfinite(g.phase[0]) || !(std::abs(cycle - config_.gait_cycle_s) <= 1e-6 * config_.gait_cycle_s))
    return -1;
  return Wrap(static_cast<int>(std::floor(g.phase[0] * bins_ + 0.5)), bins_);
}

GaitNoiseCanceller::Vec GaitNoiseCanceller::Smoothed(const Memory& m, const Vec& u) const {
  Vec s;
  for (int i = 0; i < 3; ++i) s[i] = (m.input_sum[i] + u[i]) / (std::min(m.input_count, windows_[i] - 1) + 1);
  return s;
}

GaitNoiseCanceller::Vec GaitNoiseCanceller::Held(const Memory& m) const {
  return m.smoothed_count > 0 ? m.smoothed[Wrap(m.smoothed_head - 1, span_)] : Vec::Zero();
}

void GaitNoiseCanceller::CalcY(const Context& ctx, Vec* y) const {
  const Memory& m = ctx.state(memory_);
  const Vec& u = ctx.input(u_);
  if (!u.allFinite()) {
    *y = Held(m);
    return;
  }
  *y = Smoothed(m, u);
  const int b = Bin(ctx.input(gait_));
  if (b >= 0 && m.bins_learnt == bins_) *y -= m.table[b] - m.table_sum / bins_;
}

void GaitNoiseCanceller::Update(Context& ctx) const {
  Memory& m = ctx.mutable_state(memory_);
  // A non-finite input enters both rings as the held value, marked as not walking, so that no
  // window containing it is learnt from.
  const bool finite = ctx.input(u_).allFinite();
  const Vec u = finite ? ctx.input(u_) : Held(m);
  const Vec s = finite ? Smoothed(m, u) : u;
  // The smoothing ring: u_k replaces the entry that leaves each axis' window.
  const int ring = max_window_ - 1;
  if (ring > 0) {
    for (int i = 0; i < 3; ++i) {
      if (windows_[i] == 1) continue;
      m.input_sum[i] += u[i];
      if (m.input_count >= windows_[i] - 1) m.input_sum[i] -= m.inputs[Wrap(m.input_head - (windows_[i] - 1), ring)][i];
    }
    m.inputs[m.input_head] = u;
    m.input_count = std::min(m.input_count + 1, ring);
    m.input_head = (m.input_head + 1) % ring;
    if (m.input_head == 0) {  // re-sum exactly once per lap: no rounding drift over long runs
      for (int i = 0; i < 3; ++i) {
        m.input_sum[i] = 0.0;
        for (int j = 1; j <= std::min(m.input_count, windows_[i] - 1); ++j) m.input_sum[i] += m.inputs[Wrap(-j, ring)][i];
      }
    }
  }
  // The detrend ring: s_k and its bin.
  Vec& slot = m.smoothed[m.smoothed_head];
  m.smoothed_sum += s - slot;
  slot = s;
  const int bin = finite ? Bin(ctx.input(gait_)) : -1;
  m.unwalked += (bin < 0) - (m.bins[m.smoothed_head] < 0);
  m.bins[m.smoothed_head] = bin;
  m.smoothed_count = std::min(m.smoothed_count + 1, span_);
  m.smoothed_head = (m.smoothed_head + 1) % span_;
  if (m.smoothed_head == 0) {
    m.smoothed_sum.setZero();
    for (const Vec& v : m.smoothed) m.smoothed_sum += v;
    m.table_sum.setZero();
    for (const Vec& v : m.table) m.table_sum += v;
  }
  // Learn only from a window of one whole cycle of walking on a gait of cycle T.
  if (m.smoothed_count < span_ || m.unwalked > 0) return;
  const int at = Wrap(m.smoothed_head - 1 - lag_, span_);  // s_{k-c}
  const int b = m.bins[at];
  const Vec r = m.smoothed[at] - m.smoothed_sum / span_;
  const bool first = m.updates[b]++ == 0;
  if (first) ++m.bins_learnt;
  const double mu = std::max(1.0 / m.updates[b], config_.learning_rate);
  // Clip the innovation once the bin is past its plain-mean cycles; track its scale.
  Vec e = r - m.table[b];
  const bool steady = 1.0 / m.updates[b] <= config_.learning_rate;  // mu = the learning rate
  if (steady && config_.clip > 0.0) {
    for (int i = 0; i < 3; ++i) {
      const double limit = config_.clip * std::max(m.scale[i], config_.clip_floor);
      e[i] = std::clamp(e[i], -limit, limit);
    }
  }
  if (!first) m.scale += (e.cwiseAbs() - m.scale) / (4.0 * bins_);
  const Vec delta = mu * e;
  m.table[b] += delta;
  m.table_sum += delta;
}

}  // namespace braver
