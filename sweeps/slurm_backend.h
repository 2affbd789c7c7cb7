#pragma once
// SlurmBackend: the `slurm` backend. Writes <sweep dir>/slurm/points.txt (one run folder per
// line) and <sweep dir>/sweep.sbatch, an array job of ceil(jobs / chunk) tasks; task i runs the
// points i*chunk+1 .. (i+1)*chunk of points.txt one after the other with
// `braver sweep --exec-point RUN_DIR` (Slurm starts new tasks only about once a second, so a task
// takes a chunk of short runs rather than one). Submits it with `sbatch --parsable`, then waits by
// polling the points' outcome files (accounting may be off: sacct is not used) and, every few
// seconds, `squeue -j JOBID`: once the job has left the queue, points without an outcome are
// recorded as failed with the path of their task's log (<sweep dir>/slurm/task_<job>_<task>.out).
// The job id is kept in <sweep dir>/slurm/job_id: while that job is still in the queue, running
// the sweep again is an InputError (it would run the same points twice).
// The daemons and clients find the cluster through the usual Slurm configuration (SLURM_CONF).
#include <string>
#include <vector>

#include "sweeps/backend.h"

namespace braver {

struct SlurmOptions {
  int chunk = 10;                       // points per array task
  std::string partition;                // "" = the cluster's default
  std::string time;                     // per task, Slurm's format (e.g. 01:00:00); "" = default
  std::vector<std::string> sbatch_args; // extra #SBATCH lines, e.g. --mem=1G
  double poll_s = 0.5;                  // s between reads of the outcome files
};

class SlurmBackend final : public Backend {
 public:
  // InputError for chunk < 1.
  SlurmBackend(SlurmOptions options, double timeout_s, std::string braver_exe, std::string sweep_dir);
  std::string name() const override { return "slurm"; }
  void Run(const std::vector<PointJob>& jobs, const OnPointDone& on_done) override;

  // The text of sweep.sbatch for `num_points` points.
  std::string Script(int num_points) const;

 private:
  SlurmOptions o_;
  double timeout_s_;
  std::string exe_, dir_;
};

}  // namespace braver
