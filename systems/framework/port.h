#pragma once
// Typed port handles and the type-erased port descriptions a System keeps.
//
// InputPort<T> / OutputPort<T> are what block authors and diagram builders pass around: they
// carry the value type T, so DiagramBuilder::Connect(OutputPort<T>, InputPort<T>) does not
// compile for mismatched types. Ports connected by name (text specs) are checked at run time
// through PortInfo::type.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <typeindex>
#include <vector>

#include "systems/framework/abstract_value.h"

namespace braver {

class System;
class Context;

template <class T>
struct InputPort {
  const System* system = nullptr;
  int index = -1;
};

template <class T>
struct OutputPort {
  const System* system = nullptr;
  int index = -1;
};

// Index of a state (or scratch) value in a System's Context.
template <class T>
struct StateIndex {
  int index = -1;
};

// What a port is, independent of its value type.
struct PortInfo {
  std::string name;
  std::string unit;       // SI unit of the value, "" when it has none or mixed units
  std::string type_name;  // TypeName<T>()
  std::type_index type = typeid(void);
  // Makes the storage for one value (an output's value or an input's default).
  std::function<std::unique_ptr<AbstractValue>()> make_value;
};

struct InputPortInfo : PortInfo {
  bool has_default = false;  // an unconnected input with a default reads make_value()'s value
};

struct OutputPortInfo : PortInfo {
  // Computes the value from the owning system's Context into the storage at `out`.
  std::function<void(const Context&, void* out)> calc;
  // Indices of the inputs this output reads directly (direct feedthrough); used to order the
  // evaluation and to find algebraic loops.
  std::vector<int> feedthrough;
};

}  // namespace braver
