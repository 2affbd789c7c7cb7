#pragma once
// Backend: runs the jobs of a sweep somewhere (this machine, GNU parallel's hosts, a Slurm
// cluster). Every backend leaves the same files: each job's PointOutcome in
// <run dir>/outcome.json (a job that could not record one, e.g. a Slurm task killed by the
// scheduler, gets a failed outcome written by the backend, with a note saying where its log is).
// on_done is called once per job, in the order the outcomes appear.
#include <functional>
#include <string>
#include <vector>

#include "sweeps/point_job.h"
#include "sweeps/point_outcome.h"

namespace braver {

using OnPointDone = std::function<void(const PointJob&, const PointOutcome&)>;

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string name() const = 0;
  virtual void Run(const std::vector<PointJob>& jobs, const OnPointDone& on_done) = 0;
};

}  // namespace braver
