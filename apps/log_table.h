#pragma once
// LogTable: a log.csv read back (the format LogSink::WriteCsv writes): one header row whose
// cells are `name [unit]` or `name`, then one row of numbers per sample; columns in file order.
// Read throws InputError naming the file and line for a missing file, an empty file, a row
// with the wrong number of cells or a cell that is not a number ("nan" and "inf" are numbers).
// Columns are found by name without the unit: Find gives the index, Column the values.
// FromLog takes a run's log in memory instead: the same values as its CSV read back (WriteCsv
// writes the shortest text that reads back exactly).
#include <string>
#include <vector>

#include "systems/framework/context.h"
#include "systems/framework/log_sink.h"

namespace braver {

class LogTable {
 public:
  static LogTable Read(const std::string& path);
  // `name` stands for the log in errors (e.g. "the simbody run's log").
  static LogTable FromLog(const LogSink& log, const Context& context, const std::string& name);

  const std::vector<std::string>& names() const { return names_; }
  const std::vector<std::string>& units() const { return units_; }  // "" for unitless columns
  // columns()[c][r]: column c (file order), row r.
  const std::vector<std::vector<double>>& columns() const { return columns_; }
  std::size_t rows() const { return columns_.empty() ? 0 : columns_[0].size(); }
  // The index of column `name`, or -1.
  int Find(const std::string& name) const;
  bool Has(const std::string& name) const { return Find(name) >= 0; }
  // The column `name` (InputError naming the file and the column when absent).
  const std::vector<double>& Column(const std::string& name) const;

 private:
  std::string path_;
  std::vector<std::string> names_, units_;
  std::vector<std::vector<double>> columns_;
};

}  // namespace braver
