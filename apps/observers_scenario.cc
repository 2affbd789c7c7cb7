#include "apps/observers_scenario.h"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "apps/cli.h"
#include "apps/output_folder.h"
#include "apps/sweep_command.h"
#include "sweeps/local_pool.h"
#include "sweeps/progress.h"
#include "systems/estimators/observer_registry.h"
#include "diagrams/observer_comparison.h"
#include "diagrams/walk_loop.h"
#include "diagrams/walk_run.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

std::string Markdown(const ObserverComparison& c, const ObserverComparisonOptions& o) {
  std::ostringstream s;
  const std::string channel = ObserverColumn(c.estimate_pattern, "<observer>");
  s << "Observer comparison (paper Sec. IV-C, Table I): " << o.disturbance << ", " << o.runs << " runs of " << o.duration_s
    << " s at " << o.speed << " m/s, gyro noise " << o.gyro_noise << " rad/s (eq. 32), MSE of " << channel
    << " against " << c.truth_column << " after " << o.t0_s << " s, in (" << c.unit << ")^2\n\n";
  s << "| observer | MSE (mean over runs) | Var (of the MSE over runs) |\n|---|---|---|\n";
  char line[160];
  for (const auto& sc : c.scores) {
    std::snprintf(line, sizeof line, "| %s | %.4f | %.6f |\n", sc.name.c_str(), sc.mse_mean, sc.mse_var);
    s << line;
  }
  if (c.falls) s << "\nThe robot fell in " << c.falls << " of the runs.\n";
  return s.str();
}

// The runs as `braver run observers --runs 1 --first-seed S` processes through the sweep's local
// pool (DIR/runs/seed<S>/), each one's MSE read back from its table.csv (numbers there read back
// exactly); the same table as in process.
ObserverComparison ComparePooled(const ObserverComparisonOptions& o, const std::string& observers, int jobs,
                                 const std::string& out) {
  ObserverComparison c = EmptyComparison(o);
  auto num = [](double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", x);
    return std::string(b);
  };
  std::vector<PointJob> runs;
  for (int r = 0; r < o.runs; ++r) {
    const unsigned long seed = o.first_seed + static_cast<unsigned long>(r);
    PointJob j;
    j.id = "seed" + std::to_string(seed);
    j.key = j.id;
    j.run_dir = out + "/runs/" + j.id;
    PrepareOutputFolder(j.run_dir);
    j.argv = {BraverExecutable(), "run", "observers", "--runs", "1", "--first-seed", std::to_string(seed),
              "--disturbance", o.disturbance, "--observers", observers, "--gyro-noise", num(o.gyro_noise),
              "--duration", num(o.duration_s), "--from", num(o.t0_s), "--speed", num(o.speed), "--engine", PlantEngineName(o.engine), "--out", j.run_dir};
    runs.push_back(j);
  }
  std::vector<std::string> failures;
  Progress bar(std::cerr, isatty(2), o.runs);
  LocalPool(jobs, 0.0).Run(runs, [&](const PointJob& j, const PointOutcome& out) {
    bar.Add(out);
    if (out.status() == PointOutcome::Status::kFell) ++c.falls;
    if (out.status() == PointOutcome::Status::kFailed) failures.push_back(j.id + ": " + out.Describe() + ": " + out.stderr_tail);
  });
  bar.Finish();
  if (!failures.empty()) throw std::runtime_error("observer runs failed: " + failures.front());
  for (const auto& j : runs) {
    std::ifstream f(j.run_dir + "/table.csv");
    std::string line;
    std::getline(f, line);  // header
    for (auto& sc : c.scores) {
      if (!std::getline(f, line) || line.rfind(sc.name + ",", 0) != 0)
        throw std::runtime_error(j.run_dir + "/table.csv has no row for " + sc.name);
      sc.mse.push_back(std::stod(line.substr(line.rfind(',') + 1)));
    }
  }
  FinishScores(&c);
  return c;
}

}  // namespace

int ObserversScenario(const std::vector<std::string>& args) {
  CLI::App app("The paper's observer comparison (Sec. IV-C, Fig. 7, Table I): the walk repeated with seeded gyro "
               "noise (eq. 32), every observer side by side; MSE and its variance over the runs (eq. 33).",
               "run observers");
  ObserverComparisonOptions o;
  std::string out = "out/observers", observers;
  for (const auto& obs : o.observers) observers += (observers.empty() ? "" : ",") + obs;  // Table I + lowlag
  app.add_option("--out", out, "output folder")->capture_default_str();
  app.add_option("--runs", o.runs, "number of runs (seeds first-seed, first-seed + 1, ...)")->capture_default_str()->check(CLI::Range(1, 1000));
  app.add_option("--disturbance", o.disturbance, "the disturbance (one spec; its kind and axis choose the channel compared)")->capture_default_str();
  app.add_option("--observers", observers, "observers side by side, comma-separated specs: " + Observers().Forms(", "))->capture_default_str();
  app.add_option("--gyro-noise", o.gyro_noise, "gyro noise standard deviation, rad/s (eq. 32: 1)")->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--duration", o.duration_s, "simulated time of each run, s")->capture_default_str()->check(CLI::Range(0.5, 600.0));
  app.add_option("--from", o.t0_s, "the MSE is taken after this time, s")->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--speed", o.speed, "commanded forward speed, m/s")->capture_default_str()->check(CLI::Range(kMinWalkSpeed, kMaxWalkSpeed));
  app.add_option("--first-seed", o.first_seed, "seed of the first run")->capture_default_str();
  int jobs = 0;
  app.add_option("--jobs", jobs, "run the runs as processes, this many at once (0: one after the other in this process)")
      ->capture_default_str()->check(CLI::Range(0, 4096));
  bool validate = false;
  app.add_flag("--validate", validate, "check every flag and value and exit 0 without running");
  AddEngineOption(app, &o.engine);
  if (int rc = Parse(app, args); rc >= 0) return rc;
  o.observers = SplitList(observers);
  for (const auto& obs : o.observers) Observers().Parse(obs);  // InputError on a bad name
  if (!(o.t0_s < o.duration_s)) throw InputError("--from must be before the end of the run (--duration)");
  if (validate) return 0;
  PrepareOutputFolder(out);
  const ObserverComparison c = jobs > 0 ? ComparePooled(o, observers, jobs, out) : CompareObservers(o);
  std::ofstream csv(out + "/table.csv");
  csv << "observer,mse_mean,mse_var";
  for (int r = 0; r < o.runs; ++r) csv << ",mse_run" << r + 1;
  csv << "\n";
  auto exact = [](double x) {  // the shortest text that reads back as x
    char b[32];
    return std::string(b, std::to_chars(b, b + sizeof b, x).ptr);
  };
  for (const auto& sc : c.scores) {
    csv << sc.name << "," << exact(sc.mse_mean) << "," << exact(sc.mse_var);
    for (double m : sc.mse) csv << "," << exact(m);
    csv << "\n";
  }
  const std::string md = Markdown(c, o);
  std::ofstream(out + "/table.md") << md;
  std::cout << md << "\nwrote " << out << "/table.csv and " << out << "/table.md\n";
  return c.falls ? 3 : 0;
}

}  // namespace braver
