#pragma once
// PythonSystem: a leaf block whose outputs and discrete update are Python callables; the C++
// side of braver.LeafSystem (python/braver/leaf_system.py), so that a block written in Python
// runs inside a C++ diagram beside the C++ blocks.
//
// Made from the Python block's declarations (read once, in the constructor; fixed afterwards):
//   block.name, block.period (s; 0: every base step), block.kind_name
//   block._inputs   [(name, size, unit, default or None)]
//   block._outputs  [(name, size, unit, calc, [names of the inputs it reads directly])]
//   block._states   [(name, initial value: a 1-D float64 array)]
//   block._has_update, block.update
// Port types: size N >= 1 is Vector<N> (N <= kMaxPortSize), size 0 is double, so the ports connect
// to C++ ports of those types. States are Eigen::VectorXd values in the Context, so one diagram
// runs in many contexts as with C++ blocks.
// Semantics are the framework's: at a sample time each output is calc(ctx) (a function of time,
// state and inputs), then update(ctx) sets the next state with ctx.set_state(name, value).
// ctx is a PythonContext, valid only during the call.
// Cost: one Python call per output and per update at each sample, with numpy copies of the
// inputs read; these calls allocate (a Python block is not on the allocation-free path).
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver::python {

namespace py = pybind11;

class PythonSystem;

// What a Python calc or update sees: time, inputs and state of one block in one Context.
class PythonContext {
 public:
  PythonContext(const PythonSystem* system, const Context* ctx, Context* mutable_ctx)
      : system_(system), ctx_(ctx), mutable_ctx_(mutable_ctx) {}
  double time() const;
  // Input by name or index: a float64 array of the port's size (a float for a double port).
  py::object input(py::handle port) const;
  // State by name or index: a float64 array (a copy).
  py::object state(py::handle name) const;
  // Only in update: the state for the next sample (same size as declared).
  void set_state(py::handle name, py::handle value);
  void Invalidate() { ctx_ = nullptr; mutable_ctx_ = nullptr; }

 private:
  const Context& ctx() const;
  int FindStateIndex(py::handle name) const;
  // The port or state `key` names (a name or an index below `count`); InputError listing `names`.
  int Index(py::handle key, int count, const std::function<int(const std::string&)>& find, const char* what,
            const std::string& names) const;
  const PythonSystem* system_;
  const Context* ctx_;
  Context* mutable_ctx_;
};

class PythonSystem final : public System {
 public:
  static constexpr int kMaxPortSize = 16;

  // Throws InputError naming the block and the declaration that is wrong.
  explicit PythonSystem(py::object block);
  ~PythonSystem() override;
  std::string kind() const override { return kind_; }
  void Update(Context& ctx) const override;

  int input_size(int i) const { return input_sizes_.at(i); }
  int FindState(const std::string& name) const;
  std::string StateNames() const;
  int state_size(int i) const { return state_sizes_.at(i); }
  // "Python block 'name'" for messages.
  std::string Describe() const;

 private:
  void CalcOutput(int output, const Context& ctx, void* out) const;
  template <int N>
  void DeclareVectorInput(const std::string& name, const std::string& unit, py::handle default_value);
  template <int N>
  void DeclareVectorOutput(int index, const std::string& name, const std::string& unit, std::vector<int> feedthrough);

  py::object block_;
  std::string kind_;
  std::vector<int> input_sizes_, output_sizes_, state_sizes_;
  std::vector<py::object> calcs_;
  py::object update_;
};

}  // namespace braver::python
