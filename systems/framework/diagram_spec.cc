#include "systems/framework/diagram_spec.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <vector>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/input_error.h"
#include "systems/framework/spec_overlay.h"

namespace braver {
namespace {

std::string At(const std::string& source, const YAML::Node& n) {
  return source + ":" + std::to_string(n.Mark().line + 1);
}

std::string Trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  const auto b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

void CheckKeys(const YAML::Node& n, const std::string& what, const std::string& source,
               std::initializer_list<const char*> allowed) {
  if (!n.IsMap()) throw InputError(At(source, n) + ": " + what + " must be a map");
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.Scalar();
    bool ok = false;
    std::string list;
    for (const char* a : allowed) {
      ok = ok || k == a;
      list += (list.empty() ? "" : ", ") + std::string(a);
    }
    if (!ok) throw InputError(At(source, it->first) + ": unknown key '" + k + "' in " + what + "; allowed: " + list);
  }
}

std::unique_ptr<Diagram> BuildNode(const YAML::Node& spec, const std::string& name, const std::string& source,
                                   const BlockRegistry& registry) {
  CheckKeys(spec, "diagram '" + name + "'", source, {"name", "base_step", "systems", "connections", "exports", "description"});
  DiagramBuilder b(name);
  if (spec["base_step"]) {
    try {
      b.SetBaseStep(spec["base_step"].as<double>());
    } catch (const YAML::Exception&) {
      throw InputError(At(source, spec["base_step"]) + ": base_step must be a number of seconds");
    }
  }
  const YAML::Node systems = spec["systems"];
  if (!systems || !systems.IsSequence()) {
    throw InputError(At(source, spec) + ": diagram '" + name + "' needs a list 'systems'");
  }
  for (const YAML::Node& entry : systems) {
    if (!entry.IsMap() || !entry["name"]) {
      throw InputError(At(source, entry) + ": each system needs a 'name' (and a 'type' or a 'diagram')");
    }
    const std::string sys_name = entry["name"].Scalar();
    if (entry["diagram"]) {
      if (entry["type"]) throw InputError(At(source, entry) + ": system '" + sys_name + "' has both 'type' and 'diagram'");
      CheckKeys(entry, "system '" + sys_name + "'", source, {"name", "diagram"});
      b.Add(BuildNode(entry["diagram"], sys_name, source, registry));
      continue;
    }
    if (!entry["type"]) throw InputError(At(source, entry) + ": system '" + sys_name + "' needs a 'type'; known types: " + registry.TypeNames());
    const std::string type = entry["type"].Scalar();
    Params params(entry, At(source, entry) + ", block '" + sys_name + "' (" + type + ")", {"name", "type"});
    try {
      b.Add(registry.Make(type, sys_name, params));
    } catch (const InputError& e) {
      const std::string what = e.what();
      if (what.rfind(source, 0) == 0) throw;
      throw InputError(At(source, entry) + ", block '" + sys_name + "' (" + type + "): " + what);
    }
  }
  if (const YAML::Node conns = spec["connections"]) {
    if (!conns.IsSequence()) throw InputError(At(source, conns) + ": 'connections' must be a list of 'a.out -> b.in'");
    for (const YAML::Node& c : conns) {
      const std::string text = c.IsScalar() ? c.Scalar() : "";
      const auto arrow = text.find("->");
      if (arrow == std::string::npos) {
        throw InputError(At(source, c) + ": a connection is written 'system.output -> system.input'");
      }
      b.Connect(Trim(text.substr(0, arrow)), Trim(text.substr(arrow + 2)), At(source, c));
    }
  }
  if (const YAML::Node ex = spec["exports"]) {
    CheckKeys(ex, "exports", source, {"inputs", "outputs"});
    if (const YAML::Node ins = ex["inputs"]) {
      for (auto it = ins.begin(); it != ins.end(); ++it) {
        const std::string port = it->first.Scalar();
        // A copy (a handle): `it->second` lives in the temporary that the iterator's operator->
        // returns, which a range-for over it would outlive (ASan: stack-use-after-scope, found
        // by fuzz_diagram_spec).
        const YAML::Node targets = it->second;
        if (targets.IsSequence()) {
          for (const YAML::Node& t : targets) b.ExportInput(t.Scalar(), port, At(source, t));
        } else {
          b.ExportInput(targets.Scalar(), port, At(source, targets));
        }
      }
    }
    if (const YAML::Node outs = ex["outputs"]) {
      for (auto it = outs.begin(); it != outs.end(); ++it)
        b.ExportOutput(it->second.Scalar(), it->first.Scalar(), At(source, it->second));
    }
  }
  return b.Build();
}

std::unique_ptr<Diagram> BuildFromRoot(const YAML::Node& root, const std::string& source, const BlockRegistry& registry) {
  if (!root.IsMap()) throw InputError(source + ": a diagram spec is a YAML map with 'name' and 'systems'");
  const std::string name = root["name"] ? root["name"].Scalar() : "diagram";
  try {
    return BuildNode(root, name, source, registry);
  } catch (const YAML::Exception& e) {
    // A safety net: every getter above names its key; a YAML conversion that escapes one is still
    // the spec's fault, reported at its line rather than as an internal error.
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) + ": a value of the wrong type or form: " + e.msg);
  }
}

// The name errors give a spec: with `extends`, its line numbers may be those of a spec it extends.
std::string SourceName(const std::string& source, const std::vector<std::string>& extended) {
  if (extended.empty()) return source;
  std::string s = source + " (extends ";
  for (std::size_t i = 0; i < extended.size(); ++i) s += (i ? ", " : "") + extended[i];
  return s + ")";
}

}  // namespace

std::unique_ptr<Diagram> BuildDiagramFromSpecText(const std::string& text, const std::string& source,
                                                  const BlockRegistry& registry) {
  std::vector<std::string> extended;
  const YAML::Node root = ResolveSpecText(text, source, ".", &extended);
  return BuildFromRoot(root, SourceName(source, extended), registry);
}

std::unique_ptr<Diagram> BuildDiagramFromSpecFile(const std::string& path, const BlockRegistry& registry) {
  std::vector<std::string> extended;
  const YAML::Node root = ResolveSpecFile(path, &extended);
  return BuildFromRoot(root, SourceName(path, extended), registry);
}

}  // namespace braver
