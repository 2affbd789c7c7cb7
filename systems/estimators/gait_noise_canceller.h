#pragma once
// GaitNoiseCanceller: a last stage for the disturbance estimate (in place of the paper's eq. 18)
// that removes what repeats with the gait phase without the moving average's delay of T/2.
//
// Per axis i, at sample k (period dt), with u the raw estimate (eqs. 8-10 or 9, 17):
//   s_k,i = (1/W_i) sum_{j=k-W_i+1..k} u_j,i                 short smoothing, W_i = round(smoothing_s_i / dt)
//   b_k   = round(M phi_k) mod M,  M = T / dt                gait bin of the left leg's phase phi (GaitState)
//   y_k   = s_k - (P[b_k] - Pbar),  Pbar = (1/M) sum_b P[b]  subtract the zero-mean periodic part
// The table P (M bins of Vector<3>) is the gait-periodic component of s, learnt from the sample
// c = floor(M / 2) samples back, detrended by the centred mean over L = 2c + 1 samples (one
// cycle, so a disturbance that is constant or linear over the cycle does not enter the table):
//   r = s_{k-c} - (1/L) sum_{j=k-L+1..k} s_j,     e = r - P[b],   b = b_{k-c},
//   P[b] += mu_b clip(e),  mu_b = max(1 / n_b, learning_rate)   n_b: updates of bin b so far (a
//                                                 plain mean over the first 1 / learning_rate cycles)
// The update is robust to what does not repeat: per axis, once bin b is past its plain-mean
// cycles (n_b mu >= 1), e is clipped to +-C max(sigma, sigma0), with sigma the mean |clip(e)|
// over the last few cycles (sigma += (|clip(e)| - sigma) / (4 M) per update; before, |e| of
// every update after a bin's first), so that a one-off push, which the detrend leaves in r at
// nearly its size, enters the table (and is subtracted one cycle later) at most at mu C sigma
// instead of mu times its size, while a pattern that repeats is learnt as before (its innovations
// are within C sigma). `clip` C = 0 turns this off.
// Learning needs the last L samples all walking on a gait of cycle T (stance + swing duration of
// the gait input within 1e-6 T of T); y = s (no cancellation) until every bin has been learnt
// once, while standing, and while the gait's cycle differs from T (the table is kept). A
// non-finite input: y holds s_{k-1}, which also enters the rings in its place (marked as not
// walking: no window containing it is learnt from).
// The output delay is that of the smoothing alone, (W_i - 1) dt / 2; the table is learnt T/2 late,
// which costs nothing for what repeats every cycle.
//
// Ports:
//   input  u     Vector<3>   the raw estimate (any unit: N or N m, world)
//   input  gait  GaitState   phase of the gait cycle per leg (the gait scheduler's)
//   output y     Vector<3>   the estimate with the gait-periodic component removed, same unit;
//                            direct feedthrough from u and gait
// Parameters: period dt (s), gait_cycle_s T (s; T / dt within 1e-6 of an integer M >= 4),
// smoothing_s (s per axis, >= 0: W_i = max(1, round(smoothing_s_i / dt)) <= M), learning_rate
// mu in (0, 1], clip C (>= 0; 0: no clipping), clip_floor sigma0 (> 0, the unit of u). Cost: O(1) per sample (ring buffers preallocated when the Context is made).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "systems/common/gait_state.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

struct GaitNoiseCancellerConfig {
  double period_s = 2e-3;      // dt, s
  double gait_cycle_s = 0.4;   // T, s (GaitConfig::cycle_s of the controller)
  Eigen::Vector3d smoothing_s = Eigen::Vector3d::Constant(0.04);  // W_i dt, s per axis
  double learning_rate = 0.05; // mu: the table forgets with a time constant of T / mu (8 s)
  double clip = 3.0;           // C: innovations clipped to +-C sigma (0: not clipped)
  double clip_floor = 0.05;    // sigma0, the unit of u (N or N m): the least clipping scale
};

class GaitNoiseCanceller final : public System {
 public:
  using Vec = Eigen::Vector3d;

  struct Memory {
    static constexpr const char* kTypeName = "GaitNoiseCanceller::Memory";
    std::vector<Vec> inputs;   // last W_max inputs u (ring), for the smoothing
    Vec input_sum = Vec::Zero();  // per axis: sum of the last W_i inputs
    int input_head = 0, input_count = 0;
    std::vector<Vec> smoothed;  // last L smoothed values s (ring), for the detrend
    std::vector<int> bins;      // their gait bins (-1: not walking on a cycle of T)
    int unwalked = 0;           // entries of `bins` that are -1
    Vec smoothed_sum = Vec::Zero();
    int smoothed_head = 0, smoothed_count = 0;
    std::vector<Vec> table;     // P, M bins
    std::vector<int> updates;   // n_b
    Vec table_sum = Vec::Zero();
    int bins_learnt = 0;        // bins with n_b >= 1
    Vec scale = Vec::Zero();    // sigma per axis: the mean |clip(e)|
  };

  GaitNoiseCanceller(std::string name, const GaitNoiseCancellerConfig& config);
  std::string kind() const override { return "GaitNoiseCanceller"; }
  InputPort<Vec> u() const { return u_; }
  InputPort<GaitState> gait() const { return gait_; }
  OutputPort<Vec> y() const { return y_; }
  int bins() const { return bins_; }                          // M
  const Eigen::Vector3i& windows() const { return windows_; }  // W_i, samples

  void Initialize(Context& ctx) const override;
  void Update(Context& ctx) const override;

 private:
  void CalcY(const Context& ctx, Vec* y) const;
  Vec Smoothed(const Memory& m, const Vec& u) const;  // s_k from the ring and u_k
  Vec Held(const Memory& m) const;                    // s_{k-1} (0 before the first sample)
  int Bin(const GaitState& gait) const;               // b_k, or -1 when not walking on a cycle of T

  GaitNoiseCancellerConfig config_;
  int bins_ = 0, span_ = 0, lag_ = 0;  // M, L, c
  Eigen::Vector3i windows_;
  int max_window_ = 1;
  InputPort<Vec> u_;
  InputPort<GaitState> gait_;
  OutputPort<Vec> y_;
  StateIndex<Memory> memory_;
};

}  // namespace braver
