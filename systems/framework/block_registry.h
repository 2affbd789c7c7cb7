#pragma once
// BlockRegistry: block type names -> factories, so that a text spec can say `type: LowPassFilter`.
// Registries are plain objects filled explicitly (no static-initialisation tricks): each layer
// offers a Register...Blocks(BlockRegistry&) function and diagrams/ builds the full registry.
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "systems/framework/params.h"
#include "systems/framework/system.h"

namespace braver {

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

 private:
  std::map<std::string, std::pair<std::string, Factory>> entries_;
};

}  // namespace braver
