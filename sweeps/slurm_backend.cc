#include "sweeps/slurm_backend.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "sweeps/child_process.h"
#include "sweeps/outcome_watcher.h"
#include "sweeps/parallel_backend.h"
#include "systems/framework/input_error.h"

namespace braver {

SlurmBackend::SlurmBackend(SlurmOptions options, double timeout_s, std::string braver_exe, std::string sweep_dir)
    : o_(std::move(options)), timeout_s_(timeout_s), exe_(std::move(braver_exe)), dir_(std::move(sweep_dir)) {
  if (o_.chunk < 1) throw InputError("--chunk must be >= 1 point per Slurm array task, got " + std::to_string(o_.chunk));
  for (const auto& a : o_.sbatch_args) {
    if (a.rfind("--", 0) != 0 || a.find('\n') != std::string::npos)
      throw InputError("--sbatch-arg '" + a + "' must be one sbatch option such as --mem=1G");
  }
}

std::string SlurmBackend::Script(int n) const {
  const int tasks = (n + o_.chunk - 1) / o_.chunk;
  const auto Q = ParallelBackend::Quote;
  char timeout[32];
  std::snprintf(timeout, sizeof timeout, "%.17g", timeout_s_);
  std::string s = "#!/bin/bash\n# Written by `braver sweep --backend slurm`: " + std::to_string(n) + " points, " +
                  std::to_string(o_.chunk) + " per array task.\n#SBATCH --job-name=braver-sweep\n#SBATCH --array=0-" +
                  std::to_string(tasks - 1) + "\n#SBATCH --output=" + dir_ + "/slurm/task_%A_%a.out\n";
  if (!o_.partition.empty()) s += "#SBATCH --partition=" + o_.partition + "\n";
  if (!o_.time.empty()) s += "#SBATCH --time=" + o_.time + "\n";
  for (const auto& a : o_.sbatch_args) s += "#SBATCH " + a + "\n";
  s += "first=$(( SLURM_ARRAY_TASK_ID * " + std::to_string(o_.chunk) + " + 1 ))\nlast=$(( first + " +
       std::to_string(o_.chunk - 1) + " ))\nsed -n \"${first},${last}p\" " + Q(dir_ + "/slurm/points.txt") +
       " | while IFS= read -r run; do\n  " + Q(exe_) + " sweep --exec-point \"$run\" --point-timeout " + timeout +
       " || echo \"point $run failed\"\ndone\n";
  return s;
}

void SlurmBackend::Run(const std::vector<PointJob>& jobs, const OnPointDone& on_done) {
  if (jobs.empty()) return;
  std::filesystem::create_directories(dir_ + "/slurm");
  // An earlier submission of this sweep that is still in the queue would run the same points.
  const std::string id_file = dir_ + "/slurm/job_id";
  std::string earlier;
  if (std::ifstream f(id_file); f >> earlier) {
    const ChildProcess::Captured q = ChildProcess::Capture({"squeue", "-h", "-j", earlier, "-o", "%i"});
    if (q.exit_status == 0 && q.output.find_first_not_of(" \n") != std::string::npos)
      throw InputError("Slurm job " + earlier + " of an earlier run of this sweep is still queued or running; wait for it "
                       "to end or `scancel " + earlier + "`, then run the sweep again");
  }
  {
    std::ofstream p(dir_ + "/slurm/points.txt");
    for (const auto& j : jobs) {
      std::error_code ec;
      std::filesystem::remove(j.OutcomePath(), ec);
      p << j.run_dir << "\n";
    }
    std::ofstream(dir_ + "/sweep.sbatch") << Script(static_cast<int>(jobs.size()));
  }
  const ChildProcess::Captured sub = ChildProcess::Capture({"sbatch", "--parsable", dir_ + "/sweep.sbatch"});
  if (sub.exit_status != 0) {
    throw InputError("sbatch could not submit " + dir_ + "/sweep.sbatch (exit " + std::to_string(sub.exit_status) +
                     "): " + sub.output + "check that Slurm's clients are installed and reach a controller (SLURM_CONF)");
  }
  const std::string job_id = sub.output.substr(0, sub.output.find_first_of(";\n"));
  std::ofstream(id_file) << job_id << "\n";
  std::cerr << "braver sweep: submitted Slurm job " << job_id << " (" << (jobs.size() + o_.chunk - 1) / o_.chunk
            << " array tasks of up to " << o_.chunk << " points)\n";
  OutcomeWatcher watch(jobs, on_done);
  using Clock = std::chrono::steady_clock;
  auto last_queue_check = Clock::now();
  int gone_checks = 0;
  while (watch.Poll() > 0) {
    std::this_thread::sleep_for(std::chrono::duration<double>(o_.poll_s));
    if (Clock::now() - last_queue_check < std::chrono::seconds(2)) continue;
    last_queue_check = Clock::now();
    const ChildProcess::Captured q = ChildProcess::Capture({"squeue", "-h", "-j", job_id, "-o", "%i"});
    const bool gone = q.exit_status != 0 || q.output.find_first_not_of(" \n") == std::string::npos;
    // Two checks in a row: the last outcome files may still be on their way.
    gone_checks = gone ? gone_checks + 1 : 0;
    if (gone_checks >= 2) {
      watch.MarkMissing("Slurm job " + job_id + " ended without recording this point; see " + dir_ + "/slurm/task_" +
                        job_id + "_*.out");
      break;
    }
  }
}

}  // namespace braver
