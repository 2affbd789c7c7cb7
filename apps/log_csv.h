#pragma once
// LogCsv: a log.csv written by LogSink read back (one header row of `name [unit]` or `name`
// cells, then rows of numbers), column by name without the unit. For commands that compare
// runs written by other commands.
#include <map>
#include <string>
#include <vector>

namespace braver {

class LogCsv {
 public:
  // Throws InputError naming the file when it cannot be read or a cell is not a number.
  explicit LogCsv(const std::string& path);
  bool Has(const std::string& name) const { return index_.count(name) > 0; }
  // The column `name` (InputError naming the file and column when absent).
  const std::vector<double>& Column(const std::string& name) const;
  const std::vector<std::string>& names() const { return names_; }
  size_t rows() const { return columns_.empty() ? 0 : columns_[0].size(); }

 private:
  std::string path_;
  std::vector<std::string> names_;
  std::map<std::string, size_t> index_;
  std::vector<std::vector<double>> columns_;
};

}  // namespace braver
