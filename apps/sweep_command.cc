#include "apps/sweep_command.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#include "apps/cli.h"
#include "apps/command_registry.h"
#include "sweeps/child_process.h"
#include "sweeps/local_pool.h"
#include "sweeps/parallel_backend.h"
#include "sweeps/slurm_backend.h"
#include "sweeps/sweep_file.h"
#include "systems/framework/data_path.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

// Restores std::cout and std::cerr when it goes out of scope. The captured streams are declared
// (so constructed) before the saved buffers whose initializers use them (UBSan found the reverse).
struct Redirect {
  std::ostringstream captured_out, captured_err;
  std::streambuf *out, *err;
  Redirect() : out(std::cout.rdbuf(captured_out.rdbuf())), err(std::cerr.rdbuf(captured_err.rdbuf())) {}
  ~Redirect() {
    std::cout.rdbuf(out);
    std::cerr.rdbuf(err);
  }
};

int ExecPoint(const std::vector<std::string>& args) {
  CLI::App app("Runs one prepared point of a sweep (DIR/runs/<id>/point.json) and records DIR/runs/<id>/outcome.json; "
               "what the parallel and slurm backends run on their hosts. Exit 0 when the point ran (ok or fell), 1 when it failed.",
               "sweep --exec-point");
  std::string run_dir;
  double timeout = 0.0;
  app.add_option("--exec-point", run_dir, "the point's run folder")->required();
  app.add_option("--point-timeout", timeout, "kill the point after this many seconds (0: never)")->check(CLI::NonNegativeNumber);
  if (int rc = Parse(app, args); rc >= 0) return rc;
  const PointOutcome o = LocalPool::RunOne(PointJob::Read(run_dir), timeout);
  return o.status() == PointOutcome::Status::kFailed ? 1 : 0;
}

}  // namespace

void AddSweepOptions(CLI::App& app, SweepCli* c) {
  app.add_option("--out", c->out, "the sweep folder: DIR/runs/<id>/ per point, DIR/results.csv, DIR/results.md")->required();
  app.add_option("--jobs", c->jobs, "points run at once (local, parallel; default: the number of cores)")->check(CLI::Range(1, 4096));
  app.add_option("--backend", c->backend, "where the points run: local | parallel (GNU parallel) | slurm")
      ->capture_default_str()->check(CLI::IsMember({"local", "parallel", "slurm"}));
  app.add_option("--point-timeout", c->point_timeout_s, "kill a point after this many seconds and record it as failed (0: never)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_flag("--retry-failed", c->retry_failed, "run the failed points again (finished ones are always skipped)");
  app.add_flag("--dry-run", c->dry_run, "validate and print the points (index, id, axis values, command); run none");
  app.add_flag("--plots,!--no-plots", c->plots, "draw DIR/plot_<axis>.png after the sweep (default; --no-plots: skip them)");
  app.add_option("--sshlogin", c->sshlogins, "parallel: a host to run on (GNU parallel's --sshlogin; ':' is this one), repeatable");
  app.add_option("--chunk", c->chunk, "slurm: points per array task")->capture_default_str()->check(CLI::Range(1, 1000000));
  app.add_option("--partition", c->partition, "slurm: the partition (default: the cluster's)");
  app.add_option("--time", c->time, "slurm: time limit per array task, e.g. 01:00:00");
  app.add_option("--sbatch-arg", c->sbatch_args, "slurm: one more sbatch option, e.g. --sbatch-arg=--mem=1G, repeatable");
}

std::string ValidateRunArguments(const std::vector<std::string>& args) {
  if (args.size() < 2 || args[0] != "run") return "not a `braver run` command";
  std::size_t used = 0;
  const CommandEntry* entry = Commands().Match(args, &used);
  if (!entry || !entry->sweepable || used != 2) {
    std::string valid;
    for (const CommandEntry* e : Commands().Children("run"))
      if (e->sweepable) valid += (valid.empty() ? "" : ", ") + e->path.substr(4);
    return "scenario '" + args[1] + "' cannot be swept; valid scenarios: " + valid;
  }
  std::vector<std::string> a(args.begin(), args.end());
  a.push_back("--validate");
  Redirect r;
  int rc = 0;
  try {
    rc = Commands().Call(a);
  } catch (const InputError& e) {
    return e.what();
  }
  if (rc == 0) return "";
  std::string msg = r.captured_err.str();
  msg = msg.substr(0, msg.find('\n'));
  const std::string prefix = "braver run " + args[1] + ": ";
  if (msg.rfind(prefix, 0) == 0) msg = msg.substr(prefix.size());
  return msg.empty() ? "invalid arguments (exit " + std::to_string(rc) + ")" : msg;
}

std::string BraverExecutable() {
  if (const char* p = std::getenv("BRAVER_PROGRAM"); p != nullptr && *p != '\0') return p;
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the running executable (/proc/self/exe): " + ec.message());
  return p.string();
}

std::unique_ptr<Backend> MakeBackend(const SweepCli& c, const std::string& out_dir) {
  const int jobs = c.jobs > 0 ? c.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const std::string dir = std::filesystem::absolute(out_dir).lexically_normal().string();
  if (c.backend == "parallel") return std::make_unique<ParallelBackend>(jobs, c.point_timeout_s, BraverExecutable(), dir, c.sshlogins);
  if (c.backend == "slurm") {
    SlurmOptions s;
    s.chunk = c.chunk;
    s.partition = c.partition;
    s.time = c.time;
    s.sbatch_args = c.sbatch_args;
    return std::make_unique<SlurmBackend>(s, c.point_timeout_s, BraverExecutable(), dir);
  }
  return std::make_unique<LocalPool>(jobs, c.point_timeout_s);
}

int RunSweepPlan(const SweepPlan& plan, const SweepCli& c, SweepReport* report) {
  SweepOptions o;
  o.out_dir = c.out;
  o.braver_exe = BraverExecutable();
  o.retry_failed = c.retry_failed;
  o.dry_run = c.dry_run;
  o.terminal = isatty(2);
  o.validate = ValidateRunArguments;
  auto backend = MakeBackend(c, c.out);
  SweepRunner runner(o);
  const SweepReport r = runner.Run(plan, *backend, std::cerr);
  if (report) *report = r;
  if (c.dry_run) return 0;
  std::cout << "sweep: " << r.total << " points (" << r.ran << " run now, " << r.skipped << " already done): " << r.ok
            << " ok, " << r.fell << " fell, " << r.failed << " failed; wrote " << c.out << "/results.csv and "
            << c.out << "/results.md\n";
  for (const auto& f : r.failures) std::cerr << "braver sweep: failed: " << f << "\n";
  // The metrics against each axis (scripts/plot_sweep.py); a sweep without plots is still whole.
  if (!c.plots) return r.failed ? 4 : 0;
  const ChildProcess::Captured plot = ChildProcess::Capture({"/usr/bin/python3", DataPath("scripts/plot_sweep.py"), c.out});
  if (plot.exit_status == 0) std::cout << "sweep: wrote " << c.out << "/plot_<axis>.png per axis\n";
  else std::cerr << plot.output << "braver sweep: could not draw the plots (needs /usr/bin/python3 with matplotlib: ./scripts/setup)\n";
  return r.failed ? 4 : 0;
}

int SweepCommand(const std::vector<std::string>& args) {
  for (const auto& a : args)
    if (a == "--exec-point" || a.rfind("--exec-point=", 0) == 0) return ExecPoint(args);
  CLI::App app("Runs the points of a sweep file (diagrams/sweeps/*.yaml; format: README 'Sweeps') as `braver run` "
               "processes into DIR/runs/<id>/; DIR/results.csv has one row per point. Run it again to resume. "
               "`braver sweep push-map --help`: the push-recovery map. Exit 4 if some point failed.",
               "sweep");
  std::string file;
  SweepCli c;
  app.add_option("file", file, "the sweep file (YAML)")->required();
  AddSweepOptions(app, &c);
  if (int rc = Parse(app, args); rc >= 0) return rc;
  return RunSweepPlan(SweepFile::Load(file), c);
}

}  // namespace braver
