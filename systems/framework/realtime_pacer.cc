#include "systems/framework/realtime_pacer.h"

#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "systems/framework/input_error.h"

namespace braver {

std::string DescribeRealtimeStats(const RealtimeStats& s) {
  char line[512];
  std::snprintf(line, sizeof line,
                "real-time: %ld samples of %.1f ms, %ld deadline misses; latency median %.1f us, p99 %.1f us, p99.9 %.1f us, "
                "max %.1f us; compute p99 %.1f us (%s%s)\n",
                s.samples, s.period_s * 1e3, s.misses, s.latency_us.median, s.latency_us.p99, s.latency_us.p999,
                s.latency_us.max, s.compute_us.p99, s.scheduler.c_str(), s.memory_locked ? ", memory locked" : "");
  std::string out = line;
  if (!s.setup.empty()) out += "real-time: " + s.setup + "\n";
  return out;
}
namespace {

constexpr long kNsPerS = 1000000000L;

timespec Add(timespec t, long ns) {
  t.tv_nsec += ns % kNsPerS;
  t.tv_sec += ns / kNsPerS;
  if (t.tv_nsec >= kNsPerS) {
    t.tv_nsec -= kNsPerS;
    ++t.tv_sec;
  }
  return t;
}
double MicrosBetween(const timespec& a, const timespec& b) {  // b - a, us
  return static_cast<double>(b.tv_sec - a.tv_sec) * 1e6 + static_cast<double>(b.tv_nsec - a.tv_nsec) * 1e-3;
}
timespec Now() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t;
}

// SCHED_FIFO and locked memory for the lifetime of the object, when the system allows them.
class RealtimeScope {
 public:
  RealtimeScope(int priority, std::string* scheduler, bool* locked, std::string* setup) {
    *scheduler = "SCHED_OTHER";
    setup->clear();
    *locked = false;
    if (priority <= 0) return;
    if (sched_getparam(0, &old_param_) == 0) old_policy_ = sched_getscheduler(0);
    sched_param p{};
    p.sched_priority = priority;
    if (sched_setscheduler(0, SCHED_FIFO, &p) == 0) {
      *scheduler = "SCHED_FIFO priority " + std::to_string(priority);
      fifo_ = true;
    } else {
      *setup += "SCHED_FIFO priority " + std::to_string(priority) + " refused (" + std::strerror(errno) +
                "; needs root, CAP_SYS_NICE or an RLIMIT_RTPRIO of at least " + std::to_string(priority) +
                "): ran at normal priority. ";
    }
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      *locked = locked_ = true;
    } else {
      *setup += std::string("mlockall refused (") + std::strerror(errno) + "; needs CAP_IPC_LOCK or a larger RLIMIT_MEMLOCK): memory not locked.";
    }
  }
  ~RealtimeScope() {
    if (fifo_ && old_policy_ >= 0) sched_setscheduler(0, old_policy_, &old_param_);
    if (locked_) munlockall();
  }

 private:
  sched_param old_param_{};
  int old_policy_ = -1;
  bool fifo_ = false, locked_ = false;
};

}  // namespace

Percentiles ComputePercentiles(std::vector<double>& v) {
  Percentiles p;
  if (v.empty()) return p;
  std::sort(v.begin(), v.end());
  const auto rank = [&](double q) {
    const long n = static_cast<long>(v.size());
    const long r = std::clamp(static_cast<long>(std::ceil(q * static_cast<double>(n))), 1L, n);
    return v[r - 1];
  };
  p.median = rank(0.5);
  p.p99 = rank(0.99);
  p.p999 = rank(0.999);
  p.max = v.back();
  return p;
}

RealtimePacer::RealtimePacer(Simulator& sim, const RealtimeOptions& o, double max_duration_s) : sim_(sim), options_(o) {
  if (!(o.period_s > 0.0)) throw InputError("real-time pacing: the period must be > 0 s");
  const double ratio = o.period_s / sim.base_step();
  if (std::abs(ratio - std::round(ratio)) > 1e-6) {
    throw InputError("real-time pacing: the period " + std::to_string(o.period_s) + " s is not a multiple of the base step " +
                     std::to_string(sim.base_step()) + " s");
  }
  if (o.rt_priority < 0 || o.rt_priority > 99) {
    throw InputError("real-time pacing: --rt-priority must be in 0-99 (0: normal scheduling), got " + std::to_string(o.rt_priority));
  }
  if (!(max_duration_s > 0.0)) throw InputError("real-time pacing: the duration must be > 0 s");
  capacity_ = std::lround(max_duration_s / o.period_s) + 1;
  latency_.reserve(capacity_);
  jitter_.reserve(capacity_);
  compute_.reserve(capacity_);
}

SimResult RealtimePacer::AdvanceTo(double t) {
  RealtimeScope scope(options_.rt_priority, &scheduler_, &locked_, &setup_);
  const long period_ns = std::lround(options_.period_s * 1e9);
  long k = std::lround(sim_.time() / options_.period_s);
  const long end = std::lround(t / options_.period_s);
  const timespec t0 = Now();  // deadline of sample k
  timespec previous_start{};
  SimResult r;
  r.time = sim_.time();
  // Nothing writes to the context between the samples of this loop: each sample's first tick
  // reuses the outputs the previous sample ended with (Simulator::set_reuse_outputs).
  const bool reuse = sim_.reuse_outputs();
  sim_.set_reuse_outputs(true);
  for (long i = 0; k < end && samples_ < capacity_; ++k, ++i) {
    const timespec deadline = Add(t0, i * period_ns);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
    }
    const timespec start = Now();
    r = sim_.AdvanceTo(static_cast<double>(k + 1) * options_.period_s);
    const timespec done = Now();
    latency_.push_back(MicrosBetween(deadline, start));
    compute_.push_back(MicrosBetween(start, done));
    if (i > 0) jitter_.push_back(std::abs(MicrosBetween(previous_start, start) - static_cast<double>(period_ns) * 1e-3));
    previous_start = start;
    if (MicrosBetween(Add(deadline, period_ns), done) > 0.0) ++misses_;
    ++samples_;
    if (r.stopped) break;
  }
  sim_.set_reuse_outputs(reuse);
  wall_ += MicrosBetween(t0, Now()) * 1e-6;
  return r;
}

RealtimeStats RealtimePacer::stats() const {
  RealtimeStats s;
  s.period_s = options_.period_s;
  s.samples = samples_;
  s.misses = misses_;
  std::vector<double> l = latency_, j = jitter_, c = compute_;
  s.latency_us = ComputePercentiles(l);
  s.jitter_us = ComputePercentiles(j);
  s.compute_us = ComputePercentiles(c);
  s.wall_time_s = wall_;
  s.scheduler = scheduler_;
  s.memory_locked = locked_;
  s.setup = setup_;
  return s;
}

}  // namespace braver
