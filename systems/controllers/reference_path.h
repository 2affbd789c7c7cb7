#pragma once
// The controller's computations as they were before issue 18 (speed), kept to measure and test
// against: with the reference path on, the WholeBodyPlanner and KinWBC run the generic dynamic-
// size task recursions (TaskHierarchy's reference) and the TorqueQp keeps the stance-foot slack
// eps as variables with its equality rows instead of eliminating it. Same results up to
// rounding. Process-wide, off by default; read once per block evaluation. For benchmarks
// (bench_controller's before/after ratios) and equivalence tests only.
#include <atomic>

namespace braver {

inline std::atomic<bool>& ControllerReferencePathFlag() {
  static std::atomic<bool> on{false};
  return on;
}
inline void SetControllerReferencePath(bool on) { ControllerReferencePathFlag() = on; }
inline bool ControllerReferencePath() { return ControllerReferencePathFlag().load(std::memory_order_relaxed); }

}  // namespace braver
