#pragma once
// OutcomeWatcher: for backends whose jobs run in processes the sweep did not start itself (GNU
// parallel, Slurm): polls the jobs' outcome.json files and reports each new one once (an
// outcome counts only if it carries the job's key). MarkMissing() records a failed outcome,
// with a note, for every job that never reported.
#include <vector>

#include "sweeps/backend.h"

namespace braver {

class OutcomeWatcher {
 public:
  OutcomeWatcher(const std::vector<PointJob>& jobs, const OnPointDone& on_done);
  // Reads the outcome files not yet seen; returns how many jobs have not reported.
  size_t Poll();
  void MarkMissing(const std::string& note);

 private:
  const std::vector<PointJob>& jobs_;
  const OnPointDone& on_done_;
  std::vector<bool> seen_;
  size_t missing_;
};

}  // namespace braver
