#pragma once
// BlockRegistry: block type names -> factories, so that a text spec can say `type: LowPassFilter`.
// Registries are plain objects filled explicitly (no static-initialisation tricks): each layer
// offers a Register...Blocks(BlockRegistry&) function and diagrams/ builds the full registry.
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "systems/framework/log_sink.h"
#include "systems/framework/params.h"
#include "systems/framework/system.h"

namespace braver {

// The struct types a LogSink channel of a text spec may record besides vectors
// (`{name: health_base, type: EstimatorHealth, columns: [...]}`): each adds a channel of its type.
struct LogChannelTypes {
  using AddChannel = std::function<void(LogSink& sink, const std::string& name, const std::vector<std::string>& columns,
                                        const std::vector<std::string>& units)>;
  std::map<std::string, std::pair<int, AddChannel>> types;  // type name -> (columns, adder)
};

class BlockRegistry {
 public:
  // Makes a block named `name` from its parameters; reads them through `params` (which reports
  // unknown keys afterwards).
  using Factory = std::function<std::unique_ptr<System>(const std::string& name, const Params& params)>;

  // `summary`: one line for `braver blocks` and for error messages.
  void Register(const std::string& type, std::string summary, Factory factory);
  bool Has(const std::string& type) const { return entries_.count(type) > 0; }
  // Throws InputError naming the type and listing the known ones if `type` is unknown.
  std::unique_ptr<System> Make(const std::string& type, const std::string& name, const Params& params) const;
  std::string TypeNames() const;
  const std::map<std::string, std::pair<std::string, Factory>>& entries() const { return entries_; }

  // A struct T with LogTraits<T> (log_traits.h) that spec LogSink channels may record as
  // `type: <name>`; registered by the layer that defines T.
  template <class T>
  void RegisterLogType(const std::string& name) {
    log_types_->types[name] = {LogTraits<T>::kSize, [](LogSink& sink, const std::string& ch, const std::vector<std::string>& cols,
                                                        const std::vector<std::string>& units) { sink.AddChannel<T>(ch, cols, units); }};
  }
  // Shared with the LogSink factory, so that types registered after it are seen.
  const std::shared_ptr<LogChannelTypes>& log_types() const { return log_types_; }

 private:
  std::map<std::string, std::pair<std::string, Factory>> entries_;
  std::shared_ptr<LogChannelTypes> log_types_ = std::make_shared<LogChannelTypes>();
};

}  // namespace braver
