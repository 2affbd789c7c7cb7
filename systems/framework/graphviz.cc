#include "systems/framework/graphviz.h"

#include <graphviz/cgraph.h>
#include <graphviz/gvc.h>

#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

std::string Html(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string NodeId(const std::string& path) {
  std::string id = "n_";
  for (char c : path) id += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return id;
}

std::string PortLabel(const PortInfo& p) {
  std::string s = "<b>" + Html(p.name) + "</b> <font point-size=\"9\" color=\"#555555\">" + Html(p.type_name);
  if (!p.unit.empty()) s += " [" + Html(p.unit) + "]";
  return s + "</font>";
}

std::string PeriodText(double period) {
  if (period == 0.0) return "every step";
  std::ostringstream o;
  o << 1.0 / period << " Hz";
  return o.str();
}

void EmitLeaf(std::ostringstream& o, const System& s, const std::string& path, const std::string& indent) {
  o << indent << NodeId(path) << " [label=<<table border=\"0\" cellborder=\"1\" cellspacing=\"0\" cellpadding=\"3\">";
  const int rows = std::max({s.num_inputs(), s.num_outputs(), 1});
  for (int r = 0; r < rows; ++r) {
    o << "<tr>";
    if (r < s.num_inputs()) {
      o << "<td port=\"i" << r << "\" align=\"left\" bgcolor=\"#eef4ff\">" << PortLabel(s.input_info(r)) << "</td>";
    } else if (s.num_inputs() > 0) {
      o << "<td border=\"0\"></td>";
    }
    if (r == 0) {
      o << "<td rowspan=\"" << rows << "\" bgcolor=\"#fff8dc\"><b>" << Html(s.name()) << "</b><br/><font point-size=\"9\">"
        << Html(s.kind()) << "<br/>" << PeriodText(s.period()) << "</font></td>";
    }
    if (r < s.num_outputs()) {
      o << "<td port=\"o" << r << "\" align=\"right\" bgcolor=\"#effaef\">" << PortLabel(s.output_info(r)) << "</td>";
    } else if (s.num_outputs() > 0) {
      o << "<td border=\"0\"></td>";
    }
    o << "</tr>";
  }
  o << "</table>>];\n";
}

void EmitTree(std::ostringstream& o, const Diagram& d, const std::string& prefix, const std::string& indent) {
  for (const auto& c : d.children()) {
    const std::string path = prefix + c->name();
    if (c->is_diagram()) {
      o << indent << "subgraph cluster_" << NodeId(path).substr(2) << " {\n"
        << indent << "  label=<<b>" << Html(c->name()) << "</b> (diagram)>; style=rounded; color=\"#7777aa\";\n";
      EmitTree(o, static_cast<const Diagram&>(*c), path + "/", indent + "  ");
      o << indent << "}\n";
    } else {
      EmitLeaf(o, *c, path, indent);
    }
  }
}

}  // namespace

std::string ToDot(const Diagram& d) {
  const Schedule& s = d.schedule();
  std::ostringstream o;
  o << "digraph \"" << d.name() << "\" {\n"
    << "  graph [rankdir=LR, fontname=\"Helvetica\", label=<<b>" << Html(d.name())
    << "</b>  base step " << d.base_step() * 1e3 << " ms>, labelloc=t, nodesep=0.3, ranksep=0.6];\n"
    << "  node [shape=plaintext, fontname=\"Helvetica\", fontsize=11];\n"
    << "  edge [fontname=\"Helvetica\", fontsize=9, color=\"#333333\"];\n";
  EmitTree(o, d, "", "  ");
  // Edges between leaves, from the flattened wiring.
  for (size_t l = 0; l < s.leaves.size(); ++l) {
    for (size_t i = 0; i < s.input_sources[l].size(); ++i) {
      const Schedule::Source src = s.input_sources[l][i];
      if (src.leaf < 0) continue;
      o << "  " << NodeId(s.leaves[src.leaf].path) << ":o" << src.output << ":e -> " << NodeId(s.leaves[l].path)
        << ":i" << i << ":w;\n";
    }
  }
  // The diagram's own ports.
  for (int i = 0; i < d.num_inputs(); ++i) {
    o << "  in_" << i << " [shape=cds, style=filled, fillcolor=\"#dde8ff\", label=<" << PortLabel(d.input_info(i)) << ">];\n";
    for (const auto& [leaf, port] : s.exported_input_targets[i])
      o << "  in_" << i << " -> " << NodeId(s.leaves[leaf].path) << ":i" << port << ":w [style=dashed];\n";
  }
  for (int i = 0; i < d.num_outputs(); ++i) {
    const auto [leaf, port] = s.exported_output_sources[i];
    o << "  out_" << i << " [shape=cds, style=filled, fillcolor=\"#ddffdd\", label=<" << PortLabel(d.output_info(i)) << ">];\n";
    o << "  " << NodeId(s.leaves[leaf].path) << ":o" << port << ":e -> out_" << i << " [style=dashed];\n";
  }
  o << "}\n";
  return o.str();
}

DotStats ParseDot(const std::string& dot) {
  Agraph_t* g = agmemread(dot.c_str());
  if (g == nullptr) throw InputError("the DOT text does not parse (libcgraph rejected it)");
  DotStats st;
  st.nodes = agnnodes(g);
  st.edges = agnedges(g);
  for (Agraph_t* sg = agfstsubg(g); sg; sg = agnxtsubg(sg)) {
    if (std::string(agnameof(sg)).rfind("cluster", 0) == 0) ++st.clusters;
  }
  agclose(g);
  return st;
}

namespace {
// One Graphviz context for the process, never freed: Graphviz 2.42's pango text-layout plugin
// keeps a pointer to the last font name it measured, and that name lives in the context's font
// dictionary; rendering in a new context after freeing the previous one read freed memory
// (AddressSanitizer: heap-use-after-free in textspan_size, tests/framework/graphviz_test.cc).
// Renders take turns on it.
GVC_t* SharedContext() {
  static GVC_t* const gvc = gvContext();
  return gvc;
}
std::mutex& ContextMutex() {
  static std::mutex m;
  return m;
}

struct GvcRun {
  std::lock_guard<std::mutex> lock{ContextMutex()};
  GVC_t* gvc = SharedContext();
  Agraph_t* g = nullptr;
  explicit GvcRun(const std::string& dot) {
    g = agmemread(dot.c_str());
    if (!g) throw InputError("the DOT text does not parse (libcgraph rejected it)");
    if (gvLayout(gvc, g, "dot") != 0) {
      agclose(g);
      throw InputError("Graphviz could not lay out the graph");
    }
  }
  ~GvcRun() {
    gvFreeLayout(gvc, g);
    agclose(g);
  }
};
}  // namespace

std::string RenderDotToString(const std::string& dot, const std::string& format) {
  GvcRun run(dot);
  char* data = nullptr;
  unsigned int len = 0;
  if (gvRenderData(run.gvc, run.g, format.c_str(), &data, &len) != 0 || data == nullptr) {
    throw InputError("Graphviz cannot render format '" + format + "'");
  }
  std::string out(data, len);
  gvFreeRenderData(data);
  return out;
}

void RenderDot(const std::string& dot, const std::string& format, const std::string& path) {
  const std::string bytes = RenderDotToString(dot, format);
  std::ofstream f(path, std::ios::binary);
  if (!f) throw InputError("cannot write '" + path + "': check that its folder exists and is writable");
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!f) throw InputError("writing '" + path + "' failed");
}

void WriteGraph(const Diagram& diagram, const std::string& path) {
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  const std::string text = ToDot(diagram);
  if (ext == "dot" || ext == "gv") {
    std::ofstream f(path);
    if (!f) throw InputError("cannot write '" + path + "': check that its folder exists and is writable");
    f << text;
    return;
  }
  if (ext != "svg" && ext != "png" && ext != "pdf") {
    throw InputError("cannot tell the format of '" + path + "': use a .svg, .png, .pdf or .dot file name");
  }
  RenderDot(text, ext, path);
}

}  // namespace braver
