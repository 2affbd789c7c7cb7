#include "systems/framework/simulator.h"

#include <cmath>
#include <stdexcept>

namespace braver {

Simulator::Simulator(const Diagram& diagram)
    : diagram_(&diagram), context_(diagram), h_(diagram.base_step()) {
  const Schedule& s = diagram.schedule();
  std::vector<int> group_of_leaf(s.leaves.size());
  for (size_t l = 0; l < s.leaves.size(); ++l) {
    const long p = s.leaves[l].period_ticks;
    int g = 0;
    while (g < static_cast<int>(group_period_.size()) && group_period_[g] != p) ++g;
    if (g == static_cast<int>(group_period_.size())) group_period_.push_back(p);
    group_of_leaf[l] = g;
  }
  active_.assign(group_period_.size(), 1);
  for (const auto& [leaf, out] : s.eval_order) {
    Context& c = context_.leaf(leaf);
    evals_.push_back({&s.leaves[leaf].system->output_info(out).calc, &c, c.output_storage(out),
                      group_of_leaf[leaf]});
  }
  for (size_t l = 0; l < s.leaves.size(); ++l) {
    if (s.leaves[l].system->has_update())
      updates_.push_back({s.leaves[l].system, &context_.leaf(static_cast<int>(l)), group_of_leaf[l]});
  }
}

void Simulator::AddStopCondition(std::string name, StopCheck check, long every_ticks) {
  if (every_ticks < 1) throw std::invalid_argument("stop condition '" + name + "': every_ticks must be >= 1");
  stops_.push_back({std::move(name), std::move(check), every_ticks});
}

void Simulator::SetActive() {
  for (size_t g = 0; g < group_period_.size(); ++g) active_[g] = (tick_ % group_period_[g]) == 0;
}

void Simulator::EvalOutputs() {
  for (const Eval& e : evals_)
    if (active_[e.group]) (*e.calc)(*e.ctx, e.out);
}

void Simulator::Initialize() {
  context_.CheckInputsFed();
  tick_ = 0;
  context_.set_time(0.0);
  for (int l = 0; l < context_.num_leaves(); ++l) context_.leaf(l).system().Initialize(context_.leaf(l));
  SetActive();
  EvalOutputs();
  evaluated_tick_ = 0;
  result_ = SimResult{};
  initialized_ = true;
}

SimResult Simulator::AdvanceTo(double t) {
  if (!initialized_) Initialize();
  if (result_.stopped) return result_;
  const long target = std::lround(t / h_);
  while (tick_ < target) {
    SetActive();
    if (!reuse_outputs_ || tick_ != evaluated_tick_) EvalOutputs();
    for (const Stop& s : stops_) {
      if (tick_ % s.every != 0) continue;
      if (auto reason = s.check(context_)) {
        result_ = {context_.time(), tick_, true, s.name + ": " + *reason};
        return result_;
      }
    }
    for (const Upd& u : updates_)
      if (active_[u.group]) u.system->Update(*u.ctx);
    ++tick_;
    context_.set_time(static_cast<double>(tick_) * h_);
  }
  // Outputs at the time reached (pure functions of state, inputs and time: recomputing them at
  // the next tick gives the same values).
  SetActive();
  EvalOutputs();
  evaluated_tick_ = tick_;
  result_.time = context_.time();
  result_.ticks = tick_;
  return result_;
}

}  // namespace braver
