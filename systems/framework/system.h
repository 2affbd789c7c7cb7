#pragma once
// System: a typed block with declared ports, state and an update rate (structure only: all that
// changes lives in a Context, so one System can run in many Contexts).
//
// A block declares in its constructor:
//   - inputs:  DeclareInput<T>(name, unit[, default])
//   - outputs: DeclareOutput<T>(name, unit, &Block::CalcX, {inputs it reads directly})
//   - state:   DeclareState<T>(name, factory)  (discrete state, changed only by Update)
//   - scratch: DeclareScratch<T>(name, factory) (preallocated work memory, writable in Calc)
//   - rate:    DeclarePeriod(seconds)  (0: every base step of the simulator)
// Semantics at each sample time t_k of the block (see Simulator): outputs are computed from the
// state and the inputs at t_k, then Update(ctx) computes the state for the next sample from the
// state and inputs at t_k. Between samples outputs are held (zero-order hold). Outputs must be
// pure functions of (time, state, inputs): anything random is drawn in Update.
#include <cmath>
#include <type_traits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "systems/framework/input_error.h"
#include "systems/framework/port.h"
#include "systems/framework/type_name.h"

namespace braver {

// A zero value of a port type: T::Zero() for Eigen matrices (whose default constructor leaves
// them uninitialised), T{} otherwise.
template <class T>
T ZeroValue() {
  if constexpr (std::is_base_of_v<Eigen::MatrixBase<T>, T>) {
    return T::Zero();
  } else {
    return T{};
  }
}

struct StateInfo {
  std::string name;
  std::string type_name;
  bool scratch = false;
  std::function<std::unique_ptr<AbstractValue>()> make_value;
};

class System {
 public:
  explicit System(std::string name);
  virtual ~System();
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  const std::string& name() const { return name_; }
  // The block's kind, shown in graphs and errors, e.g. "LowPassFilter<3>".
  virtual std::string kind() const;
  // Update period in seconds; 0 means every base step of the simulator.
  double period() const { return period_; }
  virtual bool is_diagram() const { return false; }
  // True when the block overrides Update (has a periodic discrete update).
  bool has_update() const { return has_update_; }

  int num_inputs() const { return static_cast<int>(inputs_.size()); }
  int num_outputs() const { return static_cast<int>(outputs_.size()); }
  int num_states() const { return static_cast<int>(states_.size()); }
  const InputPortInfo& input_info(int i) const { return inputs_.at(i); }
  const OutputPortInfo& output_info(int i) const { return outputs_.at(i); }
  const StateInfo& state_info(int i) const { return states_.at(i); }
  // Index of the named port, or -1.
  int FindInput(const std::string& name) const;
  int FindOutput(const std::string& name) const;
  // The named port as a typed handle; throws InputError naming the port and both types if the
  // name is unknown or the type differs.
  template <class T>
  InputPort<T> GetInput(const std::string& port) const {
    return {this, CheckedPort(port, true, typeid(T), TypeName<T>())};
  }
  template <class T>
  OutputPort<T> GetOutput(const std::string& port) const {
    return {this, CheckedPort(port, false, typeid(T), TypeName<T>())};
  }
  // "a, b, c": the names of the inputs or outputs, for error messages.
  std::string InputNames() const;
  std::string OutputNames() const;

  // Sets state from parameters at the start of a run (after the Context is made).
  virtual void Initialize(Context& ctx) const {}
  // The periodic discrete update; called at the block's sample times after outputs are computed.
  virtual void Update(Context& ctx) const {}

 protected:
  template <class T>
  InputPort<T> DeclareInput(std::string name, std::string unit = "",
                            std::optional<T> default_value = std::nullopt) {
    InputPortInfo info;
    FillPort<T>(&info, std::move(name), std::move(unit), default_value ? *default_value : ZeroValue<T>());
    info.has_default = default_value.has_value();
    inputs_.push_back(std::move(info));
    return {this, num_inputs() - 1};
  }

  // `calc` is a const member function void(const Context&, T*) of the derived block.
  template <class T, class S>
  OutputPort<T> DeclareOutput(std::string name, std::string unit,
                              void (S::*calc)(const Context&, T*) const,
                              std::vector<int> feedthrough, T prototype = ZeroValue<T>()) {
    OutputPortInfo info;
    FillPort<T>(&info, std::move(name), std::move(unit), std::move(prototype));
    const S* self = static_cast<const S*>(this);
    info.calc = [self, calc](const Context& ctx, void* out) { (self->*calc)(ctx, static_cast<T*>(out)); };
    info.feedthrough = std::move(feedthrough);
    for (int i : info.feedthrough) CheckInputIndex(i);
    outputs_.push_back(std::move(info));
    return {this, num_outputs() - 1};
  }

  // `calc` is any callable void(const Context&, T*) (for blocks whose ports are only known at
  // run time, e.g. a block written in Python); T is given explicitly: DeclareOutput<T>(...).
  template <class T, class F, std::enable_if_t<std::is_invocable_v<const F&, const Context&, T*>, int> = 0>
  OutputPort<T> DeclareOutput(std::string name, std::string unit, F calc, std::vector<int> feedthrough,
                              T prototype = ZeroValue<T>()) {
    OutputPortInfo info;
    FillPort<T>(&info, std::move(name), std::move(unit), std::move(prototype));
    info.calc = [calc = std::move(calc)](const Context& ctx, void* out) { calc(ctx, static_cast<T*>(out)); };
    info.feedthrough = std::move(feedthrough);
    for (int i : info.feedthrough) CheckInputIndex(i);
    outputs_.push_back(std::move(info));
    return {this, num_outputs() - 1};
  }

  // Discrete state made by `make` in each new Context.
  template <class T, class F, std::enable_if_t<std::is_invocable_v<F>, int> = 0>
  StateIndex<T> DeclareState(std::string name, F make) {
    return AddState<T>(std::move(name), std::move(make), false);
  }
  template <class T>
  StateIndex<T> DeclareState(std::string name, T initial) {
    return AddState<T>(std::move(name), [initial] { return initial; }, false);
  }
  // Work memory, writable from const Calc functions; never part of the block's meaning.
  template <class T, class F>
  StateIndex<T> DeclareScratch(std::string name, F make) {
    return AddState<T>(std::move(name), std::move(make), true);
  }

  void DeclarePeriod(double period_s);
  // Call from the constructor of a block that overrides Update without declaring state (a block
  // with discrete state gets its Update called without it).
  void DeclareUpdate() { has_update_ = true; }
  // For the ports of a Diagram: storage-less declarations with a given type.
  void AddInputInfo(InputPortInfo info) { inputs_.push_back(std::move(info)); }
  void AddOutputInfo(OutputPortInfo info) { outputs_.push_back(std::move(info)); }

 private:
  template <class T>
  void FillPort(PortInfo* info, std::string name, std::string unit, T prototype) {
    CheckPortName(name);
    info->name = std::move(name);
    info->unit = std::move(unit);
    info->type_name = TypeName<T>();
    info->type = typeid(T);
    info->make_value = [prototype] { return std::make_unique<Value<T>>(prototype); };
  }
  template <class T, class F>
  StateIndex<T> AddState(std::string name, F make, bool scratch) {
    StateInfo s;
    s.name = std::move(name);
    s.type_name = TypeName<T>();
    s.scratch = scratch;
    s.make_value = [make] { return std::make_unique<Value<T>>(make()); };
    states_.push_back(std::move(s));
    if (!scratch) has_update_ = true;  // discrete state is changed only by Update
    return {num_states() - 1};
  }
  void CheckPortName(const std::string& name) const;
  void CheckInputIndex(int i) const;
  int CheckedPort(const std::string& port, bool input, std::type_index type,
                  const std::string& type_name) const;

  std::string name_;
  double period_ = 0.0;
  bool has_update_ = false;
  std::vector<InputPortInfo> inputs_;
  std::vector<OutputPortInfo> outputs_;
  std::vector<StateInfo> states_;
};

// All inputs of the block, for DeclareOutput's feedthrough argument.
std::vector<int> AllInputs(const System& s);

}  // namespace braver
