#include "sweeps/results_writer.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <stdexcept>

#include "sweeps/flat_json.h"

namespace braver {

std::string ResultsWriter::CsvCell(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void ResultsWriter::Write(const std::string& dir, const SweepPlan& plan,
                          const std::vector<std::optional<PointOutcome>>& outcomes) {
  // Summary fields of every point, and their union in first-seen order.
  std::vector<std::map<std::string, std::string>> summaries(plan.points.size());
  std::vector<std::string> fields;
  std::map<std::string, bool> known;
  for (size_t i = 0; i < plan.points.size(); ++i) {
    for (auto& [k, v] : ReadFlatJson(dir + "/runs/" + plan.points[i].id + "/summary.json")) {
      if (!known[k]) {
        known[k] = true;
        fields.push_back(k);
      }
      summaries[i][k] = v;
    }
  }
  std::ofstream csv(dir + "/results.csv");
  csv << "point,id";
  for (const auto& a : plan.axis_names) csv << "," << CsvCell(a);
  csv << ",status,exit_status";
  for (const auto& f : fields) {
    // A field named like an axis (the `engine` of an --engine axis) gets its own column name.
    const bool clash = std::find(plan.axis_names.begin(), plan.axis_names.end(), f) != plan.axis_names.end();
    csv << "," << CsvCell(clash ? "summary." + f : f);
  }
  csv << ",point_wall_s,run_dir,error\n";
  int ok = 0, fell = 0, failed = 0, pending = 0;
  for (size_t i = 0; i < plan.points.size(); ++i) {
    const SweepPoint& p = plan.points[i];
    const auto& o = outcomes[i];
    csv << p.index << "," << p.id;
    for (const auto& [_, v] : p.axis_values) csv << "," << CsvCell(v);
    std::string error;
    if (o && o->status() == PointOutcome::Status::kFailed) {
      error = o->Describe();
      std::string tail = o->stderr_tail;
      for (size_t k = 0; (k = tail.find('\n', k)) != std::string::npos;) tail.replace(k, 1, " | ");
      if (!tail.empty()) error += ": " + tail;
    }
    csv << "," << (o ? o->StatusName() : "pending") << "," << (o ? std::to_string(o->exit_status) : "");
    for (const auto& f : fields) {
      const auto it = summaries[i].find(f);
      csv << "," << (it == summaries[i].end() ? "" : CsvCell(it->second));
    }
    char wall[32] = "";
    if (o) std::snprintf(wall, sizeof wall, "%.4g", o->wall_s);
    csv << "," << wall << ",runs/" << p.id << "," << CsvCell(error) << "\n";
    if (!o) ++pending;
    else if (o->status() == PointOutcome::Status::kOk) ++ok;
    else if (o->status() == PointOutcome::Status::kFell) ++fell;
    else ++failed;
  }
  if (!csv.flush()) throw std::runtime_error("cannot write " + dir + "/results.csv");

  std::ofstream md(dir + "/results.md");
  md << "Sweep of `braver run " << plan.scenario << "`: " << plan.points.size() << " points, " << ok << " ok, " << fell
     << " fell, " << failed << " failed" << (pending ? ", " + std::to_string(pending) + " not run" : "")
     << " (every field: results.csv)\n\n| point |";
  for (const auto& a : plan.axis_names) md << " " << a << " |";
  md << " status |";
  for (const auto& c : plan.table_columns) md << " " << c << " |";
  md << " wall s | run |\n|---|";
  for (size_t k = 0; k < plan.axis_names.size() + plan.table_columns.size(); ++k) md << "---|";
  md << "---|---|---|\n";
  const size_t shown = plan.table_columns.empty() ? std::min<size_t>(plan.points.size(), 50) : plan.points.size();
  for (size_t i = 0; i < shown; ++i) {
    const SweepPoint& p = plan.points[i];
    const auto& o = outcomes[i];
    md << "| " << p.index << " |";
    for (const auto& [_, v] : p.axis_values) md << " " << v << " |";
    char wall[32] = "";
    if (o) std::snprintf(wall, sizeof wall, "%.3g", o->wall_s);
    md << " " << (o ? (o->status() == PointOutcome::Status::kFailed ? o->Describe() : o->StatusName()) : "not run") << " |";
    for (const auto& c : plan.table_columns) {
      const auto it = summaries[i].find(c);
      std::string cell = it == summaries[i].end() ? "" : it->second;
      for (char& ch : cell)
        if (ch == '|' || ch == '\n') ch = '/';
      char num[32];
      char* end = nullptr;
      const double v = cell.empty() ? 0.0 : std::strtod(cell.c_str(), &end);
      if (!cell.empty() && end && *end == '\0') {  // numbers to 4 significant digits
        std::snprintf(num, sizeof num, "%.4g", v);
        cell = num;
      }
      md << " " << cell << " |";
    }
    md << " " << wall << " | runs/" << p.id << " |\n";
  }
  if (shown < plan.points.size()) md << "\n(" << plan.points.size() - shown << " more rows in results.csv)\n";
}

}  // namespace braver
