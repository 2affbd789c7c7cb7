#pragma once
// Context: everything of one leaf System that changes during a run: the time, pointers to its
// input values (the connected outputs' storage or the input's default), its output storage, its
// state and scratch values. Made by DiagramContext; a block sees only its own Context.
//
// Reading an input is one pointer dereference; nothing here allocates after construction.
#include <memory>
#include <vector>

#include "systems/framework/abstract_value.h"
#include "systems/framework/port.h"

namespace braver {

class System;

class Context {
 public:
  explicit Context(const System& system, const double* time);
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  const System& system() const { return *system_; }
  // Simulation time, s.
  double time() const { return *time_; }

  template <class T>
  const T& input(InputPort<T> p) const {
    return *static_cast<const T*>(inputs_[p.index]);
  }
  // The last computed value of one of the block's own outputs.
  template <class T>
  const T& output(OutputPort<T> p) const {
    return *static_cast<const T*>(outputs_[p.index]);
  }
  template <class T>
  const T& state(StateIndex<T> s) const {
    return *static_cast<const T*>(states_[s.index]);
  }
  template <class T>
  T& mutable_state(StateIndex<T> s) {
    return *static_cast<T*>(states_[s.index]);
  }
  // Scratch memory: writable from const Calc functions (declared with DeclareScratch).
  template <class T>
  T& scratch(StateIndex<T> s) const {
    return *static_cast<T*>(states_[s.index]);
  }

  // The value of input `i` as untyped storage (for generic blocks such as LogSink).
  const void* input_raw(int i) const { return inputs_[i]; }

  // Wiring, used by DiagramContext only.
  void* output_storage(int i) { return outputs_[i]; }
  void set_input_source(int i, const void* value) { inputs_[i] = value; }
  void* default_storage(int i) { return defaults_[i] ? defaults_[i]->raw() : nullptr; }
  bool input_resolved(int i) const { return inputs_[i] != nullptr; }

 private:
  const System* system_;
  const double* time_;
  std::vector<const void*> inputs_;
  std::vector<void*> outputs_;
  std::vector<void*> states_;
  std::vector<std::unique_ptr<AbstractValue>> owned_outputs_, owned_states_, defaults_;
};

}  // namespace braver
