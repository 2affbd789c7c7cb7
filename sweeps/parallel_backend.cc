#include "sweeps/parallel_backend.h"

#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "sweeps/child_process.h"
#include "sweeps/outcome_watcher.h"
#include "systems/framework/input_error.h"

namespace braver {

ParallelBackend::ParallelBackend(int jobs, double timeout_s, std::string braver_exe, std::string sweep_dir,
                                 std::vector<std::string> sshlogins)
    : jobs_(jobs), timeout_s_(timeout_s), exe_(std::move(braver_exe)), dir_(std::move(sweep_dir)),
      sshlogins_(std::move(sshlogins)) {
  if (jobs < 1) throw InputError("--jobs must be >= 1, got " + std::to_string(jobs));
}

std::string ParallelBackend::Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void ParallelBackend::Run(const std::vector<PointJob>& jobs, const OnPointDone& on_done) {
  if (jobs.empty()) return;
  const std::string list = dir_ + "/jobs.txt";
  {
    std::ofstream f(list);
    char timeout[32];
    std::snprintf(timeout, sizeof timeout, "%.17g", timeout_s_);
    for (const auto& j : jobs) {
      std::error_code ec;
      std::filesystem::remove(j.OutcomePath(), ec);
      f << Quote(exe_) << " sweep --exec-point " << Quote(j.run_dir) << " --point-timeout " << timeout << "\n";
    }
    if (!f.flush()) throw std::runtime_error("cannot write " + list);
  }
  std::vector<std::string> argv = {"parallel", "--jobs", std::to_string(jobs_), "--joblog", dir_ + "/parallel.joblog"};
  for (const auto& h : sshlogins_) {
    argv.push_back("--sshlogin");
    argv.push_back(h);
  }
  argv.push_back("--arg-file");
  argv.push_back(list);
  OutcomeWatcher watch(jobs, on_done);
  ChildProcess parallel(argv, dir_ + "/parallel.out", dir_ + "/parallel.out");
  while (!parallel.Poll()) {
    watch.Poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const int st = *parallel.Poll();
  if (watch.Poll() == 0) return;
  if (WIFEXITED(st) && WEXITSTATUS(st) == 127)
    throw InputError("GNU parallel is not installed (Debian package 'parallel': run scripts/setup), needed by --backend parallel");
  watch.MarkMissing("GNU parallel did not run it to the end; see " + dir_ + "/parallel.out and " + dir_ + "/parallel.joblog");
}

}  // namespace braver
