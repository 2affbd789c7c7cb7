#include "apps/log_diff.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace braver {
namespace {

double Difference(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0.0 : std::numeric_limits<double>::infinity();
  if (a == b) return 0.0;  // equal infinities too
  return std::abs(a - b);  // inf if one is infinite
}

}  // namespace

LogDiff::LogDiff(const LogTable& a, const LogTable& b) {
  if (a.rows() != b.rows()) {
    structure_.push_back("row counts differ: " + std::to_string(a.rows()) + " and " + std::to_string(b.rows()) +
                         " (the first " + std::to_string(std::min(a.rows(), b.rows())) + " rows compared)");
  }
  const std::size_t rows = std::min(a.rows(), b.rows());
  for (std::size_t c = 0; c < a.names().size(); ++c) {
    const int j = b.Find(a.names()[c]);
    if (j < 0) {
      structure_.push_back("column '" + a.names()[c] + "' is only in the first log");
      continue;
    }
    if (a.units()[c] != b.units()[j]) {
      structure_.push_back("column '" + a.names()[c] + "' has unit '" + a.units()[c] + "' and '" + b.units()[j] + "'");
    }
    Column col;
    col.name = a.names()[c];
    const std::vector<double>& x = a.columns()[c];
    const std::vector<double>& y = b.columns()[j];
    for (std::size_t r = 0; r < rows; ++r) {
      const double d = Difference(x[r], y[r]);
      if (d == 0.0) continue;
      const double scale = std::max({std::abs(x[r]), std::abs(y[r]), 1.0});
      col.max_rel = std::max(col.max_rel, std::isfinite(scale) ? d / scale : d);
      if (d > col.max_abs || col.row < 0) {
        col.max_abs = d;
        col.row = static_cast<long>(r);
        col.time = a.columns().empty() ? 0.0 : a.columns()[0][r];
      }
    }
    columns_.push_back(col);
  }
  for (const std::string& name : b.names()) {
    if (a.Find(name) < 0) structure_.push_back("column '" + name + "' is only in the second log");
  }
}

bool LogDiff::Equal(double tolerance) const {
  if (!structure_.empty()) return false;
  return std::all_of(columns_.begin(), columns_.end(), [&](const Column& c) { return c.max_rel <= tolerance; });
}

std::string LogDiff::Report(double tolerance) const {
  std::vector<Column> moved;
  for (const Column& c : columns_) {
    if (c.max_rel > tolerance) moved.push_back(c);
  }
  std::sort(moved.begin(), moved.end(), [](const Column& p, const Column& q) { return p.max_rel > q.max_rel; });
  std::ostringstream o;
  o.precision(3);
  for (const std::string& s : structure_) o << "structure: " << s << "\n";
  if (moved.empty()) {
    o << "equal to " << tolerance << " (relative) in all " << columns_.size() << " common columns\n";
    return o.str();
  }
  o << moved.size() << " of " << columns_.size() << " columns differ by more than " << tolerance << " (relative):\n\n";
  o << "| column | max abs diff | max rel diff | at t [s] |\n|---|---|---|---|\n";
  for (const Column& c : moved) o << "| " << c.name << " | " << c.max_abs << " | " << c.max_rel << " | " << c.time << " |\n";
  return o.str();
}

}  // namespace braver
