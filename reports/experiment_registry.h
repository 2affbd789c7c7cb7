#pragma once
// The experiment registry: the one place that knows the report's experiments (`braver
// reproduce`). An entry is one section of the report: its parts (runs that write a folder with
// log.csv and metrics.json, each runnable alone as `braver reproduce-part NAME`), the rule that
// turns the parts' metrics into the section's rows and verdicts, and the function of
// scripts/report_figures.py that draws its plot. Adding an experiment is one Add():
//
//   Experiments().Add({.name = "mine", .summary = "...",
//                      .parts = {{.name = "mine", .run = RunMine, .cost = 1}},
//                      .section = [](const std::vector<Metrics>& m, const PaperResults& p) { ... },
//                      .figure = ""});
//
// The paper's experiments are registered by paper_experiments.h, in the report's order.
#include <functional>
#include <string>
#include <vector>

#include "reports/metrics.h"
#include "reports/paper_results.h"
#include "reports/reproduce_parts.h"
#include "reports/section.h"
#include "systems/framework/named_registry.h"

namespace braver {

struct ExperimentPart {
  std::string name{};  // the run folder and `braver reproduce-part` name, e.g. "fig5-force"
  std::function<void(const std::string& out, const PartOptions& options)> run{};
  double cost = 1.0;   // relative cost: a pool starts the costliest parts first
};

struct ExperimentEntry {
  std::string name{};     // the section id, e.g. "fig5"
  std::string summary{};  // one line
  std::vector<ExperimentPart> parts{};
  // The section from the parts' metrics (DIR/<part>/metrics.json), in `parts` order.
  std::function<Section(const std::vector<Metrics>& parts, const PaperResults& paper)> section{};
  std::string figure{};   // the function of scripts/report_figures.py drawing its plot; "" for none
};

class ExperimentRegistry : public NamedRegistry<ExperimentEntry> {
 public:
  ExperimentRegistry() : NamedRegistry<ExperimentEntry>("experiment") {}
  // InputError for an entry without parts or a section rule, or a part name already taken.
  const ExperimentEntry& Add(ExperimentEntry entry);
  // The experiments named in `only` (every one when empty), in registration order; InputError
  // naming an unknown one.
  std::vector<const ExperimentEntry*> Select(const std::vector<std::string>& only) const;
  // Their parts, costliest first (ties in registration order).
  std::vector<const ExperimentPart*> Parts(const std::vector<std::string>& only = {}) const;
  // InputError "unknown reproduction part 'x'; valid parts: ..." when unknown.
  const ExperimentPart& Part(const std::string& name) const;
  // Runs one part into `out` (created).
  void RunPart(const std::string& name, const std::string& out, const PartOptions& options) const;
  // Each selected experiment's section from runs_dir/<part>/metrics.json.
  std::vector<Section> Sections(const std::string& runs_dir, const PaperResults& paper, const std::vector<std::string>& only = {}) const;
  // The figure functions of the selected experiments (those that have one).
  std::vector<std::string> Figures(const std::vector<std::string>& only = {}) const;
};

// The process's registry: the paper's experiments registered on first use; a program or test
// adds its own before it runs `reproduce`.
ExperimentRegistry& Experiments();

}  // namespace braver
