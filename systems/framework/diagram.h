#pragma once
// Diagram: a System made of other Systems (leaves or Diagrams) and the connections between
// their ports, with some inner ports exported as the diagram's own. Made by DiagramBuilder,
// immutable afterwards. Build() also flattens it: the leaves in a fixed order, the source of
// every leaf input, and one evaluation order of all leaf outputs (the Schedule).
#include <memory>
#include <string>
#include <vector>

#include "systems/framework/system.h"

namespace braver {

// A port of a direct child of a diagram.
struct Endpoint {
  const System* system = nullptr;
  int port = -1;
  bool operator==(const Endpoint& o) const { return system == o.system && port == o.port; }
};

struct Connection {
  Endpoint from;  // an output
  Endpoint to;    // an input
};

// The flattened form of a diagram, computed once at Build().
struct Schedule {
  struct Leaf {
    const System* system;
    std::string path;  // "sub/block": the names of the enclosing diagrams below this one
    long period_ticks;  // the block's period in base steps (>= 1)
  };
  struct Source {
    int leaf = -1;  // -1: the input reads its default (or an exported input of this diagram)
    int output = -1;
  };
  std::vector<Leaf> leaves;
  std::vector<std::vector<Source>> input_sources;  // [leaf][input]
  std::vector<std::pair<int, int>> eval_order;     // (leaf, output) in evaluation order
  // For each exported input of this diagram, the leaf inputs it feeds: (leaf, input).
  std::vector<std::vector<std::pair<int, int>>> exported_input_targets;
  std::vector<std::pair<int, int>> exported_output_sources;  // (leaf, output)
};

class Diagram final : public System {
 public:
  std::string kind() const override { return "Diagram"; }
  bool is_diagram() const override { return true; }

  double base_step() const { return base_step_; }
  const std::vector<std::unique_ptr<System>>& children() const { return children_; }
  const std::vector<Connection>& connections() const { return connections_; }
  // Inner inputs fed by each exported input; the inner output behind each exported output.
  const std::vector<std::vector<Endpoint>>& exported_inputs() const { return exported_inputs_; }
  const std::vector<Endpoint>& exported_outputs() const { return exported_outputs_; }
  const Schedule& schedule() const { return schedule_; }
  // A direct child by name, or nullptr.
  const System* FindChild(const std::string& name) const;
  // The leaf that a "path" names ("block" or "sub/block"), or nullptr.
  int FindLeaf(const std::string& path) const;

 private:
  friend class DiagramBuilder;
  explicit Diagram(std::string name) : System(std::move(name)) {}
  void AddExportedInput(InputPortInfo info) { AddInputInfo(std::move(info)); }
  void AddExportedOutput(OutputPortInfo info) { AddOutputInfo(std::move(info)); }

  double base_step_ = 0.0;
  std::vector<std::unique_ptr<System>> children_;
  std::vector<Connection> connections_;
  std::vector<std::vector<Endpoint>> exported_inputs_;
  std::vector<Endpoint> exported_outputs_;
  Schedule schedule_;
};

}  // namespace braver
