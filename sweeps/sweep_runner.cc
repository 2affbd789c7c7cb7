#include "sweeps/sweep_runner.h"

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "sweeps/manifest.h"
#include "sweeps/progress.h"
#include "sweeps/results_writer.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

// The YAML text of `base` (a file, or the defaults when "") with the dotted keys set.
std::string PointConfig(const std::string& base, const std::vector<std::pair<std::string, std::string>>& keys) {
  YAML::Node root;
  if (!base.empty()) {
    try {
      root = YAML::LoadFile(base);
    } catch (const YAML::Exception& e) {
      throw InputError("cannot read the sweep's --config '" + base + "': " + e.msg);
    }
  }
  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  for (const auto& [key, value] : keys) {
    std::vector<std::string> parts;
    for (size_t a = 0; a <= key.size();) {
      const size_t b = std::min(key.find('.', a), key.size());
      parts.push_back(key.substr(a, b - a));
      a = b + 1;
    }
    YAML::Node n = root;
    for (size_t i = 0; i + 1 < parts.size(); ++i) {
      if (!n[parts[i]] || !n[parts[i]].IsMap()) n[parts[i]] = YAML::Node(YAML::NodeType::Map);
      n.reset(n[parts[i]]);
    }
    n[parts.back()] = YAML::Load(value);
  }
  YAML::Emitter e;
  e << root;
  return std::string("# written by braver sweep for one point\n") + e.c_str() + "\n";
}

}  // namespace

SweepRunner::SweepRunner(SweepOptions options) : o_(std::move(options)) {
  if (o_.out_dir.empty()) throw InputError("the sweep needs an output folder: --out DIR");
  o_.out_dir = std::filesystem::absolute(o_.out_dir).lexically_normal().string();
  while (o_.out_dir.size() > 1 && o_.out_dir.back() == '/') o_.out_dir.pop_back();
}

PointJob SweepRunner::Job(const SweepPlan& plan, const SweepPoint& p) const {
  PointJob j;
  j.id = p.id;
  j.key = p.key;
  j.run_dir = Manifest(o_.out_dir).RunDir(p);
  j.argv.push_back(o_.braver_exe);
  j.argv.insert(j.argv.end(), p.args.begin(), p.args.end());
  if (!p.config.empty()) {
    j.argv.push_back("--config");
    j.argv.push_back(j.run_dir + "/config.yaml");
  }
  j.argv.push_back("--out");
  j.argv.push_back(j.run_dir);
  return j;
}

SweepReport SweepRunner::Run(const SweepPlan& plan, Backend& backend, std::ostream& progress) {
  SweepReport r;
  r.total = static_cast<int>(plan.points.size());
  if (plan.points.empty()) throw InputError("the sweep has no points");
  std::filesystem::create_directories(o_.out_dir + "/runs");
  const Manifest manifest(o_.out_dir);
  std::vector<PointJob> jobs;
  jobs.reserve(plan.points.size());
  for (const auto& p : plan.points) {
    PointJob j = Job(plan, p);
    if (!p.config.empty()) {
      std::filesystem::create_directories(j.run_dir);
      std::ofstream(j.run_dir + "/config.yaml") << PointConfig(plan.base_config, p.config);
    }
    if (o_.validate) {
      const std::string bad = o_.validate(std::vector<std::string>(j.argv.begin() + 1, j.argv.end()));
      if (!bad.empty()) {
        throw InputError("point " + std::to_string(p.index) + " (" + p.Label() + "): " + bad +
                         "; nothing was run, fix the sweep file");
      }
    }
    jobs.push_back(std::move(j));
  }
  if (o_.dry_run) {
    for (size_t i = 0; i < jobs.size(); ++i) {
      std::cout << plan.points[i].index << "\t" << plan.points[i].id << "\t" << plan.points[i].Label() << "\t";
      for (size_t k = 0; k < jobs[i].argv.size(); ++k) std::cout << (k ? " " : "") << jobs[i].argv[k];
      std::cout << "\n";
    }
    return r;
  }
  std::vector<std::optional<PointOutcome>> outcomes(plan.points.size());
  std::vector<PointJob> pending;
  std::map<std::string, size_t> index_of;
  for (size_t i = 0; i < plan.points.size(); ++i) {
    outcomes[i] = manifest.Recorded(plan.points[i]);
    const bool rerun = !outcomes[i] || (o_.retry_failed && outcomes[i]->status() == PointOutcome::Status::kFailed);
    if (!rerun || index_of.count(plan.points[i].id)) continue;  // a repeated point runs once
    index_of[plan.points[i].id] = i;
    std::filesystem::create_directories(jobs[i].run_dir);
    jobs[i].Write();
    pending.push_back(jobs[i]);
  }
  r.skipped = r.total - static_cast<int>(pending.size());
  manifest.Write(plan);
  if (r.skipped > 0)
    progress << "braver sweep: " << r.skipped << " of " << r.total << " points already done in " << o_.out_dir
             << (o_.retry_failed ? "" : " (--retry-failed reruns the failed ones)") << "\n";
  if (!pending.empty()) {
    progress << "braver sweep: running " << pending.size() << " points with the " << backend.name() << " backend\n";
    Progress bar(progress, o_.terminal, static_cast<int>(pending.size()));
    const auto start = std::chrono::steady_clock::now();
    backend.Run(pending, [&](const PointJob& j, const PointOutcome& o) {
      bar.Add(o);
      outcomes[index_of.at(j.id)] = o;
    });
    bar.Finish();
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.ran = bar.done();
  }
  // Points repeated in the plan share one run.
  for (size_t i = 0; i < plan.points.size(); ++i)
    if (!outcomes[i] && index_of.count(plan.points[i].id)) outcomes[i] = outcomes[index_of[plan.points[i].id]];
  for (size_t i = 0; i < plan.points.size(); ++i) {
    if (!outcomes[i]) continue;
    switch (outcomes[i]->status()) {
      case PointOutcome::Status::kOk: ++r.ok; break;
      case PointOutcome::Status::kFell: ++r.fell; break;
      default:
        ++r.failed;
        r.failures.push_back("point " + std::to_string(plan.points[i].index) + " (" + plan.points[i].Label() + "): " +
                             outcomes[i]->Describe() + "; stderr: " + jobs[i].StderrPath());
    }
  }
  ResultsWriter::Write(o_.out_dir, plan, outcomes);
  manifest.Write(plan);
  return r;
}

}  // namespace braver
