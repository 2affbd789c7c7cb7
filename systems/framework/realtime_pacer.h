#pragma once
// RealtimePacer: runs a Simulator in step with the wall clock, one sample of period T (the 500 Hz
// controller tick, 2 ms) at a time, as the paper runs its estimator and WBC "in real-time threads
// at 500 Hz". Sample k (simulated time k T) waits for its deadline d_k = t_0 + k T on
// CLOCK_MONOTONIC (clock_nanosleep, TIMER_ABSTIME: absolute deadlines, no drift), then computes
// it: everything sampled at k T and the plant's integration over [k T, (k + 1) T] (Simulator
// ::AdvanceTo((k + 1) T)). A sample whose work ends after d_{k+1} is a deadline miss; a late
// sample is never skipped (the simulation stays exact, the lateness is reported).
//
// Per sample, in microseconds (RealtimeStats, median, p99, p99.9, max):
//   latency   wake-up time - d_k (how late the sample started)
//   jitter    |(start_k - start_{k-1}) - T| (irregularity of the tick period)
//   compute   end_k - start_k (the work of one sample)
//
// Options: rt_priority > 0 asks for SCHED_FIFO at that priority (1-99) and mlockall(MCL_CURRENT
// | MCL_FUTURE) for the run (both restored after); when the system refuses (no CAP_SYS_NICE /
// CAP_IPC_LOCK, RLIMIT_RTPRIO) the run goes on at normal priority and RealtimeStats::setup says
// so. The per-sample buffers are sized in the constructor: the paced loop allocates nothing.
#include <string>
#include <vector>

#include "systems/framework/simulator.h"

namespace braver {

struct RealtimeOptions {
  double period_s = 2e-3;  // T, s
  int rt_priority = 0;     // 0: normal scheduling; 1-99: SCHED_FIFO at that priority
};

struct Percentiles {
  double median = 0.0, p99 = 0.0, p999 = 0.0, max = 0.0;  // us
};

struct RealtimeStats {
  double period_s = 0.0;
  long samples = 0;            // paced samples run
  long misses = 0;             // samples whose work ended after the next deadline
  Percentiles latency_us, jitter_us, compute_us;
  double wall_time_s = 0.0;    // from the first deadline to the end of the last sample
  std::string scheduler;       // "SCHED_FIFO priority 80" or "SCHED_OTHER"
  bool memory_locked = false;  // mlockall succeeded
  std::string setup;           // what was asked for and what the system refused, "" if nothing
};

// The figures in two lines for a person: "real-time: N samples of T ms, M deadline misses; latency
// median ... us; compute p99 ... us (scheduler, memory locked)\n" and, if the system refused
// what was asked, "real-time: <setup>\n".
std::string DescribeRealtimeStats(const RealtimeStats& s);

// Nearest-rank percentiles of `v` (reordered): the value at rank ceil(p n), 1-based.
Percentiles ComputePercentiles(std::vector<double>& v);

class RealtimePacer {
 public:
  // Throws InputError for period_s <= 0 or not a multiple of the simulator's base step, a
  // priority outside 0-99, or max_duration_s <= 0 (the per-sample buffers hold that long a run).
  RealtimePacer(Simulator& sim, const RealtimeOptions& options, double max_duration_s);
  // Runs paced until simulated time t (<= max_duration_s) or a stop condition.
  SimResult AdvanceTo(double t);
  // The figures of the samples run so far.
  RealtimeStats stats() const;

 private:
  Simulator& sim_;
  RealtimeOptions options_;
  long capacity_;
  long samples_ = 0, misses_ = 0;
  double wall_ = 0.0;
  std::vector<double> latency_, jitter_, compute_;
  std::string scheduler_ = "SCHED_OTHER", setup_;
  bool locked_ = false;
};

}  // namespace braver
