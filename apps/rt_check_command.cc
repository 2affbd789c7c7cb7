#include "apps/rt_check_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "apps/cli.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/input_error.h"
#include "systems/framework/realtime_pacer.h"
#include "systems/primitives/constant.h"
#include "systems/primitives/zero_order_hold.h"

namespace braver {
namespace {

// Spins `work_us` of wall time in every sample (busy, not sleeping: the CPU stays taken).
class BusyWork final : public System {
 public:
  BusyWork(std::string name, double period_s, double work_us) : System(std::move(name)), work_us_(work_us) {
    DeclarePeriod(period_s);
    DeclareUpdate();
  }
  std::string kind() const override { return "BusyWork"; }
  void Update(Context&) const override {
    if (work_us_ <= 0.0) return;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double, std::micro>(work_us_);
    while (std::chrono::steady_clock::now() < end) {
    }
  }

 private:
  double work_us_;
};

}  // namespace

int RtCheckCommand(const std::vector<std::string>& args) {
  CLI::App app("The machine's real-time floor: an empty diagram paced at 1/T (the RealtimePacer of run walk "
               "--realtime), its wake-up latency, jitter and deadline misses.", "rt-check");
  double seconds = 60.0, period = 2e-3, work_us = 0.0;
  int rt_priority = 0;
  app.add_option("--seconds", seconds, "paced wall time, s")->capture_default_str();
  app.add_option("--period", period, "T, s (the controller's 2 ms by default)")->capture_default_str();
  app.add_option("--work-us", work_us, "busy CPU time spent in every sample, us")->capture_default_str();
  app.add_option("--rt-priority", rt_priority, "SCHED_FIFO priority 1-99 and locked memory when the system permits (0: normal scheduling)")
      ->capture_default_str();
  if (int rc = Parse(app, args); rc >= 0) return rc;
  if (!(seconds > 0.0) || !std::isfinite(seconds) || seconds > 86400.0)
    throw InputError("--seconds must be in (0, 86400] s, got " + std::to_string(seconds));
  if (!(period >= 1e-4) || !(period <= 1.0))
    throw InputError("--period must be in [1e-4, 1] s, got " + std::to_string(period));
  if (!(work_us >= 0.0) || !(work_us < period * 1e6))
    throw InputError("--work-us must be >= 0 and below the period (" + std::to_string(period * 1e6) + " us), got " +
                     std::to_string(work_us));
  if (rt_priority < 0 || rt_priority > 99) throw InputError("--rt-priority must be 0-99, got " + std::to_string(rt_priority));
  DiagramBuilder b("rt_check");
  auto& c = b.Add<Constant<1>>("zero", Constant<1>::Vec::Zero());
  auto& hold = b.Add<ZeroOrderHold<1>>("hold", period);
  b.Connect(c.y(), hold.u());
  b.Add<BusyWork>("work", period, work_us);
  const std::unique_ptr<Diagram> diagram = b.Build();
  Simulator sim(*diagram);
  RealtimeOptions ro;
  ro.period_s = period;
  ro.rt_priority = rt_priority;
  // The paced span is a whole number of samples.
  const double span = std::round(seconds / period) * period;
  RealtimePacer pacer(sim, ro, span);
  pacer.AdvanceTo(span);
  const RealtimeStats rt = pacer.stats();
  std::cout << DescribeRealtimeStats(rt) << std::flush;
  return 0;
}

}  // namespace braver
