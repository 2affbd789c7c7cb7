#include "apps/log_table.h"

#include <cerrno>
#include <cstdlib>
#include <fstream>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

}  // namespace

LogTable LogTable::FromLog(const LogSink& log, const Context& context, const std::string& name) {
  LogTable t;
  t.path_ = name;
  t.names_ = log.columns();
  t.units_ = log.units();
  for (std::size_t c = 0; c < t.names_.size(); ++c) t.columns_.push_back(log.Series(context, t.names_[c]));
  return t;
}

LogTable LogTable::Read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read the log '" + path + "': the file does not exist or is not readable");
  LogTable t;
  t.path_ = path;
  std::string line;
  if (!std::getline(in, line) || Trim(line).empty())
    throw InputError("the log '" + path + "' is empty: expected a header row 't [s],...' (written by braver run)");
  for (const std::string& raw : SplitCells(line)) {
    const std::string cell = Trim(raw);
    const auto open = cell.find(" [");
    if (open != std::string::npos && cell.back() == ']') {
      t.names_.push_back(cell.substr(0, open));
      t.units_.push_back(cell.substr(open + 2, cell.size() - open - 3));
    } else {
      t.names_.push_back(cell);
      t.units_.push_back("");
    }
  }
  t.columns_.resize(t.names_.size());
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (Trim(line).empty()) continue;
    const std::vector<std::string> cells = SplitCells(line);
    if (cells.size() != t.names_.size())
      throw InputError("the log '" + path + "', line " + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                       " cells for " + std::to_string(t.names_.size()) + " header columns");
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string cell = Trim(cells[c]);
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(cell.c_str(), &end);
      if (cell.empty() || end != cell.c_str() + cell.size())
        throw InputError("the log '" + path + "', line " + std::to_string(line_no) + ", column '" + t.names_[c] +
                         "': '" + cell + "' is not a number");
      t.columns_[c].push_back(v);
    }
  }
  return t;
}

int LogTable::Find(const std::string& name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return static_cast<int>(i);
  return -1;
}

const std::vector<double>& LogTable::Column(const std::string& name) const {
  const int i = Find(name);
  if (i < 0) throw InputError("the log '" + path_ + "' has no column '" + name + "'");
  return columns_[static_cast<std::size_t>(i)];
}

}  // namespace braver
