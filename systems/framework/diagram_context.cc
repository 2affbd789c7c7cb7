#include "systems/framework/diagram_context.h"

namespace braver {

DiagramContext::DiagramContext(const Diagram& diagram) : diagram_(&diagram) {
  const Schedule& s = diagram.schedule();
  for (size_t l = 0; l < s.leaves.size(); ++l) {
    leaves_.push_back(std::make_unique<Context>(*s.leaves[l].system, &time_));
    index_[s.leaves[l].system] = static_cast<int>(l);
  }
  for (size_t l = 0; l < s.leaves.size(); ++l) {
    for (size_t i = 0; i < s.input_sources[l].size(); ++i) {
      const Schedule::Source src = s.input_sources[l][i];
      leaves_[l]->set_input_source(
          static_cast<int>(i), src.leaf >= 0 ? leaves_[src.leaf]->output_storage(src.output)
                                             : leaves_[l]->default_storage(static_cast<int>(i)));
    }
  }
}

AbstractValue& DiagramContext::FixInput(int leaf, int input) {
  if (leaf < 0 || leaf >= num_leaves()) throw std::out_of_range("DiagramContext::FixInput: no leaf " + std::to_string(leaf));
  Context& c = *leaves_[leaf];
  if (input < 0 || input >= c.system().num_inputs()) {
    throw InputError("system '" + c.system().name() + "' has no input number " + std::to_string(input) +
                     "; its inputs are: " + c.system().InputNames());
  }
  fixed_.push_back(c.system().input_info(input).make_value());
  c.set_input_source(input, fixed_.back()->raw());
  return *fixed_.back();
}

AbstractValue& DiagramContext::FixExportedInput(int input) {
  const Schedule& s = diagram_->schedule();
  if (input < 0 || input >= diagram_->num_inputs()) {
    throw InputError("diagram '" + diagram_->name() + "' has no input number " + std::to_string(input) +
                     "; its inputs are: " + diagram_->InputNames());
  }
  fixed_.push_back(diagram_->input_info(input).make_value());
  for (const auto& [leaf, in] : s.exported_input_targets[input]) leaves_[leaf]->set_input_source(in, fixed_.back()->raw());
  return *fixed_.back();
}

void DiagramContext::CheckInputsFed() const {
  const Schedule& s = diagram_->schedule();
  for (int i = 0; i < diagram_->num_inputs(); ++i) {
    for (const auto& [leaf, in] : s.exported_input_targets[i]) {
      if (!leaves_[leaf]->input_resolved(in)) {
        throw InputError("diagram '" + diagram_->name() + "' cannot run: its input '" + diagram_->input_info(i).name +
                         "' is not fed; add it into a parent diagram and connect it, give the inner port a "
                         "default, or fix its value (DiagramContext::FixExportedInput)");
      }
    }
  }
}

Context& DiagramContext::Of(const System& leaf_system) {
  auto it = index_.find(&leaf_system);
  if (it == index_.end()) {
    throw std::logic_error("system '" + leaf_system.name() + "' is not a leaf of diagram '" +
                           diagram_->name() + "'");
  }
  return *leaves_[it->second];
}

const Context& DiagramContext::Of(const System& leaf_system) const {
  return const_cast<DiagramContext*>(this)->Of(leaf_system);
}

const void* DiagramContext::OutputStorage(const System* system, int port) const {
  if (system == diagram_) {
    const auto [leaf, out] = diagram_->schedule().exported_output_sources.at(port);
    return leaves_[leaf]->output_storage(out);
  }
  if (system->is_diagram()) {
    // An exported output of a nested diagram: follow it down to its leaf.
    const Endpoint e = static_cast<const Diagram*>(system)->exported_outputs().at(port);
    return OutputStorage(e.system, e.port);
  }
  return const_cast<Context&>(Of(*system)).output_storage(port);
}

}  // namespace braver
