#pragma once
// LogSink: records chosen ports at its period into storage preallocated for a maximum
// duration, and writes them as CSV. The first column is `t` (s); each channel adds its columns.
// CSV header cells are `name [unit]` (just `name` when the unit is empty); numbers are written
// in the shortest form that reads back exactly, so equal runs give byte-identical files.
//
// Channels are added before the sink goes into a diagram: AddChannel<T>(name, columns, units)
// returns the input port to connect. Recording never allocates; rows beyond the capacity are
// counted in dropped_rows() rather than stored.
#include <string>
#include <vector>

#include "systems/framework/context.h"
#include "systems/framework/log_traits.h"
#include "systems/framework/system.h"

namespace braver {

class LogSink final : public System {
 public:
  // period_s > 0: recording period; max_duration_s: how long a run it must hold.
  LogSink(std::string name, double period_s, double max_duration_s);
  std::string kind() const override { return "LogSink"; }

  // `columns` and `units` have LogTraits<T>::kSize entries (units may be empty: no units).
  template <class T>
  InputPort<T> AddChannel(const std::string& name, const std::vector<std::string>& columns,
                          std::vector<std::string> units = {}) {
    CheckColumns(name, columns, units, LogTraits<T>::kSize);
    InputPort<T> port = DeclareInput<T>(name);
    channels_.push_back({port.index, static_cast<int>(columns_.size()), LogTraits<T>::kSize,
                         [](const void* v, double* out) { LogTraits<T>::Write(*static_cast<const T*>(v), out); }});
    for (size_t i = 0; i < columns.size(); ++i) {
      columns_.push_back(columns[i]);
      units_.push_back(units.empty() ? "" : units[i]);
    }
    return port;
  }

  void Update(Context& ctx) const override;

  // Column names, `t` first.
  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::string>& units() const { return units_; }
  // Index of a column by name; throws InputError listing the columns if there is none.
  int Column(const std::string& name) const;
  long num_rows(const Context& ctx) const;
  long dropped_rows(const Context& ctx) const;
  // The rows it holds before it drops any.
  long capacity_rows() const { return capacity_rows_; }
  // Entry of row `row`, column `col`.
  double value(const Context& ctx, long row, int col) const;
  // One column over all rows.
  std::vector<double> Series(const Context& ctx, const std::string& column) const;
  // Throws InputError naming the path if it cannot be written.
  void WriteCsv(const Context& ctx, const std::string& path) const;

 private:
  struct Channel {
    int input;
    int offset;  // first column (0 is t)
    int size;
    void (*write)(const void*, double*);
  };
  struct Data {
    std::vector<double> values;  // rows x columns, row-major, preallocated
    long rows = 0;
    long dropped = 0;
  };
  void CheckColumns(const std::string& name, const std::vector<std::string>& columns,
                    const std::vector<std::string>& units, int size) const;

  long capacity_rows_;
  std::vector<Channel> channels_;
  std::vector<std::string> columns_{"t"};
  std::vector<std::string> units_{"s"};
  StateIndex<Data> data_;
};

}  // namespace braver
