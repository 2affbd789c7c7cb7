#include "diagrams/state_replay.h"

#include "systems/framework/simulator.h"

namespace braver {

StateReplay::StateReplay(std::string name, std::vector<RobotState> states, double period_s)
    : System(std::move(name)), states_(std::move(states)) {
  if (states_.empty()) throw InputError("state replay '" + this->name() + "': no states to play");
  DeclarePeriod(period_s);
  state_ = DeclareOutput<RobotState>("state", "", &StateReplay::CalcState, {});
  index_ = DeclareState<long>("index", 0L);
}

std::vector<RobotState> RecordWalkStates(const WalkOptions& o, double seconds) {
  WalkOptions opt = o;
  opt.duration_s = seconds;
  WalkLoop loop = BuildWalkLoop(opt);
  Simulator sim(*loop.diagram);
  sim.Initialize();
  std::vector<RobotState> states;
  const double T = o.controller.period_s;
  const long n = static_cast<long>(seconds / T);
  for (long k = 0; k < n; ++k) {
    states.push_back(sim.context().Get(loop.plant->state()));
    sim.AdvanceTo((k + 1) * T);
  }
  return states;
}

}  // namespace braver
