#pragma once
// AbstractValue / Value<T>: type-erased storage for one port value or one state, owned by a
// Context. Created once when a Context is made; the 500 Hz tick only reads and writes the T
// inside through raw pointers resolved at that time.
#include <typeindex>
#include <utility>

namespace braver {

class AbstractValue {
 public:
  virtual ~AbstractValue() = default;
  virtual void* raw() = 0;
  virtual std::type_index type() const = 0;
};

template <class T>
class Value final : public AbstractValue {
 public:
  explicit Value(T v) : value_(std::move(v)) {}
  void* raw() override { return &value_; }
  std::type_index type() const override { return typeid(T); }
  T& get() { return value_; }

 private:
  T value_;
};

}  // namespace braver
