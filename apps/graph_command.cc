#include "apps/graph_command.h"

#include <iostream>

#include "apps/cli.h"
#include "apps/output_folder.h"
#include "diagrams/block_library.h"
#include "diagrams/diagram_catalog.h"
#include "systems/framework/diagram_spec.h"
#include "systems/framework/graphviz.h"
#include "systems/framework/input_error.h"

namespace braver {

int GraphCommand(const std::vector<std::string>& args) {
  CLI::App app("Draws a diagram with Graphviz: one node per block with its typed ports, clusters for "
               "nested diagrams. DIAGRAM is one of: " + DiagramNames() + ", or a diagram spec file (.yaml).",
               "graph");
  std::string name, out;
  app.add_option("diagram", name, "diagram name or spec file")->required();
  app.add_option("-o,--output", out, "output file: .svg, .png or .dot")->required();
  PlantEngine engine = PlantEngine::kSimbody;
  const CLI::Option* engine_flag = AddEngineOption(app, &engine);
  if (int rc = Parse(app, args); rc >= 0) return rc;
  std::unique_ptr<Diagram> diagram;
  const CatalogEntry* e = FindDiagram(name);
  if (e && engine_flag->count() > 0) {
    if (!e->build_on) throw InputError("diagram '" + name + "' has no plant: --engine applies to plant, drop and closed-loop");
    diagram = e->build_on(engine);
  } else if (engine_flag->count() > 0) {
    throw InputError("--engine applies to the named diagrams plant, drop and closed-loop, not to '" + name + "'");
  } else if (e) {
    diagram = e->build();
  } else if (name.size() > 5 && (name.ends_with(".yaml") || name.ends_with(".yml"))) {
    diagram = BuildDiagramFromSpecFile(name, MakeBlockLibrary());
  } else {
    throw InputError("unknown diagram '" + name + "'; valid names: " + DiagramNames() + " (or a .yaml spec file)");
  }
  CheckWritableFile(out);
  WriteGraph(*diagram, out);
  std::cout << "wrote " << out << " (" << diagram->schedule().leaves.size() << " blocks)\n";
  return 0;
}

}  // namespace braver
