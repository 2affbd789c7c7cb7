#include "systems/framework/spec_overlay.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

std::string At(const std::string& source, const YAML::Node& n) { return source + ":" + std::to_string(n.Mark().line + 1); }

std::string Trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  const auto b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// "a.y ->  b.u" -> "a.y -> b.u": connections compare by their endpoints.
std::string Canonical(const std::string& c) {
  const auto arrow = c.find("->");
  if (arrow == std::string::npos) return Trim(c);
  return Trim(c.substr(0, arrow)) + " -> " + Trim(c.substr(arrow + 2));
}

YAML::Node Seq(const YAML::Node& n) { return n ? n : YAML::Node(YAML::NodeType::Sequence); }

// Looks `key` up without inserting it (a non-const operator[] adds a null entry for a missing
// key, which a block's parameter check would then report as unknown).
YAML::Node Get(const YAML::Node& n, const char* key) { return n[key]; }

// The entry of `systems` named `path` ("outer/inner" descends into nested diagrams).
YAML::Node FindSystem(YAML::Node diagram, const std::string& path, const std::string& where) {
  const auto slash = path.find('/');
  const std::string head = path.substr(0, slash);
  for (YAML::Node e : Seq(Get(diagram, "systems"))) {
    if (!Get(e, "name") || Get(e, "name").Scalar() != head) continue;
    if (slash == std::string::npos) return e;
    if (!Get(e, "diagram")) throw InputError(where + ": system '" + head + "' is not a nested diagram (in '" + path + "')");
    return FindSystem(Get(e, "diagram"), path.substr(slash + 1), where);
  }
  throw InputError(where + ": the base spec has no system '" + path + "'");
}

bool Touches(const std::string& connection, const std::set<std::string>& systems) {
  const std::string c = Canonical(connection);
  const auto arrow = c.find(" -> ");
  if (arrow == std::string::npos) return false;
  auto system_of = [](const std::string& endpoint) { return endpoint.substr(0, endpoint.find('.')); };
  return systems.count(system_of(c.substr(0, arrow))) > 0 || systems.count(system_of(c.substr(arrow + 4))) > 0;
}

void RemoveSystems(YAML::Node base, const YAML::Node& names, const std::string& source) {
  std::set<std::string> gone;
  for (const YAML::Node& n : names) {
    FindSystem(base, n.Scalar(), At(source, n));  // must exist
    gone.insert(n.Scalar());
  }
  YAML::Node systems(YAML::NodeType::Sequence), connections(YAML::NodeType::Sequence);
  for (const YAML::Node& e : Seq(Get(base, "systems")))
    if (!gone.count(e["name"].Scalar())) systems.push_back(e);
  for (const YAML::Node& c : Seq(Get(base, "connections")))
    if (!Touches(c.Scalar(), gone)) connections.push_back(c);
  base["systems"] = systems;
  base["connections"] = connections;
}

void RemoveConnections(YAML::Node base, const YAML::Node& list, const std::string& source) {
  for (const YAML::Node& r : list) {
    const std::string want = Canonical(r.Scalar());
    YAML::Node kept(YAML::NodeType::Sequence);
    bool found = false;
    for (const YAML::Node& c : Seq(Get(base, "connections"))) {
      if (!found && Canonical(c.Scalar()) == want) {
        found = true;
        continue;
      }
      kept.push_back(c);
    }
    if (!found) throw InputError(At(source, r) + ": the base spec has no connection '" + want + "' to remove");
    base["connections"] = kept;
  }
}

void AddChannels(YAML::Node base, const YAML::Node& list, const std::string& source) {
  for (const YAML::Node& a : list) {
    if (!a.IsMap() || !a["system"] || !a["channels"] || !a["channels"].IsSequence() || (a["after"] && a["before"]))
      throw InputError(At(source, a) + ": add_channels entries are {system: LOG, after|before: CHANNEL, channels: [...]}");
    YAML::Node log = FindSystem(base, a["system"].Scalar(), At(source, a));
    const std::string after = a["after"] ? a["after"].Scalar() : "", before = a["before"] ? a["before"].Scalar() : "";
    YAML::Node out(YAML::NodeType::Sequence);
    bool placed = false;
    auto insert = [&] {
      for (const YAML::Node& n : a["channels"]) out.push_back(n);
      placed = true;
    };
    for (const YAML::Node& ch : Seq(Get(log, "channels"))) {
      const std::string name = ch["name"] ? ch["name"].Scalar() : "";
      if (!placed && !before.empty() && name == before) insert();
      out.push_back(ch);
      if (!placed && !after.empty() && name == after) insert();
    }
    if (after.empty() && before.empty()) insert();
    if (!placed) throw InputError(At(source, a) + ": system '" + a["system"].Scalar() + "' has no channel '" + after + before + "'");
    log["channels"] = out;
  }
}

void Append(YAML::Node base, const char* key, const YAML::Node& items, const std::string& source) {
  if (!items.IsSequence()) throw InputError(At(source, items) + ": '" + key + "' must be a list");
  YAML::Node list = Seq(Get(base, key));
  YAML::Node out(YAML::NodeType::Sequence);
  for (const YAML::Node& x : list) out.push_back(x);
  for (const YAML::Node& x : items) out.push_back(x);
  base[key] = out;
}

YAML::Node Resolve(const std::string& text, const std::string& source, const std::string& base_dir, int depth,
                   std::vector<std::string>* extended);

YAML::Node Apply(const YAML::Node& overlay, const std::string& source, const std::string& base_dir, int depth,
                 std::vector<std::string>* extended) {
  const std::string file = (std::filesystem::path(base_dir) / overlay["extends"].Scalar()).lexically_normal().string();
  std::error_code ec;
  std::ifstream f;
  if (std::filesystem::is_regular_file(file, ec)) f.open(file);  // not a device or a folder
  if (!f.is_open() || !f) throw InputError(At(source, overlay["extends"]) + ": cannot read the spec it extends, '" + file + "' (a spec file)");
  std::stringstream text;
  text << f.rdbuf();
  if (extended) extended->push_back(file);
  YAML::Node base = Resolve(text.str(), file, std::filesystem::path(file).parent_path().string(), depth + 1, extended);
  static const std::set<std::string> kKeys = {"extends", "name", "description", "set", "remove_systems", "add_systems",
                                              "remove_connections", "add_connections", "add_channels"};
  for (auto it = overlay.begin(); it != overlay.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (!kKeys.count(k))
      throw InputError(At(source, it->first) + ": unknown key '" + k + "' in a spec that extends another; allowed: extends, name, "
                       "description, set, remove_systems, add_systems, remove_connections, add_connections, add_channels");
  }
  if (overlay["name"]) base["name"] = overlay["name"];
  if (overlay["description"]) base["description"] = overlay["description"];
  if (const YAML::Node set = overlay["set"]) {
    for (auto it = set.begin(); it != set.end(); ++it) {
      YAML::Node system = FindSystem(base, it->first.Scalar(), At(source, it->first));
      const YAML::Node params = it->second;
      if (!params.IsMap()) throw InputError(At(source, it->first) + ": set: '" + it->first.Scalar() + "' takes a map of parameters");
      for (auto p = params.begin(); p != params.end(); ++p) {
        const std::string key = p->first.Scalar();
        if (key == "name" || key == "type" || key == "diagram")
          throw InputError(At(source, p->first) + ": set cannot change a system's '" + key + "' (remove it and add another)");
        system[key] = p->second;
      }
    }
  }
  if (overlay["remove_systems"]) RemoveSystems(base, overlay["remove_systems"], source);
  if (overlay["add_systems"]) Append(base, "systems", overlay["add_systems"], source);
  if (overlay["remove_connections"]) RemoveConnections(base, overlay["remove_connections"], source);
  if (overlay["add_connections"]) Append(base, "connections", overlay["add_connections"], source);
  if (overlay["add_channels"]) AddChannels(base, overlay["add_channels"], source);
  return base;
}

YAML::Node Resolve(const std::string& text, const std::string& source, const std::string& base_dir, int depth,
                   std::vector<std::string>* extended) {
  if (depth > 8) throw InputError(source + ": 'extends' goes deeper than 8 specs (a cycle?)");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) + ": YAML error: " + e.msg);
  }
  if (!root.IsMap() || !Get(root, "extends")) return root;
  if (!Get(root, "extends").IsScalar()) throw InputError(At(source, Get(root, "extends")) + ": 'extends' is the path of a spec file");
  try {
    return Apply(root, source, base_dir, depth, extended);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) + ": a value of the wrong type or form: " + e.msg);
  }
}

}  // namespace

YAML::Node ResolveSpecText(const std::string& text, const std::string& source, const std::string& base_dir,
                           std::vector<std::string>* extended) {
  return Resolve(text, source, base_dir, 0, extended);
}

YAML::Node ResolveSpecFile(const std::string& path, std::vector<std::string>* extended) {
  std::error_code ec;
  std::ifstream f;
  if (std::filesystem::is_regular_file(path, ec)) f.open(path);  // not a device or a folder
  if (!f.is_open() || !f) throw InputError("cannot read diagram spec '" + path + "': no such file or not readable");
  std::stringstream ss;
  ss << f.rdbuf();
  return ResolveSpecText(ss.str(), path, std::filesystem::path(path).parent_path().string(), extended);
}

}  // namespace braver
