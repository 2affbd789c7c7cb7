#include "apps/reproduce_command.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <thread>

#include "apps/cli.h"
#include "apps/output_folder.h"
#include "apps/version.h"
#include "reports/paper_sections.h"
#include "reports/report_writer.h"
#include "reports/reproduce_parts.h"
#include "systems/framework/data_path.h"
#include "systems/framework/input_error.h"

extern char** environ;

namespace braver {
namespace {

using Clock = std::chrono::steady_clock;

// The braver program the pool runs: $BRAVER_PROGRAM when set (a test binary that calls the
// command in process points it at build/apps/braver), else this very program.
std::string SelfExe() {
  if (const char* p = std::getenv("BRAVER_PROGRAM"); p != nullptr && *p != '\0') return p;
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) throw std::runtime_error("cannot find the running program (/proc/self/exe)");
  buf[n] = '\0';
  return buf;
}

struct Running {
  std::string part;
  Clock::time_point start;
};

// Runs `braver reproduce-part NAME --out runs/NAME [...]` for every part, `jobs` at a time;
// stdout and stderr of each go to runs/NAME/part.log. Returns the names of the failed parts.
std::vector<std::string> RunParts(const std::vector<std::string>& parts, const std::string& runs, int jobs, bool quick,
                                  const std::string& extra) {
  const std::string exe = SelfExe();
  std::map<pid_t, Running> running;
  std::vector<std::string> failed;
  size_t next = 0, done = 0;
  const auto t0 = Clock::now();
  while (next < parts.size() || !running.empty()) {
    while (next < parts.size() && static_cast<int>(running.size()) < jobs) {
      const std::string& part = parts[next++];
      const std::string dir = runs + "/" + part;
      PrepareOutputFolder(dir);
      std::vector<std::string> argv = {exe, "reproduce-part", part, "--out", dir};
      if (quick) argv.push_back("--quick");
      if (!extra.empty()) argv.insert(argv.end(), {"--extra-observers", extra});
      std::vector<char*> cargv;
      for (auto& a : argv) cargv.push_back(a.data());
      cargv.push_back(nullptr);
      posix_spawn_file_actions_t fa;
      posix_spawn_file_actions_init(&fa);
      const std::string log = dir + "/part.log";
      posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      posix_spawn_file_actions_adddup2(&fa, 1, 2);
      pid_t pid = 0;
      const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, cargv.data(), environ);
      posix_spawn_file_actions_destroy(&fa);
      if (rc != 0) throw std::runtime_error("cannot start " + exe + " for part " + part);
      running[pid] = {part, Clock::now()};
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) break;
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const double secs = std::chrono::duration<double>(Clock::now() - it->second.start).count();
    const bool ok = WIFEXITED(status) && (WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 3);
    ++done;
    std::fprintf(stderr, "reproduce: %zu/%zu %-12s %s in %.1f s (%.0f s so far)\n", done, parts.size(), it->second.part.c_str(),
                 ok ? "done" : "FAILED", secs, std::chrono::duration<double>(Clock::now() - t0).count());
    if (!ok) failed.push_back(it->second.part);
    running.erase(it);
  }
  return failed;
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
  RunReproducePart(name, out, o);
  return 0;
}

int ReproduceCommand(const std::vector<std::string>& args) {
  CLI::App app("The paper reproduced in one command: every experiment of Sec. IV and V, then DIR/report.html and "
               "DIR/report.md with the paper's figures beside ours and a verdict per claim.",
               "reproduce");
  std::string out = "out/reproduce", extra;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool quick = false;
  app.add_option("--out", out, "output folder")->capture_default_str();
  app.add_option("--jobs", jobs, "parts run at once (default: the number of cores)")->capture_default_str()->check(CLI::Range(1, 256));
  app.add_flag("--quick", quick, "shorter runs and fewer seeds: checks the whole pipeline in seconds (not the results)");
  app.add_option("--extra-observers", extra, "observers beyond the paper's to run beside them in every estimator comparison");
  if (int rc = Parse(app, args); rc >= 0) return rc;
  for (const auto& e : SplitList(extra)) {
    if (e == "proposed" || e.rfind("gm", 0) == 0) throw InputError("--extra-observers: '" + e + "' is one of the paper's own observers");
  }
  const PaperResults paper = LoadPaperResults();  // before the runs: a bad file fails now
  PrepareOutputFolder(out);
  const std::string runs = out + "/runs";
  const auto t0 = Clock::now();
  const std::vector<std::string> failed = RunParts(ReproducePartNames(), runs, jobs, quick, extra);
  if (!failed.empty()) {
    std::cerr << "braver reproduce: parts failed:";
    for (const auto& f : failed) std::cerr << " " << f << " (" << runs << "/" << f << "/part.log)";
    std::cerr << "\n";
    return 1;
  }
  const std::string figures = out + "/figures";
  PrepareOutputFolder(figures);
  const std::string cmd = "/usr/bin/python3 '" + DataPath("scripts/report_figures.py") + "' '" + runs + "' '" + figures + "'";
  if (std::system(cmd.c_str()) != 0) std::cerr << "braver reproduce: some plots could not be drawn (needs /usr/bin/python3 with matplotlib)\n";
  const std::vector<Section> sections = BuildPaperSections(runs, paper);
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
