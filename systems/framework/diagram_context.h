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
  // Throws InputError if an exported input of `diagram` has no default (a diagram that is run
  // must have all its inputs fed).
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

  // The current value of an output of any leaf, or of an exported output of the diagram.
  template <class T>
  const T& Get(OutputPort<T> port) const {
    return *static_cast<const T*>(OutputStorage(port.system, port.index));
  }

 private:
  const void* OutputStorage(const System* system, int port) const;

  const Diagram* diagram_;
  double time_ = 0.0;
  std::vector<std::unique_ptr<Context>> leaves_;
  std::unordered_map<const System*, int> index_;
};

}  // namespace braver
