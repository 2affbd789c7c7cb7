#include "apps/reproduce_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "apps/cli.h"
#include "apps/output_folder.h"
#include "apps/sweep_command.h"  // BraverExecutable
#include "apps/version.h"
#include "reports/paper_sections.h"
#include "reports/report_writer.h"
#include "reports/experiment_registry.h"
#include "sweeps/child_process.h"
#include "sweeps/local_pool.h"
#include "sweeps/progress.h"
#include "systems/estimators/observer_registry.h"
#include "systems/framework/data_path.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

using Clock = std::chrono::steady_clock;

// Runs `braver reproduce-part NAME --out runs/NAME [...]` for every part through the sweep's
// local pool, `jobs` at a time, with the sweep's progress line on stderr; each part's stdout and
// stderr stay in runs/NAME/. Returns the failed parts with the end of their stderr.
std::vector<std::string> RunJobs(const std::vector<PointJob>& pool_jobs, int jobs) {
  std::vector<std::string> failed;
  Progress progress(std::cerr, ::isatty(2) != 0, static_cast<int>(pool_jobs.size()));
  LocalPool(jobs, /*timeout_s=*/0.0).Run(pool_jobs, [&](const PointJob& j, const PointOutcome& o) {
    progress.Add(o);
    if (o.status() == PointOutcome::Status::kFailed) failed.push_back(j.id + " (" + o.Describe() + "): " + o.stderr_tail);
  });
  progress.Finish();
  return failed;
}

// The parts one after the other in this process (jobs == 1), each into runs/NAME; returns the
// failed ones with their error.
std::vector<std::string> RunPartsHere(const std::vector<std::string>& parts, const std::string& runs, bool quick,
                                      const std::string& extra) {
  PartOptions o;
  o.quick = quick;
  o.extra_observers = SplitList(extra);
  std::vector<std::string> failed;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    std::cerr << "reproduce: part " << parts[i] << " (" << i + 1 << "/" << parts.size() << ")\n";
    try {
      Experiments().RunPart(parts[i], runs + "/" + parts[i], o);
    } catch (const std::exception& e) {
      failed.push_back(parts[i] + ": " + e.what());
    }
  }
  return failed;
}

std::vector<std::string> RunParts(const std::vector<std::string>& parts, const std::string& runs, int jobs, bool quick,
                                  const std::string& extra) {
  if (jobs == 1) return RunPartsHere(parts, runs, quick, extra);
  const std::string exe = BraverExecutable();
  std::vector<PointJob> pool_jobs;
  for (const auto& part : parts) {
    PointJob j;
    j.id = j.key = part;
    j.run_dir = runs + "/" + part;
    PrepareOutputFolder(j.run_dir);
    j.argv = {exe, "reproduce-part", part, "--out", j.run_dir};
    if (quick) j.argv.push_back("--quick");
    if (!extra.empty()) j.argv.insert(j.argv.end(), {"--extra-observers", extra});
    pool_jobs.push_back(j);
  }
  return RunJobs(pool_jobs, jobs);
}

// The coarse push-recovery map (at most 64 walks; quick: 4) as one `braver sweep push-map` job,
// whose own pool runs its points `jobs` at a time.
std::vector<std::string> RunPushMap(const std::string& dir, int jobs, bool quick) {
  PointJob j;
  j.id = j.key = "push-map";
  j.run_dir = dir;
  PrepareOutputFolder(dir);
  j.argv = {BraverExecutable(), "sweep", "push-map", "--out", dir, "--jobs", std::to_string(jobs)};
  const std::vector<std::string> grid =
      quick ? std::vector<std::string>{"--directions", "2", "--impulses", "3,8", "--phases", "1", "--after", "1.5"}
            : std::vector<std::string>{"--directions", "4", "--impulses", "4,6,8,10", "--phases", "4", "--after", "2"};
  j.argv.insert(j.argv.end(), grid.begin(), grid.end());
  std::cerr << "reproduce: the push-recovery map\n";
  return RunJobs({j}, 1);
}

std::string Machine() {
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  std::string cpu;
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  return std::string(host) + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores" + (cpu.empty() ? "" : ", " + cpu);
}

std::string Commit() {
  const std::string v = VersionText();  // "braver X\ncommit: C\ndata: D\n"
  const size_t a = v.find("commit: ") + 8;
  return v.substr(a, v.find('\n', a) - a);
}

std::string UtcNow() {
  const std::time_t now = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return buf;
}

}  // namespace

int ReproducePartCommand(const std::vector<std::string>& args) {
  CLI::App app("One part of `braver reproduce` (run by its pool; see braver reproduce --help).", "reproduce-part");
  std::string name, out, extra;
  PartOptions o;
  app.add_option("name", name, "the part")->required();
  app.add_option("--out", out, "output folder")->required();
  app.add_flag("--quick", o.quick, "shorter runs, fewer seeds");
  app.add_option("--extra-observers", extra, "observers beyond the paper's, run in every estimator comparison");
  if (int rc = Parse(app, args); rc >= 0) return rc;
  o.extra_observers = SplitList(extra);
  PrepareOutputFolder(out);
  Experiments().RunPart(name, out, o);
  return 0;
}

int ReproduceCommand(const std::vector<std::string>& args) {
  CLI::App app("The paper reproduced in one command: every experiment of Sec. IV and V, then DIR/report.html and "
               "DIR/report.md with the paper's figures beside ours and a verdict per claim.",
               "reproduce");
  std::string out = "out/reproduce", extra = "lowlag";
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool quick = false;
  app.add_option("--out", out, "output folder")->capture_default_str();
  app.add_option("--jobs", jobs, "parts run at once as processes (default: the number of cores; 1: one after the other in this process)")
      ->capture_default_str()->check(CLI::Range(1, 256));
  std::string only;
  app.add_option("--only", only, "the experiments to run, comma-separated (default: all, and the push map): " + Experiments().Names(", "));
  app.add_flag("--quick", quick, "shorter runs and fewer seeds: checks the whole pipeline in seconds (not the results)");
  app.add_option("--extra-observers", extra, "observers beyond the paper's to run beside them in every estimator comparison "
                 "(\"\" for none)")->capture_default_str();
  std::string push_map;
  app.add_option("--push-map", push_map, "a push map computed before by `braver sweep push-map --out DIR` to embed instead of the "
                 "coarse one (at most 64 walks) this command computes");
  if (int rc = Parse(app, args); rc >= 0) return rc;
  const std::vector<std::string> experiments = SplitList(only);
  Experiments().Select(experiments);  // InputError naming an unknown one
  for (const auto& e : SplitList(extra)) {
    if (Observers().Parse(e).entry->paper) throw InputError("--extra-observers: '" + e + "' is one of the paper's own observers");
  }
  const PaperResults paper = LoadPaperResults();  // before the runs: a bad file fails now
  if (!push_map.empty() && !std::filesystem::exists(push_map + "/envelope.csv"))
    throw InputError("--push-map '" + push_map + "' holds no envelope.csv: make it with braver sweep push-map --out " + push_map);
  PrepareOutputFolder(out);
  const std::string runs = out + "/runs";
  const auto t0 = Clock::now();
  std::vector<std::string> parts;
  for (const ExperimentPart* p : Experiments().Parts(experiments)) parts.push_back(p->name);
  std::vector<std::string> failed = RunParts(parts, runs, jobs, quick, extra);
  // The push map: with every experiment (or when --push-map names one made before).
  const bool with_push_map = experiments.empty() || !push_map.empty();
  const std::string push_map_dir = push_map.empty() ? runs + "/push-map" : push_map;
  if (push_map.empty() && with_push_map)
    for (const auto& f : RunPushMap(push_map_dir, jobs, quick)) failed.push_back(f);
  if (!failed.empty()) {
    std::cerr << "braver reproduce: parts failed (their output: " << runs << "/<part>/stderr.txt):\n";
    for (const auto& f : failed) std::cerr << "  " << f << "\n";
    return 1;
  }
  const std::string figures = out + "/figures";
  PrepareOutputFolder(figures);
  std::vector<std::string> plot = {"/usr/bin/python3", DataPath("scripts/report_figures.py"), runs, figures};
  for (const auto& f : Experiments().Figures(experiments)) plot.push_back(f);
  const ChildProcess::Captured drawn = ChildProcess::Capture(plot);
  if (drawn.exit_status != 0) {
    std::cerr << "braver reproduce: some plots could not be drawn (needs /usr/bin/python3 with matplotlib):\n" << drawn.output;
  }
  std::vector<Section> sections = Experiments().Sections(runs, paper, experiments);
  if (with_push_map) {
    sections.push_back(PushMapSection(push_map_dir, push_map.empty() ? "runs/push-map" : push_map, paper));
    std::error_code ec;
    std::filesystem::copy_file(push_map_dir + "/envelope.png", figures + "/envelope.png",
                               std::filesystem::copy_options::overwrite_existing, ec);
  }
  ReportHeader h;
  h.commit = Commit();
  h.date = UtcNow();
  h.machine = Machine();
  h.quick = quick;
  h.jobs = jobs;
  h.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::ofstream(out + "/report.md") << ReportMarkdown(h, sections);
  std::ofstream(out + "/report.html") << ReportHtml(h, sections, out, figures);
  std::cout << SummaryTable(sections) << "\nwrote " << out << "/report.html and " << out << "/report.md in " << h.wall_time_s
            << " s\n";
  return 0;
}

}  // namespace braver
