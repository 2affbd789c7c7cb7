#include "systems/framework/diagram_context.h"

namespace braver {

DiagramContext::DiagramContext(const Diagram& diagram) : diagram_(&diagram) {
  const Schedule& s = diagram.schedule();
  for (int i = 0; i < diagram.num_inputs(); ++i) {
    if (!diagram.input_info(i).has_default) {
      throw InputError("diagram '" + diagram.name() + "' cannot run: its input '" +
                       diagram.input_info(i).name +
                       "' is not fed; add it into a parent diagram and connect it, or give the "
                       "inner port a default");
    }
  }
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
