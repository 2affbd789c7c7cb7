#include "systems/framework/diagram_builder.h"

#include <cmath>
#include <functional>
#include <unordered_map>

namespace braver {
namespace {

// Flattens a diagram tree into leaves, input sources and exported-port targets.
class Flattener {
 public:
  explicit Flattener(Schedule* s) : s_(s) {}

  void AddLeaves(const Diagram& d, const std::string& prefix) {
    for (const auto& c : d.children()) {
      const std::string path = prefix + c->name();
      if (c->is_diagram()) {
        AddLeaves(static_cast<const Diagram&>(*c), path + "/");
      } else {
        index_[c.get()] = static_cast<int>(s_->leaves.size());
        s_->leaves.push_back({c.get(), path, 1});
        s_->input_sources.emplace_back(c->num_inputs());
      }
    }
  }

  std::pair<int, int> ResolveOutput(Endpoint e) const {
    if (e.system->is_diagram()) {
      return ResolveOutput(static_cast<const Diagram*>(e.system)->exported_outputs().at(e.port));
    }
    return {index_.at(e.system), e.port};
  }

  void ResolveInputs(Endpoint e, std::vector<std::pair<int, int>>* out) const {
    if (e.system->is_diagram()) {
      for (const Endpoint& t : static_cast<const Diagram*>(e.system)->exported_inputs().at(e.port))
        ResolveInputs(t, out);
    } else {
      out->push_back({index_.at(e.system), e.port});
    }
  }

  void Wire(const Diagram& d) {
    for (const Connection& c : d.connections()) {
      const auto [leaf, output] = ResolveOutput(c.from);
      std::vector<std::pair<int, int>> targets;
      ResolveInputs(c.to, &targets);
      for (const auto& [tl, ti] : targets) s_->input_sources[tl][ti] = {leaf, output};
    }
    for (const auto& c : d.children())
      if (c->is_diagram()) Wire(static_cast<const Diagram&>(*c));
  }

 private:
  Schedule* s_;
  std::unordered_map<const System*, int> index_;
};

std::string PortPath(const Schedule& s, int leaf, bool input, int port) {
  const System& sys = *s.leaves[leaf].system;
  return s.leaves[leaf].path + "." + (input ? sys.input_info(port).name : sys.output_info(port).name);
}

// Orders all leaf outputs so that each is computed after the outputs it reads directly. Returns
// the loop as "a.y -> b.u -> b.y -> a.u -> a.y" if there is one, else "".
std::string OrderOutputs(Schedule* s) {
  std::vector<int> offset(s->leaves.size() + 1, 0);
  for (size_t l = 0; l < s->leaves.size(); ++l)
    offset[l + 1] = offset[l] + s->leaves[l].system->num_outputs();
  std::vector<char> color(offset.back(), 0);  // 0 new, 1 on the stack, 2 done
  std::vector<std::pair<int, int>> stack;     // (leaf, output) path, for the loop message
  std::vector<int> via_input;                 // input of the stacked output that led further
  std::string loop;
  std::function<bool(int, int)> visit = [&](int leaf, int out) -> bool {
    const int id = offset[leaf] + out;
    if (color[id] == 2) return true;
    if (color[id] == 1) {
      size_t start = 0;
      while (stack[start] != std::make_pair(leaf, out)) ++start;
      std::vector<std::string> parts;
      for (size_t k = stack.size(); k-- > start;) {
        // stack[k] reads input via_input[k], fed by stack[k+1] (or the revisited node).
        const auto& [src_leaf, src_out] = k + 1 < stack.size() ? stack[k + 1] : std::make_pair(leaf, out);
        parts.push_back(PortPath(*s, src_leaf, false, src_out) + " -> " +
                        PortPath(*s, stack[k].first, true, via_input[k]));
      }
      for (size_t k = 0; k < parts.size(); ++k) loop += (k ? " -> " : "") + parts[k];
      loop += " -> " + PortPath(*s, leaf, false, out);
      return false;
    }
    color[id] = 1;
    stack.push_back({leaf, out});
    via_input.push_back(-1);
    const System& sys = *s->leaves[leaf].system;
    for (int in : sys.output_info(out).feedthrough) {
      const Schedule::Source src = s->input_sources[leaf][in];
      if (src.leaf < 0) continue;
      via_input.back() = in;
      if (!visit(src.leaf, src.output)) return false;
    }
    stack.pop_back();
    via_input.pop_back();
    color[id] = 2;
    s->eval_order.push_back({leaf, out});
    return true;
  };
  for (size_t l = 0; l < s->leaves.size(); ++l)
    for (int o = 0; o < s->leaves[l].system->num_outputs(); ++o)
      if (!visit(static_cast<int>(l), o)) return loop;
  return "";
}

}  // namespace

DiagramBuilder::DiagramBuilder(std::string name)
    : diagram_(new Diagram(std::move(name))) {
  diagram_->base_step_ = 0.5e-3;
}

void DiagramBuilder::SetBaseStep(double h) {
  if (!(h > 0.0) || !std::isfinite(h)) {
    Fail("diagram '" + diagram_->name() + "': base step must be a finite number > 0 s, got " +
         std::to_string(h));
    return;
  }
  diagram_->base_step_ = h;
}

void DiagramBuilder::AddSystem(std::unique_ptr<System> system) {
  if (built_) throw std::logic_error("DiagramBuilder: Add after Build");
  if (Find(system->name()) != nullptr) {
    Fail("two systems are named '" + system->name() + "' in diagram '" + diagram_->name() +
         "' (a " + Find(system->name())->kind() + " and a " + system->kind() +
         "): give each a unique name");
  }
  diagram_->children_.push_back(std::move(system));
}

System* DiagramBuilder::Find(const std::string& name) const {
  for (const auto& c : diagram_->children_)
    if (c->name() == name) return c.get();
  return nullptr;
}

bool DiagramBuilder::IsChild(const System* s) const {
  for (const auto& c : diagram_->children_)
    if (c.get() == s) return true;
  return false;
}

std::string DiagramBuilder::Describe(Endpoint e, bool input) const {
  const PortInfo& p = input ? static_cast<const PortInfo&>(e.system->input_info(e.port))
                            : e.system->output_info(e.port);
  return "'" + e.system->name() + "." + p.name + "' (" + p.type_name + ")";
}

bool DiagramBuilder::Parse(const std::string& text, bool input, const std::string& where,
                           Endpoint* e) {
  const std::string at = where.empty() ? "" : where + ": ";
  const auto dot = text.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == text.size()) {
    Fail(at + "'" + text + "' is not of the form system.port");
    return false;
  }
  const std::string sys = text.substr(0, dot), port = text.substr(dot + 1);
  const System* s = Find(sys);
  if (s == nullptr) {
    std::string names;
    for (const auto& c : diagram_->children_) names += (names.empty() ? "" : ", ") + c->name();
    Fail(at + "no system named '" + sys + "' in diagram '" + diagram_->name() +
         "'; its systems are: " + (names.empty() ? "(none)" : names));
    return false;
  }
  const int i = input ? s->FindInput(port) : s->FindOutput(port);
  if (i < 0) {
    Fail(at + "system '" + sys + "' (" + s->kind() + ") has no " + (input ? "input" : "output") +
         " named '" + port + "'; its " + (input ? "inputs" : "outputs") + " are: " +
         (input ? s->InputNames() : s->OutputNames()));
    return false;
  }
  *e = {s, i};
  return true;
}

void DiagramBuilder::Connect(const std::string& from, const std::string& to,
                             const std::string& where) {
  Endpoint a, b;
  const bool ok_a = Parse(from, false, where, &a);
  const bool ok_b = Parse(to, true, where, &b);
  if (ok_a && ok_b) ConnectEndpoints(a, b, where);
}

void DiagramBuilder::ConnectEndpoints(Endpoint from, Endpoint to, const std::string& where) {
  if (built_) throw std::logic_error("DiagramBuilder: Connect after Build");
  const std::string at = where.empty() ? "" : where + ": ";
  if (!IsChild(from.system) || !IsChild(to.system)) {
    const System* stranger = IsChild(from.system) ? to.system : from.system;
    Fail(at + "cannot connect a port of '" + stranger->name() + "': it was not added to diagram '" +
         diagram_->name() + "'");
    return;
  }
  if (from.system->output_info(from.port).type != to.system->input_info(to.port).type) {
    Fail(at + "type mismatch: output " + Describe(from, false) + " cannot feed input " +
         Describe(to, true) + "; connect ports of the same type");
    return;
  }
  for (const Connection& c : diagram_->connections_) {
    if (c.to == to) {
      Fail(at + "input " + Describe(to, true) + " is connected twice: from " + Describe(c.from, false) +
           " and from " + Describe(from, false) + "; an input has one source");
      return;
    }
  }
  for (const auto& targets : diagram_->exported_inputs_) {
    for (const Endpoint& t : targets) {
      if (t == to) {
        Fail(at + "input " + Describe(to, true) + " is connected twice: it is exported as a diagram "
             "input and also fed by " + Describe(from, false));
        return;
      }
    }
  }
  diagram_->connections_.push_back({from, to});
}

void DiagramBuilder::ExportInput(const std::string& inner, const std::string& name,
                                 const std::string& where) {
  Endpoint e;
  if (Parse(inner, true, where, &e)) ExportInputEndpoint(e, name, where);
}

void DiagramBuilder::ExportOutput(const std::string& inner, const std::string& name,
                                  const std::string& where) {
  Endpoint e;
  if (Parse(inner, false, where, &e)) ExportOutputEndpoint(e, name, where);
}

void DiagramBuilder::ExportInputEndpoint(Endpoint inner, const std::string& name,
                                         const std::string& where) {
  const std::string at = where.empty() ? "" : where + ": ";
  if (!IsChild(inner.system)) {
    Fail(at + "cannot export a port of '" + inner.system->name() + "': not in diagram '" +
         diagram_->name() + "'");
    return;
  }
  for (const Connection& c : diagram_->connections_) {
    if (c.to == inner) {
      Fail(at + "input " + Describe(inner, true) + " is connected twice: fed by " +
           Describe(c.from, false) + " and exported as diagram input '" + name + "'");
      return;
    }
  }
  const InputPortInfo& in = inner.system->input_info(inner.port);
  const int existing = diagram_->FindInput(name);
  if (existing >= 0) {
    if (diagram_->input_info(existing).type != in.type) {
      Fail(at + "diagram input '" + diagram_->name() + "." + name + "' has type " +
           diagram_->input_info(existing).type_name + " but " + Describe(inner, true) +
           " does not: one exported input feeds ports of one type");
      return;
    }
    diagram_->exported_inputs_[existing].push_back(inner);
    return;
  }
  if (diagram_->FindOutput(name) >= 0 || name.empty() || name.find('.') != std::string::npos) {
    Fail(at + "diagram '" + diagram_->name() + "': '" + name + "' is not a usable port name");
    return;
  }
  InputPortInfo info = in;
  info.name = name;
  diagram_->AddExportedInput(std::move(info));
  diagram_->exported_inputs_.push_back({inner});
}

void DiagramBuilder::ExportOutputEndpoint(Endpoint inner, const std::string& name,
                                          const std::string& where) {
  const std::string at = where.empty() ? "" : where + ": ";
  if (!IsChild(inner.system)) {
    Fail(at + "cannot export a port of '" + inner.system->name() + "': not in diagram '" +
         diagram_->name() + "'");
    return;
  }
  if (diagram_->FindOutput(name) >= 0 || diagram_->FindInput(name) >= 0 || name.empty() ||
      name.find('.') != std::string::npos) {
    Fail(at + "diagram '" + diagram_->name() + "': output name '" + name +
         "' is used twice or not a usable port name");
    return;
  }
  OutputPortInfo info = inner.system->output_info(inner.port);
  info.name = name;
  info.calc = nullptr;  // exported outputs are read from the inner block's storage
  info.feedthrough.clear();
  diagram_->AddExportedOutput(std::move(info));
  diagram_->exported_outputs_.push_back(inner);
}

std::unique_ptr<Diagram> DiagramBuilder::Build() {
  if (built_) throw std::logic_error("DiagramBuilder: Build called twice");
  Diagram& d = *diagram_;
  // Unconnected inputs of the direct children.
  for (const auto& c : d.children_) {
    for (int i = 0; i < c->num_inputs(); ++i) {
      const Endpoint e{c.get(), i};
      bool fed = c->input_info(i).has_default;
      for (const Connection& k : d.connections_) fed = fed || k.to == e;
      for (const auto& targets : d.exported_inputs_)
        for (const Endpoint& t : targets) fed = fed || t == e;
      if (!fed) {
        Fail("input " + Describe(e, true) + " of " + c->kind() + " '" + c->name() +
             "' is not connected and has no default: connect it to an output, or export it "
             "as an input of diagram '" + d.name() + "'");
      }
    }
  }
  // Exported inputs have a default when every inner input they feed has one.
  for (int i = 0; i < d.num_inputs(); ++i) {
    bool all = true;
    for (const Endpoint& t : d.exported_inputs_[i]) all = all && t.system->input_info(t.port).has_default;
    const_cast<InputPortInfo&>(d.input_info(i)).has_default = all;
  }
  // Flatten.
  Schedule& s = d.schedule_;
  Flattener f(&s);
  f.AddLeaves(d, "");
  if (errors_.empty()) {
    f.Wire(d);
    for (const auto& targets : d.exported_inputs_) {
      s.exported_input_targets.emplace_back();
      for (const Endpoint& t : targets) f.ResolveInputs(t, &s.exported_input_targets.back());
    }
    for (const Endpoint& e : d.exported_outputs_) s.exported_output_sources.push_back(f.ResolveOutput(e));
  }
  // Rates.
  for (auto& leaf : s.leaves) {
    const double p = leaf.system->period();
    if (p == 0.0) continue;
    const double ratio = p / d.base_step_;
    const long n = std::lround(ratio);
    if (n < 1 || std::abs(ratio - n) > 1e-9 * std::max(1.0, ratio)) {
      Fail("system '" + leaf.path + "' has period " + std::to_string(p) +
           " s, which is not an integer multiple of the base step " + std::to_string(d.base_step_) +
           " s of diagram '" + d.name() + "': change the period or the base step");
    } else {
      leaf.period_ticks = n;
    }
  }
  if (errors_.empty()) {
    const std::string loop = OrderOutputs(&s);
    if (!loop.empty()) {
      Fail("algebraic loop in diagram '" + d.name() + "': " + loop +
           "; break it with a block whose output does not read that input directly (a state, a "
           "delay or a zero-order hold)");
    }
  }
  if (!errors_.empty()) {
    std::string msg = errors_.size() == 1 ? "" : std::to_string(errors_.size()) + " problems:\n";
    for (size_t i = 0; i < errors_.size(); ++i) msg += (errors_.size() == 1 ? "" : "  - ") + errors_[i] + (i + 1 < errors_.size() ? "\n" : "");
    throw InputError(msg);
  }
  built_ = true;
  return std::move(diagram_);
}

}  // namespace braver
