#pragma once
// LocalPool: the `local` backend, a pool of at most `jobs` processes on this machine. One
// thread: it starts jobs as slots free up, polls them every 5 ms, kills a job's process group
// once it has run for `timeout_s` (0: no timeout), and writes each job's outcome.json (with the
// last lines of its stderr when it failed) as soon as it ends.
// RunOne() is the same for a single job, in the calling process (used by
// `braver sweep --exec-point`, which the parallel and Slurm backends run on their hosts).
#include "sweeps/backend.h"

namespace braver {

class LocalPool final : public Backend {
 public:
  // InputError for jobs < 1 or timeout_s < 0.
  LocalPool(int jobs, double timeout_s);
  std::string name() const override { return "local"; }
  void Run(const std::vector<PointJob>& jobs, const OnPointDone& on_done) override;

  static PointOutcome RunOne(const PointJob& job, double timeout_s);
  // The last `max_lines` lines (at most 4 kB) of a file, "" if it cannot be read.
  static std::string Tail(const std::string& path, int max_lines = 12);

 private:
  int jobs_;
  double timeout_s_;
};

}  // namespace braver
