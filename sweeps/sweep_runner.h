#pragma once
// SweepRunner: runs a SweepPlan into a folder with a Backend.
//   1. every point is validated (`validate` returns "" or the message of what is wrong with its
//      arguments) before anything runs: the first bad point is an InputError naming the point,
//      its axis values and the message (which names the flag);
//   2. points whose outcome is already recorded (Manifest) are skipped; with retry_failed the
//      failed ones run again;
//   3. the rest run with the backend, each as `<braver_exe> run SCENARIO ... [--config
//      <run dir>/config.yaml] --out <run dir>` (config.yaml: the base config with the point's
//      config keys set), with progress on `progress`;
//   4. results.csv / results.md (ResultsWriter) and manifest.tsv are written.
// dry_run prints the points (index, id, axis values, command) after validation and runs none.
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "sweeps/backend.h"
#include "sweeps/sweep_plan.h"

namespace braver {

struct SweepOptions {
  std::string out_dir;     // the sweep folder (made absolute)
  std::string braver_exe;  // the executable every point runs
  bool retry_failed = false;
  bool dry_run = false;
  bool terminal = false;   // progress as a redrawn bar (stderr is a terminal)
  std::function<std::string(const std::vector<std::string>& args)> validate;  // args: point argv without the executable
};

struct SweepReport {
  int total = 0, skipped = 0, ran = 0, ok = 0, fell = 0, failed = 0;  // ok/fell/failed: over all points
  std::vector<std::string> failures;  // "point 3 (amp=20): exit 1; stderr: DIR/runs/<id>/stderr.txt"
  double wall_s = 0.0;                // s, of the points run now
};

class SweepRunner {
 public:
  explicit SweepRunner(SweepOptions options);
  SweepReport Run(const SweepPlan& plan, Backend& backend, std::ostream& progress);
  // The job of one point: writes its config file when it has config keys.
  PointJob Job(const SweepPlan& plan, const SweepPoint& p) const;

 private:
  SweepOptions o_;
};

}  // namespace braver
