#pragma once
// StateReplay: a source block that plays back recorded robot states, one per sample (the k-th
// sample outputs states[k mod n]), so that a controller can be run, timed and checked on the
// states of a real walking run without the plant. RecordWalkStates records them.
#include <string>
#include <vector>

#include "diagrams/walk_loop.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

class StateReplay final : public System {
 public:
  StateReplay(std::string name, std::vector<RobotState> states, double period_s);
  std::string kind() const override { return "StateReplay"; }
  OutputPort<RobotState> state() const { return state_; }
  void Update(Context& ctx) const override { ++ctx.mutable_state(index_); }

 private:
  void CalcState(const Context& ctx, RobotState* out) const {
    *out = states_[static_cast<size_t>(ctx.state(index_)) % states_.size()];
  }
  std::vector<RobotState> states_;
  OutputPort<RobotState> state_;
  StateIndex<long> index_;
};

// The plant's true state at every controller tick of a walking run of `seconds`.
std::vector<RobotState> RecordWalkStates(const WalkOptions& options, double seconds);

}  // namespace braver
