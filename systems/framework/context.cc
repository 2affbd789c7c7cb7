#include "systems/framework/context.h"

#include "systems/framework/system.h"

namespace braver {

Context::Context(const System& system, const double* time) : system_(&system), time_(time) {
  inputs_.assign(system.num_inputs(), nullptr);
  defaults_.resize(system.num_inputs());
  for (int i = 0; i < system.num_inputs(); ++i) {
    if (system.input_info(i).has_default) defaults_[i] = system.input_info(i).make_value();
  }
  for (int i = 0; i < system.num_outputs(); ++i) {
    owned_outputs_.push_back(system.output_info(i).make_value());
    outputs_.push_back(owned_outputs_.back()->raw());
  }
  for (int i = 0; i < system.num_states(); ++i) {
    owned_states_.push_back(system.state_info(i).make_value());
    states_.push_back(owned_states_.back()->raw());
  }
}

}  // namespace braver
