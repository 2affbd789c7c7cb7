#pragma once
// DiagramContext: the Contexts of all leaves of a built Diagram, wired so that every input points
// at the storage of the output that feeds it (or at its default). One Diagram can have many
// DiagramContexts (repeated runs, runs on several threads); each is independent.
#include <memory>
#include <unordered_map>
#include <vector>

#include "systems/framework/context.h"
#include "systems/framework/diagram.h"

namespace braver {

class DiagramContext {
 public:
  explicit DiagramContext(const Diagram& diagram);
  DiagramContext(const DiagramContext&) = delete;
  DiagramContext& operator=(const DiagramContext&) = delete;

  const Diagram& diagram() const { return *diagram_; }
  double time() const { return time_; }
  void set_time(double t) { time_ = t; }
  int num_leaves() const { return static_cast<int>(leaves_.size()); }
  Context& leaf(int i) { return *leaves_[i]; }
  const Context& leaf(int i) const { return *leaves_[i]; }
  // The Context of a leaf system of this diagram (at any depth); throws if it is not one.
  Context& Of(const System& leaf_system);
  const Context& Of(const System& leaf_system) const;

  // Feeds input `input` of leaf `leaf` from a value owned by this context instead of its source
  // (a connection, its default or a diagram input), for open-loop runs of a block. Returns that
  // value (made like the input's default: its default or zero), to be written between ticks.
  AbstractValue& FixInput(int leaf, int input);
  // Feeds every leaf input behind exported input `input` of the diagram from one value owned here.
  AbstractValue& FixExportedInput(int input);
  // Throws InputError naming the first input that has no value: an exported input of the diagram
  // without a default that was not fixed (a diagram that is run must have all its inputs fed).
  void CheckInputsFed() const;

  // The current value of an output of any leaf, or of an exported output of the diagram.
  template <class T>
  const T& Get(OutputPort<T> port) const {
    return *static_cast<const T*>(OutputStorage(port.system, port.index));
  }

  // Untyped form of Get (for generic readers, e.g. the Python module): the storage of output
  // `port` of `system` (a leaf, a nested diagram or this diagram).
  const void* OutputStorage(const System* system, int port) const;

 private:

  const Diagram* diagram_;
  double time_ = 0.0;
  std::vector<std::unique_ptr<Context>> leaves_;
  std::vector<std::unique_ptr<AbstractValue>> fixed_;  // values of fixed inputs
  std::unordered_map<const System*, int> index_;
};

}  // namespace braver
