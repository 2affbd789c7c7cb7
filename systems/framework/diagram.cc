#include "systems/framework/diagram.h"

namespace braver {

const System* Diagram::FindChild(const std::string& name) const {
  for (const auto& c : children_)
    if (c->name() == name) return c.get();
  return nullptr;
}

int Diagram::FindLeaf(const std::string& path) const {
  for (size_t i = 0; i < schedule_.leaves.size(); ++i)
    if (schedule_.leaves[i].path == path) return static_cast<int>(i);
  return -1;
}

}  // namespace braver
