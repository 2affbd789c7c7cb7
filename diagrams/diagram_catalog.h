#pragma once
// DiagramCatalog: the named diagrams that `braver graph NAME` draws and the apps run, each with a
// one-line summary. Names are stable; a text spec file (.yaml) can stand wherever a name can.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "plants/plant_config.h"
#include "systems/framework/diagram.h"

namespace braver {

struct CatalogEntry {
  std::string name;
  std::string summary;
  std::function<std::unique_ptr<Diagram>()> build;  // with default options
  // The same diagram on the given physics engine (`braver graph NAME --engine E`); empty for
  // diagrams without a plant.
  std::function<std::unique_ptr<Diagram>(PlantEngine)> build_on = nullptr;
};

const std::vector<CatalogEntry>& DiagramCatalog();
// The entry named `name`, or nullptr.
const CatalogEntry* FindDiagram(const std::string& name);
// "a, b, c"
std::string DiagramNames();

}  // namespace braver
