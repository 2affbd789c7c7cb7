#pragma once
// `braver sweep`: runs a sweep file's points as `braver run` processes (sweeps/), locally, with
// GNU parallel or on Slurm; `braver sweep push-map` (apps/push_map_command.h) is built on it;
// `braver sweep --exec-point RUN_DIR` runs one prepared point (what the parallel and Slurm
// backends call on their hosts).
#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "sweeps/backend.h"
#include "sweeps/sweep_plan.h"
#include "sweeps/sweep_runner.h"

namespace braver {

// The flags every sweep command shares: where, how and on which backend.
struct SweepCli {
  std::string out;
  int jobs = 0;  // 0: the number of cores
  std::string backend = "local";
  double point_timeout_s = 0.0;
  bool retry_failed = false, dry_run = false;
  bool plots = true;  // DIR/plot_<axis>.png (scripts/plot_sweep.py, about 1 s per sweep)
  std::vector<std::string> sshlogins;
  int chunk = 10;
  std::string partition, time;
  std::vector<std::string> sbatch_args;
};
void AddSweepOptions(CLI::App& app, SweepCli* cli);

// "" when `args` (`run SCENARIO ...`) parse as `braver run` would parse them, else the message.
std::string ValidateRunArguments(const std::vector<std::string>& args);
// The braver program to start as a process: $BRAVER_PROGRAM when set (a test binary that calls a
// command in process points it at build/apps/braver), else the running executable (/proc/self/exe).
std::string BraverExecutable();
std::unique_ptr<Backend> MakeBackend(const SweepCli& cli, const std::string& out_dir);

// Runs `plan` as the flags say, prints the failed points; the exit status: 0 none failed,
// 4 some failed (their rows in results.csv say how).
int RunSweepPlan(const SweepPlan& plan, const SweepCli& cli, SweepReport* report = nullptr);

int SweepCommand(const std::vector<std::string>& args);

}  // namespace braver
