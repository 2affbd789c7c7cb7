#include "apps/log_csv.h"

#include <fstream>
#include <sstream>

#include "systems/framework/input_error.h"

namespace braver {

LogCsv::LogCsv(const std::string& path) : path_(path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read the log '" + path + "'");
  std::string line, cell;
  if (!std::getline(in, line)) throw InputError("the log '" + path + "' is empty");
  std::stringstream header(line);
  while (std::getline(header, cell, ',')) {
    const size_t unit = cell.find(" [");
    names_.push_back(unit == std::string::npos ? cell : cell.substr(0, unit));
    index_[names_.back()] = names_.size() - 1;
  }
  columns_.resize(names_.size());
  long row = 1;
  while (std::getline(in, line)) {
    ++row;
    std::stringstream cells(line);
    for (size_t c = 0; c < names_.size(); ++c) {
      if (!std::getline(cells, cell, ',')) throw InputError("the log '" + path + "' has a short row " + std::to_string(row));
      try {
        columns_[c].push_back(std::stod(cell));
      } catch (const std::exception&) {
        throw InputError("the log '" + path + "' row " + std::to_string(row) + " column '" + names_[c] +
                         "' is not a number: '" + cell + "'");
      }
    }
  }
}

const std::vector<double>& LogCsv::Column(const std::string& name) const {
  const auto it = index_.find(name);
  if (it == index_.end()) throw InputError("the log '" + path_ + "' has no column '" + name + "'");
  return columns_[it->second];
}

}  // namespace braver
