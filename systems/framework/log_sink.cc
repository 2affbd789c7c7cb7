#include "systems/framework/log_sink.h"

#include <charconv>
#include <cmath>
#include <fstream>

namespace braver {

LogSink::LogSink(std::string name, double period_s, double max_duration_s) : System(std::move(name)) {
  if (!(period_s > 0.0) || !std::isfinite(period_s)) {
    throw InputError("log sink '" + this->name() + "': period must be > 0 s, got " + std::to_string(period_s));
  }
  if (!(max_duration_s >= 0.0) || !std::isfinite(max_duration_s)) {
    throw InputError("log sink '" + this->name() + "': max duration must be >= 0 s");
  }
  DeclarePeriod(period_s);
  capacity_rows_ = static_cast<long>(std::floor(max_duration_s / period_s + 1e-9)) + 2;
  // The data's size depends on the channels, added after construction: size it when made.
  data_ = DeclareState<Data>("rows", [this] {
    Data d;
    d.values.reserve(static_cast<size_t>(capacity_rows_) * columns_.size());
    return d;
  });
}

void LogSink::CheckColumns(const std::string& name, const std::vector<std::string>& columns,
                           const std::vector<std::string>& units, int size) const {
  if (static_cast<int>(columns.size()) != size || (!units.empty() && static_cast<int>(units.size()) != size)) {
    throw InputError("log sink '" + this->name() + "', channel '" + name + "': needs " +
                     std::to_string(size) + " column names (and as many units, or none), got " +
                     std::to_string(columns.size()) + " names and " + std::to_string(units.size()) + " units");
  }
  for (const auto& c : columns) {
    for (const auto& existing : columns_) {
      if (c == existing) throw InputError("log sink '" + this->name() + "': column '" + c + "' added twice");
    }
  }
}

void LogSink::Update(Context& ctx) const {
  Data& d = ctx.mutable_state(data_);
  if (d.rows >= capacity_rows_) {
    ++d.dropped;
    return;
  }
  const size_t start = d.values.size();
  d.values.resize(start + columns_.size());  // within the reserved capacity: no allocation
  double* row = d.values.data() + start;
  row[0] = ctx.time();
  for (const Channel& c : channels_) c.write(ctx.input_raw(c.input), row + c.offset);
  ++d.rows;
}

int LogSink::Column(const std::string& name) const {
  for (size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i] == name) return static_cast<int>(i);
  std::string all;
  for (const auto& c : columns_) all += (all.empty() ? "" : ", ") + c;
  throw InputError("log '" + this->name() + "' has no column '" + name + "'; columns: " + all);
}

long LogSink::num_rows(const Context& ctx) const { return ctx.state(data_).rows; }
long LogSink::dropped_rows(const Context& ctx) const { return ctx.state(data_).dropped; }

double LogSink::value(const Context& ctx, long row, int col) const {
  return ctx.state(data_).values[static_cast<size_t>(row) * columns_.size() + col];
}

std::vector<double> LogSink::Series(const Context& ctx, const std::string& column) const {
  const int c = Column(column);
  std::vector<double> s(num_rows(ctx));
  for (long r = 0; r < num_rows(ctx); ++r) s[r] = value(ctx, r, c);
  return s;
}

void LogSink::WriteCsv(const Context& ctx, const std::string& path) const {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw InputError("cannot write the log to '" + path + "': check that its folder exists and is writable");
  for (size_t i = 0; i < columns_.size(); ++i) {
    f << (i ? "," : "") << columns_[i];
    if (!units_[i].empty()) f << " [" << units_[i] << "]";
  }
  f << "\n";
  const Data& d = ctx.state(data_);
  char buf[64];
  for (long r = 0; r < d.rows; ++r) {
    for (size_t c = 0; c < columns_.size(); ++c) {
      const double v = d.values[static_cast<size_t>(r) * columns_.size() + c];
      auto res = std::to_chars(buf, buf + sizeof buf, v);
      if (c) f.put(',');
      f.write(buf, res.ptr - buf);
    }
    f.put('\n');
  }
  if (!f) throw InputError("writing the log to '" + path + "' failed (disk full?)");
}

}  // namespace braver
