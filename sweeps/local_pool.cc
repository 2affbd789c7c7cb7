#include "sweeps/local_pool.h"

#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>

#include "sweeps/child_process.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

using Clock = std::chrono::steady_clock;

struct Running {
  const PointJob* job;
  std::unique_ptr<ChildProcess> process;
  Clock::time_point start;
};

PointOutcome Finish(const PointJob& job, int wait_status, bool timed_out, double wall_s) {
  PointOutcome o;
  o.key = job.key;
  o.wall_s = wall_s;
  o.timed_out = timed_out;
  if (WIFEXITED(wait_status)) o.exit_status = WEXITSTATUS(wait_status);
  else if (WIFSIGNALED(wait_status)) o.signal = WTERMSIG(wait_status);
  if (timed_out) o.signal = 0;
  if (o.status() == PointOutcome::Status::kFailed) o.stderr_tail = LocalPool::Tail(job.StderrPath());
  o.Write(job.OutcomePath());
  return o;
}

}  // namespace

LocalPool::LocalPool(int jobs, double timeout_s) : jobs_(jobs), timeout_s_(timeout_s) {
  if (jobs < 1) throw InputError("--jobs must be >= 1, got " + std::to_string(jobs));
  if (!(timeout_s >= 0)) throw InputError("--point-timeout must be >= 0 s (0: none), got " + std::to_string(timeout_s));
}

void LocalPool::Run(const std::vector<PointJob>& jobs, const OnPointDone& on_done) {
  std::vector<Running> running;
  size_t next = 0;
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < jobs_) {
      const PointJob& j = jobs[next++];
      std::error_code ec;
      std::filesystem::remove(j.OutcomePath(), ec);
      running.push_back({&j, std::make_unique<ChildProcess>(j.argv, j.StdoutPath(), j.StderrPath()), Clock::now()});
    }
    bool any = false;
    for (size_t i = 0; i < running.size();) {
      Running& r = running[i];
      const double wall = std::chrono::duration<double>(Clock::now() - r.start).count();
      std::optional<int> st = r.process->Poll();
      bool timed_out = false;
      if (!st && timeout_s_ > 0 && wall >= timeout_s_) {
        r.process->Kill();
        st = r.process->Wait();
        timed_out = true;
      }
      if (!st) {
        ++i;
        continue;
      }
      const PointOutcome o = Finish(*r.job, *st, timed_out, wall);
      const PointJob& done = *r.job;
      running.erase(running.begin() + static_cast<long>(i));
      any = true;
      if (on_done) on_done(done, o);
    }
    if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

PointOutcome LocalPool::RunOne(const PointJob& job, double timeout_s) {
  PointOutcome out;
  LocalPool pool(1, timeout_s);
  pool.Run({job}, [&](const PointJob&, const PointOutcome& o) { out = o; });
  return out;
}

std::string LocalPool::Tail(const std::string& path, int max_lines) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return "";
  f.seekg(0, std::ios::end);
  const std::streamoff size = f.tellg();
  const std::streamoff from = size > 4096 ? size - 4096 : 0;
  f.seekg(from);
  std::string s((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  size_t pos = s.size();
  for (int n = 0; n < max_lines && pos != std::string::npos && pos > 0; ++n) pos = s.rfind('\n', pos - 1);
  return pos == std::string::npos || pos == 0 ? s : s.substr(pos + 1);
}

}  // namespace braver
