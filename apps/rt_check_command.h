#pragma once
// `braver rt-check [--seconds 60] [--rt-priority N] [--period 0.002] [--work-us 0]`: the machine's
// own real-time floor, in the manner of cyclictest. It paces an empty 500 Hz diagram (a constant
// into a zero-order hold sampled every T) with the same RealtimePacer as `run walk --realtime`
// (absolute deadlines d_k = t_0 + k T on CLOCK_MONOTONIC, SCHED_FIFO and mlockall when asked and
// permitted) and prints the same figures: wake-up latency, jitter, compute, deadline misses.
// --work-us W spins W us of CPU in every sample (a stand-in for the controller and plant: ~100-
// 200 us per tick in `run walk`). A walk's misses beyond what this shows on the same machine are
// the walk's; misses this shows too come from the machine (another process, a virtual CPU the
// host deschedules, the kernel).
// Exit 0 whatever the misses; 2 for a bad option.
#include <string>
#include <vector>

namespace braver {

int RtCheckCommand(const std::vector<std::string>& args);

}  // namespace braver
