#pragma once
// DiagramBuilder: adds systems, connects their ports, exports ports, and Build()s a Diagram.
//
// Build() validates and throws one InputError listing every problem, each naming the systems and
// ports involved and how to fix it:
//   - an input left unconnected without a default,
//   - two systems with one name,
//   - an input connected twice,
//   - a type mismatch (only possible when connecting by name, e.g. from a text spec),
//   - an algebraic loop, reported as the path of `system.port` names around it,
//   - a block period that is not an integer multiple of the base step.
// It then computes the one evaluation order used by every run (see Schedule).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "systems/framework/diagram.h"

namespace braver {

class DiagramBuilder {
 public:
  explicit DiagramBuilder(std::string name = "diagram");

  // Constructs a block in place: b.Add<LowPassFilter<3>>("lpf", params...).
  template <class S, class... Args>
  S& Add(Args&&... args) {
    return Add(std::make_unique<S>(std::forward<Args>(args)...));
  }
  template <class S>
  S& Add(std::unique_ptr<S> system) {
    S& ref = *system;
    AddSystem(std::unique_ptr<System>(std::move(system)));
    return ref;
  }

  template <class T>
  void Connect(OutputPort<T> from, InputPort<T> to) {
    ConnectEndpoints({from.system, from.index}, {to.system, to.index}, "");
  }
  // Connects "system.port" to "system.port", checking names and types at run time. `where`
  // (e.g. "spec.yaml:12") prefixes error messages.
  void Connect(const std::string& from, const std::string& to, const std::string& where = "");

  // Makes an inner port a port of the diagram. Exporting several inner inputs under one name
  // feeds them all from the one diagram input.
  template <class T>
  void ExportInput(InputPort<T> inner, const std::string& name) {
    ExportInputEndpoint({inner.system, inner.index}, name, "");
  }
  template <class T>
  void ExportOutput(OutputPort<T> inner, const std::string& name) {
    ExportOutputEndpoint({inner.system, inner.index}, name, "");
  }
  void ExportInput(const std::string& inner, const std::string& name, const std::string& where = "");
  void ExportOutput(const std::string& inner, const std::string& name, const std::string& where = "");

  // The simulator's base step, s (default 0.5 ms). Every block period must be a multiple of it.
  void SetBaseStep(double base_step_s);
  // A direct child by name, or nullptr.
  System* Find(const std::string& name) const;

  std::unique_ptr<Diagram> Build();

 private:
  void AddSystem(std::unique_ptr<System> system);
  void ConnectEndpoints(Endpoint from, Endpoint to, const std::string& where);
  void ExportInputEndpoint(Endpoint inner, const std::string& name, const std::string& where);
  void ExportOutputEndpoint(Endpoint inner, const std::string& name, const std::string& where);
  // Parses "system.port" into an endpoint of a child; records an error and returns false if not.
  bool Parse(const std::string& text, bool input, const std::string& where, Endpoint* e);
  bool IsChild(const System* s) const;
  std::string Describe(Endpoint e, bool input) const;
  void Fail(std::string message) { errors_.push_back(std::move(message)); }

  std::unique_ptr<Diagram> diagram_;
  std::vector<std::string> errors_;
  bool built_ = false;
};

}  // namespace braver
