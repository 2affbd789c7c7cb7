#include "sweeps/sweep_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

struct Axis {
  std::string name, flag, config;  // flag or config set, or neither (a template variable)
  std::vector<std::string> values;
  std::vector<std::vector<std::string>> case_args;  // a cases axis: the flags of each case
  int line = 0;
};

struct Ctx {
  std::string source;
  [[noreturn]] void Fail(const YAML::Node& n, const std::string& what) const {
    const int line = n.IsDefined() && n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
    throw InputError("sweep file " + source + (line ? ", line " + std::to_string(line) : "") + ": " + what);
  }
};

std::string Scalar(const Ctx& c, const YAML::Node& n, const std::string& what) {
  if (n.IsNull()) return "";
  if (!n.IsScalar()) c.Fail(n, what + " must be a single value (a number or a text), not a list or map");
  return n.Scalar();
}

double Number(const Ctx& c, const YAML::Node& n, const std::string& what) {
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    c.Fail(n, what + " must be a number, got '" + (n.IsScalar() ? n.Scalar() : std::string("a list or map")) + "'");
  }
}

int Count(const Ctx& c, const YAML::Node& n, const std::string& what, int min) {
  int k = 0;
  try {
    k = n.as<int>();
  } catch (const YAML::Exception&) {
    c.Fail(n, what + " must be a whole number");
  }
  if (k < min) c.Fail(n, what + " must be >= " + std::to_string(min) + ", got " + std::to_string(k));
  return k;
}

// cases: {label: "--flag value --flag value", ...}: each case adds its flags (split at spaces).
void ReadCases(const Ctx& c, const YAML::Node& a, Axis* axis) {
  Axis& x = *axis;
  const YAML::Node cs = a["cases"];
  if (!x.flag.empty() || !x.config.empty()) c.Fail(a, "axis '" + x.name + "': a cases axis gives its own flags; drop flag/config");
  if (!cs.IsMap() || cs.size() == 0) c.Fail(cs, "axis '" + x.name + "': cases must be a map of label: \"--flag value ...\" (\"\" for none)");
  std::set<std::string> labels;
  for (const auto& kv : cs) {
    const std::string label = Scalar(c, kv.first, "axis '" + x.name + "': a case label");
    if (!labels.insert(label).second) c.Fail(kv.first, "axis '" + x.name + "': the case '" + label + "' is listed twice");
    std::istringstream words(Scalar(c, kv.second, "axis '" + x.name + "': case '" + label + "'"));
    std::vector<std::string> args;
    for (std::string w; words >> w;) {
      if (w == "--out" || w == "--validate") c.Fail(kv.second, "axis '" + x.name + "': case '" + label + "': " + w + " is set by the sweep itself");
      args.push_back(w);
    }
    if (!args.empty() && args[0].rfind("--", 0) != 0) c.Fail(kv.second, "axis '" + x.name + "': case '" + label + "' must start with a flag (--...)");
    x.values.push_back(label);
    x.case_args.push_back(args);
  }
}

// seeds: N (1..N) or {first: F, count: N}.
void ReadSeeds(const Ctx& c, const YAML::Node& a, Axis* axis) {
  Axis& x = *axis;
  const YAML::Node s = a["seeds"];
  long first = 1;
  int n = 0;
  if (s.IsMap()) {
    if (!s["count"]) c.Fail(s, "axis '" + x.name + "': seeds needs a count, e.g. seeds: {first: 1, count: 8}");
    n = Count(c, s["count"], "axis '" + x.name + "': seeds.count", 1);
    if (s["first"]) first = Count(c, s["first"], "axis '" + x.name + "': seeds.first", 0);
  } else {
    n = Count(c, s, "axis '" + x.name + "': seeds", 1);
  }
  for (int k = 0; k < n; ++k) x.values.push_back(std::to_string(first + k));
}

Axis ReadAxis(const Ctx& c, const YAML::Node& a, int i) {
  const std::string where = "axes[" + std::to_string(i) + "]";
  if (!a.IsMap()) c.Fail(a, where + " must be a map such as {flag: --speed, values: [0, 0.1]}");
  Axis x;
  x.line = a.Mark().line + 1;
  static const std::set<std::string> known = {"name", "flag", "config", "values", "from", "to", "count", "seeds", "cases"};
  for (const auto& kv : a) {
    const std::string k = kv.first.Scalar();
    if (!known.count(k)) c.Fail(kv.first, where + ": unknown key '" + k + "'; valid keys: name, flag, config, values, from, to, count, seeds, cases");
  }
  if (a["flag"]) x.flag = Scalar(c, a["flag"], where + ".flag");
  if (a["config"]) x.config = Scalar(c, a["config"], where + ".config");
  if (a["name"]) x.name = Scalar(c, a["name"], where + ".name");
  if (!x.flag.empty() && !x.config.empty()) c.Fail(a, where + ": give either flag or config, not both");
  if (!x.flag.empty() && x.flag.rfind("--", 0) != 0) c.Fail(a["flag"], where + ".flag must start with '--', got '" + x.flag + "'");
  if (x.flag == "--out" || x.flag == "--validate") c.Fail(a["flag"], where + ": " + x.flag + " is set by the sweep itself, it cannot be an axis");
  if (x.name.empty()) x.name = !x.flag.empty() ? x.flag.substr(2) : x.config;
  if (x.name.empty()) c.Fail(a, where + " needs a name, a flag or a config key");
  const int kinds = (a["values"] ? 1 : 0) + (a["from"] || a["to"] || a["count"] ? 1 : 0) + (a["seeds"] ? 1 : 0) + (a["cases"] ? 1 : 0);
  if (kinds != 1) c.Fail(a, "axis '" + x.name + "' needs exactly one of: values: [...], from/to/count, seeds, cases");
  if (a["cases"]) {
    ReadCases(c, a, &x);
  } else if (a["values"]) {
    if (!a["values"].IsSequence() || a["values"].size() == 0) c.Fail(a["values"], "axis '" + x.name + "': values must be a non-empty list");
    for (const auto& v : a["values"]) {
      if (!x.config.empty() && v.IsSequence()) {  // a vector-valued config key, e.g. trunk.kp_com: [0, 0, 300]
        YAML::Emitter e;
        e << YAML::Flow << v;
        x.values.push_back(e.c_str());
      } else {
        x.values.push_back(Scalar(c, v, "axis '" + x.name + "': each value"));
      }
    }
  } else if (a["seeds"]) {
    ReadSeeds(c, a, &x);
  } else {
    if (!a["from"] || !a["to"] || !a["count"]) c.Fail(a, "axis '" + x.name + "': a range needs from, to and count");
    const double from = Number(c, a["from"], "axis '" + x.name + "': from"), to = Number(c, a["to"], "axis '" + x.name + "': to");
    const int n = Count(c, a["count"], "axis '" + x.name + "': count", 1);
    for (int k = 0; k < n; ++k) x.values.push_back(AxisNumber(n == 1 ? from : from + (to - from) * k / (n - 1)));
  }
  return x;
}

// Replaces every {name} of `text` by the value of that axis at the point.
std::string Expand(const Ctx& c, const YAML::Node& at, const std::string& flag, const std::string& text,
                   const std::map<std::string, std::string>& values, std::set<std::string>* used) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '{') {
      out += text[i];
      continue;
    }
    const size_t j = text.find('}', i);
    if (j == std::string::npos) c.Fail(at, "flag " + flag + ": '{' without a closing '}' in '" + text + "'");
    const std::string name = text.substr(i + 1, j - i - 1);
    const auto v = values.find(name);
    if (v == values.end()) {
      std::string names;
      for (const auto& [n, _] : values) names += (names.empty() ? "" : ", ") + n;
      c.Fail(at, "flag " + flag + ": '{" + name + "}' names no axis; axes: " + (names.empty() ? "(none)" : names));
    }
    used->insert(name);
    out += v->second;
    i = j;
  }
  return out;
}

// The fixed flags of every point, in file order (a list repeats the flag), with the node of each
// value (for the line of an error in its {axis} template).
struct FixedFlags {
  std::vector<std::pair<std::string, std::string>> flags;
  std::vector<YAML::Node> at;
};

// The axes grouped: each zip group moves together, every other axis is a group of its own;
// groups in the order of their first axis in the file.
using Groups = std::vector<std::vector<size_t>>;

YAML::Node ParseRoot(const Ctx& c, const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError("sweep file " + c.source + ", line " + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) c.Fail(root, "must be a map with scenario, flags, axes (see the README section 'Sweeps')");
  for (const auto& kv : root) {
    const std::string k = kv.first.Scalar();
    if (k != "scenario" && k != "flags" && k != "axes" && k != "zip" && k != "table")
      c.Fail(kv.first, "unknown key '" + k + "'; valid keys: scenario, flags, axes, zip, table");
  }
  return root;
}

std::vector<std::string> ReadTable(const Ctx& c, const YAML::Node& tn) {
  std::vector<std::string> columns;
  if (!tn || tn.IsNull()) return columns;
  if (!tn.IsSequence()) c.Fail(tn, "table must be a list of summary.json fields for results.md, e.g. table: [reason, drift_x_m]");
  for (const auto& f : tn) columns.push_back(Scalar(c, f, "table entry"));
  return columns;
}

FixedFlags ReadFixedFlags(const Ctx& c, const YAML::Node& flags) {
  FixedFlags fixed;
  if (!flags || flags.IsNull()) return fixed;
  if (!flags.IsMap()) c.Fail(flags, "flags must be a map such as {--duration: 1}");
  for (const auto& kv : flags) {
    const std::string f = kv.first.Scalar();
    if (f.rfind("--", 0) != 0) c.Fail(kv.first, "flag '" + f + "' must start with '--'");
    if (f == "--out" || f == "--validate") c.Fail(kv.first, f + " is set by the sweep itself (per point); remove it");
    if (kv.second.IsSequence()) {
      for (const auto& v : kv.second) {
        fixed.flags.emplace_back(f, Scalar(c, v, "flag " + f));
        fixed.at.push_back(v);
      }
    } else {
      fixed.flags.emplace_back(f, Scalar(c, kv.second, "flag " + f));
      fixed.at.push_back(kv.second);
    }
  }
  return fixed;
}

std::vector<Axis> ReadAxes(const Ctx& c, const YAML::Node& an) {
  std::vector<Axis> axes;
  if (!an || an.IsNull()) return axes;
  if (!an.IsSequence()) c.Fail(an, "axes must be a list of maps such as - {flag: --speed, values: [0, 0.1]}");
  for (size_t i = 0; i < an.size(); ++i) axes.push_back(ReadAxis(c, an[i], static_cast<int>(i)));
  return axes;
}

// With a config axis, a fixed --config is the base the points' own config files start from.
void TakeBaseConfig(const std::vector<Axis>& axes, FixedFlags* fixed, SweepPlan* plan) {
  bool has_config_axis = false;
  for (const auto& a : axes) has_config_axis |= !a.config.empty();
  if (!has_config_axis) return;
  for (size_t i = 0; i < fixed->flags.size(); ++i) {
    if (fixed->flags[i].first != "--config") continue;
    plan->base_config = fixed->flags[i].second;
    fixed->flags.erase(fixed->flags.begin() + static_cast<long>(i));
    fixed->at.erase(fixed->at.begin() + static_cast<long>(i));
    break;
  }
}

// The zip groups of `zn`; `group_of[a]`: the group of axis a.
void ReadZip(const Ctx& c, const YAML::Node& zn, const std::vector<Axis>& axes, const std::map<std::string, size_t>& by_name,
             std::vector<int>* group_of, Groups* groups) {
  if (!zn || zn.IsNull()) return;
  if (!zn.IsSequence()) c.Fail(zn, "zip must be a list of lists of axis names, e.g. zip: [[amp, start]]");
  for (const auto& g : zn) {
    if (!g.IsSequence() || g.size() < 2) c.Fail(g, "each zip group must list two or more axis names");
    std::vector<size_t> members;
    for (const auto& n : g) {
      const std::string name = Scalar(c, n, "zip entry");
      const auto it = by_name.find(name);
      if (it == by_name.end()) c.Fail(n, "zip names the axis '" + name + "', which is not defined under axes");
      if ((*group_of)[it->second] >= 0) c.Fail(n, "axis '" + name + "' is in two zip groups");
      if (axes[it->second].values.size() != axes[members.empty() ? it->second : members[0]].values.size())
        c.Fail(n, "zipped axes must have the same number of values: '" + name + "' has " +
                      std::to_string(axes[it->second].values.size()) + ", '" + axes[members[0]].name + "' has " +
                      std::to_string(axes[members[0]].values.size()));
      (*group_of)[it->second] = static_cast<int>(groups->size());
      members.push_back(it->second);
    }
    groups->push_back(members);
  }
}

Groups GroupAxes(const Ctx& c, const YAML::Node& zn, const std::vector<Axis>& axes, const std::map<std::string, size_t>& by_name) {
  std::vector<int> group_of(axes.size(), -1);
  Groups groups;
  ReadZip(c, zn, axes, by_name, &group_of, &groups);
  for (size_t i = 0; i < axes.size(); ++i) {
    if (group_of[i] < 0) {
      group_of[i] = static_cast<int>(groups.size());
      groups.push_back({i});
    }
  }
  std::sort(groups.begin(), groups.end(), [](const auto& a, const auto& b) { return *std::min_element(a.begin(), a.end()) < *std::min_element(b.begin(), b.end()); });
  return groups;
}

long CountPoints(const Ctx& c, const YAML::Node& root, const std::vector<Axis>& axes, const Groups& groups) {
  long total = 1;
  for (const auto& g : groups) {
    total *= static_cast<long>(axes[g[0]].values.size());
    if (total > 10'000'000) c.Fail(root, "the sweep has more than 10^7 points; split it into several sweep files");
  }
  return total;
}

// Point p of the product: the value index of each axis, the last group fastest.
std::vector<size_t> Choice(long p, const std::vector<Axis>& axes, const Groups& groups) {
  std::vector<size_t> choice(axes.size(), 0);
  long rest = p;
  for (size_t gi = groups.size(); gi-- > 0;) {
    const long n = static_cast<long>(axes[groups[gi][0]].values.size());
    for (size_t a : groups[gi]) choice[a] = static_cast<size_t>(rest % n);
    rest /= n;
  }
  return choice;
}

// The point of `choice`: `run SCENARIO`, the fixed flags with their {axis} templates expanded
// (the axes they use added to `used`), then each axis's flag, config key or case flags.
SweepPoint MakePoint(const Ctx& c, long p, const std::string& scenario, const std::vector<Axis>& axes,
                     const FixedFlags& fixed, const std::vector<size_t>& choice, std::set<std::string>* used) {
  std::map<std::string, std::string> values;
  SweepPoint pt;
  pt.index = static_cast<int>(p);
  for (size_t a = 0; a < axes.size(); ++a) {
    values[axes[a].name] = axes[a].values[choice[a]];
    pt.axis_values.emplace_back(axes[a].name, axes[a].values[choice[a]]);
  }
  pt.args = {"run", scenario};
  for (size_t i = 0; i < fixed.flags.size(); ++i) {
    pt.args.push_back(fixed.flags[i].first);
    const std::string v = Expand(c, fixed.at[i], fixed.flags[i].first, fixed.flags[i].second, values, used);
    if (!v.empty()) pt.args.push_back(v);
  }
  for (size_t a = 0; a < axes.size(); ++a) {
    if (!axes[a].flag.empty()) {
      pt.args.push_back(axes[a].flag);
      pt.args.push_back(axes[a].values[choice[a]]);
    } else if (!axes[a].config.empty()) {
      pt.config.emplace_back(axes[a].config, axes[a].values[choice[a]]);
    } else if (!axes[a].case_args.empty()) {
      const auto& extra = axes[a].case_args[choice[a]];
      pt.args.insert(pt.args.end(), extra.begin(), extra.end());
    }
  }
  pt.Seal();
  return pt;
}

// Every template variable axis (no flag, config or cases) must appear in some {name}.
void CheckAxesUsed(const Ctx& c, const YAML::Node& an, const std::vector<Axis>& axes, const std::set<std::string>& used) {
  for (size_t a = 0; a < axes.size(); ++a) {
    if (axes[a].flag.empty() && axes[a].config.empty() && axes[a].case_args.empty() && !used.count(axes[a].name))
      c.Fail(an[a], "axis '" + axes[a].name + "' is used by no flag: give it a flag or config key, or use {" +
                        axes[a].name + "} in a flag value");
  }
}

}  // namespace

SweepPlan SweepFile::Load(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError("cannot read the sweep file '" + path + "': check the path (examples: diagrams/sweeps/*.yaml)");
  std::stringstream s;
  s << f.rdbuf();
  return Parse(s.str(), path);
}

SweepPlan SweepFile::Parse(const std::string& text, const std::string& source) {
  const Ctx c{source};
  const YAML::Node root = ParseRoot(c, text);
  SweepPlan plan;
  if (!root["scenario"]) c.Fail(root, "needs 'scenario: walk' (or drop, observers)");
  plan.scenario = Scalar(c, root["scenario"], "scenario");
  plan.table_columns = ReadTable(c, root["table"]);
  FixedFlags fixed = ReadFixedFlags(c, root["flags"]);
  const YAML::Node an = root["axes"];
  const std::vector<Axis> axes = ReadAxes(c, an);
  std::map<std::string, size_t> by_name;
  for (size_t i = 0; i < axes.size(); ++i) {
    if (!by_name.emplace(axes[i].name, i).second) c.Fail(an[i], "two axes are named '" + axes[i].name + "'; give one a different name");
    plan.axis_names.push_back(axes[i].name);
  }
  TakeBaseConfig(axes, &fixed, &plan);
  const Groups groups = GroupAxes(c, root["zip"], axes, by_name);
  const long total = CountPoints(c, root, axes, groups);
  std::set<std::string> used;
  for (long p = 0; p < total; ++p) {
    plan.points.push_back(MakePoint(c, p, plan.scenario, axes, fixed, Choice(p, axes, groups), &used));
    if (p == 0) CheckAxesUsed(c, an, axes, used);
  }
  return plan;
}

}  // namespace braver
