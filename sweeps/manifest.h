#pragma once
// Manifest: what a sweep folder knows about its points, keyed by each point's exact arguments.
// A point's run folder is <sweep dir>/runs/<id> (id: the hash of its key); it has run when its
// outcome.json exists and carries the point's key, so the same sweep run again skips it, and an
// edited sweep reruns exactly the points whose arguments changed.
// <sweep dir>/manifest.tsv lists every point of the last invocation: index, id, status
// (ok, fell, failed or pending) and its arguments.
#include <optional>
#include <string>

#include "sweeps/point_outcome.h"
#include "sweeps/sweep_plan.h"

namespace braver {

class Manifest {
 public:
  explicit Manifest(std::string sweep_dir) : dir_(std::move(sweep_dir)) {}
  std::string RunDir(const SweepPoint& p) const { return dir_ + "/runs/" + p.id; }
  // The outcome recorded for `p`, nullopt if it has not run (or ran with other arguments).
  std::optional<PointOutcome> Recorded(const SweepPoint& p) const;
  // Writes manifest.tsv from the recorded outcomes. Throws std::runtime_error.
  void Write(const SweepPlan& plan) const;

 private:
  std::string dir_;
};

}  // namespace braver
