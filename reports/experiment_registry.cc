#include "reports/experiment_registry.h"

#include <algorithm>
#include <filesystem>

#include "reports/paper_experiments.h"
#include "systems/framework/input_error.h"

namespace braver {

const ExperimentEntry& ExperimentRegistry::Add(ExperimentEntry entry) {
  if (entry.parts.empty()) throw InputError("experiment '" + entry.name + "' has no parts");
  if (!entry.section) throw InputError("experiment '" + entry.name + "' has no section rule");
  for (const auto& p : entry.parts) {
    if (p.name.empty() || !p.run) throw InputError("experiment '" + entry.name + "': a part without a name or a run function");
    for (const auto& e : entries())
      for (const auto& q : e.parts)
        if (q.name == p.name) throw InputError("experiment '" + entry.name + "': part '" + p.name + "' is also experiment '" + e.name + "''s");
  }
  return Register(std::move(entry));
}

std::vector<const ExperimentEntry*> ExperimentRegistry::Select(const std::vector<std::string>& only) const {
  for (const auto& n : only) Get(n);  // InputError naming an unknown one
  std::vector<const ExperimentEntry*> v;
  for (const auto& e : entries())
    if (only.empty() || std::find(only.begin(), only.end(), e.name) != only.end()) v.push_back(&e);
  return v;
}

std::vector<const ExperimentPart*> ExperimentRegistry::Parts(const std::vector<std::string>& only) const {
  std::vector<const ExperimentPart*> v;
  for (const ExperimentEntry* e : Select(only))
    for (const auto& p : e->parts) v.push_back(&p);
  std::stable_sort(v.begin(), v.end(), [](const ExperimentPart* a, const ExperimentPart* b) { return a->cost > b->cost; });
  return v;
}

const ExperimentPart& ExperimentRegistry::Part(const std::string& name) const {
  std::string valid;
  for (const ExperimentPart* p : Parts()) {
    if (p->name == name) return *p;
    valid += (valid.empty() ? "" : ", ") + p->name;
  }
  throw InputError("unknown reproduction part '" + name + "'; valid parts: " + valid);
}

void ExperimentRegistry::RunPart(const std::string& name, const std::string& out, const PartOptions& options) const {
  const ExperimentPart& p = Part(name);
  std::filesystem::create_directories(out);
  p.run(out, options);
}

std::vector<Section> ExperimentRegistry::Sections(const std::string& runs_dir, const PaperResults& paper,
                                                  const std::vector<std::string>& only) const {
  std::vector<Section> sections;
  for (const ExperimentEntry* e : Select(only)) {
    std::vector<Metrics> metrics;
    for (const auto& p : e->parts) metrics.push_back(Metrics::ReadJson(runs_dir + "/" + p.name + "/metrics.json"));
    sections.push_back(e->section(metrics, paper));
  }
  return sections;
}

std::vector<std::string> ExperimentRegistry::Figures(const std::vector<std::string>& only) const {
  std::vector<std::string> v;
  for (const ExperimentEntry* e : Select(only))
    if (!e->figure.empty()) v.push_back(e->figure);
  return v;
}

ExperimentRegistry& Experiments() { return ProcessRegistry<ExperimentRegistry>(RegisterPaperExperiments); }

}  // namespace braver
