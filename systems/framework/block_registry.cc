#include "systems/framework/block_registry.h"

#include "systems/framework/input_error.h"

namespace braver {

void BlockRegistry::Register(const std::string& type, std::string summary, Factory factory) {
  if (entries_.count(type)) throw std::logic_error("block type '" + type + "' registered twice");
  entries_[type] = {std::move(summary), std::move(factory)};
}

std::string BlockRegistry::TypeNames() const {
  std::string s;
  for (const auto& [k, v] : entries_) s += (s.empty() ? "" : ", ") + k;
  return s;
}

std::unique_ptr<System> BlockRegistry::Make(const std::string& type, const std::string& name,
                                            const Params& params) const {
  auto it = entries_.find(type);
  if (it == entries_.end()) {
    throw InputError(params.where() + ": unknown block type '" + type + "'; known types: " + TypeNames());
  }
  std::unique_ptr<System> s = it->second.second(name, params);
  params.CheckAllUsed();
  return s;
}

}  // namespace braver
