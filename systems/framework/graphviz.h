#pragma once
// Graphviz export of a Diagram: ToDot() gives DOT text with one node per leaf block (a table of
// its input ports on the left, its name, kind and period in the middle, its output ports on the
// right, each port with its type and unit), edges from output ports to input ports, and one
// cluster per nested diagram. Render() lays the DOT out with Graphviz's own library (libgvc, no
// shell-out) and writes SVG or PNG.
#include <string>

#include "systems/framework/diagram.h"

namespace braver {

std::string ToDot(const Diagram& diagram);

// Checks that `dot` parses (libcgraph); returns the number of nodes and edges, throws
// InputError with Graphviz's message otherwise.
struct DotStats {
  int nodes = 0;
  int edges = 0;
  int clusters = 0;
};
DotStats ParseDot(const std::string& dot);

// `format` is "svg" or "png" (or any libgvc renderer); throws InputError if the path cannot be
// written or Graphviz fails.
void RenderDot(const std::string& dot, const std::string& format, const std::string& path);
// Renders to memory.
std::string RenderDotToString(const std::string& dot, const std::string& format);

// Writes `diagram` to `path`, the format taken from the extension: .dot, .svg or .png.
void WriteGraph(const Diagram& diagram, const std::string& path);

}  // namespace braver
