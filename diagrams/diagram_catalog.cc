#include "diagrams/diagram_catalog.h"

#include "diagrams/filter_demo.h"

namespace braver {

const std::vector<CatalogEntry>& DiagramCatalog() {
  static const std::vector<CatalogEntry> catalog = {
      {"demo", "the filter demo: sine -> Gaussian noise -> low-pass (eq. 4) -> moving average (eq. 18) -> log",
       [] { return BuildFilterDemo().diagram; }},
      {"filter-demo", "same as demo", [] { return BuildFilterDemo().diagram; }},
  };
  return catalog;
}

const CatalogEntry* FindDiagram(const std::string& name) {
  for (const auto& e : DiagramCatalog())
    if (e.name == name) return &e;
  return nullptr;
}

std::string DiagramNames() {
  std::string s;
  for (const auto& e : DiagramCatalog()) s += (s.empty() ? "" : ", ") + e.name;
  return s;
}

}  // namespace braver
