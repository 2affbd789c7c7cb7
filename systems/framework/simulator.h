#pragma once
// Simulator: steps a built Diagram on a fixed base step h (the diagram's base_step()).
//
// Tick k (time t_k = k h), for the blocks whose period divides t_k ("sampled" at t_k; a block
// of period 0 is sampled every tick):
//   1. their outputs are computed in the diagram's one evaluation order (the others hold their
//      last values: zero-order hold);
//   2. the stop conditions are checked; the first that fires ends the run with its reason;
//   3. their Update()s compute the state for the next sample from the state and inputs at t_k.
// Time is k h exactly (no accumulated rounding). After Initialize() nothing here allocates.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "systems/framework/diagram_context.h"

namespace braver {

struct SimResult {
  double time = 0.0;     // s, time reached
  long ticks = 0;        // base steps taken since Initialize
  bool stopped = false;  // a stop condition fired
  std::string reason;    // its reason
};

class Simulator {
 public:
  // A condition returns a reason to stop, or nullopt to go on. It runs every `every_ticks` base
  // steps (after outputs are computed) and must not allocate when it returns nullopt.
  using StopCheck = std::function<std::optional<std::string>(const DiagramContext&)>;

  explicit Simulator(const Diagram& diagram);

  DiagramContext& context() { return context_; }
  const DiagramContext& context() const { return context_; }
  const Diagram& diagram() const { return *diagram_; }
  double base_step() const { return h_; }
  double time() const { return context_.time(); }

  void AddStopCondition(std::string name, StopCheck check, long every_ticks = 1);
  // Time 0, each block's Initialize(), outputs at t = 0. Throws InputError if an input of the
  // diagram is not fed (DiagramContext::CheckInputsFed).
  void Initialize();
  // Steps until time t (rounded to the nearest base step) or until a stop condition fires.
  // Ends by computing the outputs at the time reached (for the caller to read); by default the
  // next call computes that tick's outputs once more before its stop checks and updates, so that
  // inputs fixed or states written between calls take effect at that tick.
  SimResult AdvanceTo(double t);
  // on: the caller promises that nothing writes to the context (fixed inputs, states, scratch)
  // between AdvanceTo calls; a call that starts at the tick where the last one ended then uses
  // that call's final outputs instead of computing them again (one evaluation of every sampled
  // block saved per call: half the work when stepping one sample per call, as the real-time
  // pacer does). Results are those of one AdvanceTo over the whole stretch. Either setting
  // forgets the last evaluation, so the next call computes its first tick's outputs.
  void set_reuse_outputs(bool on) {
    reuse_outputs_ = on;
    evaluated_tick_ = -1;
  }
  bool reuse_outputs() const { return reuse_outputs_; }

 private:
  struct Eval {
    const std::function<void(const Context&, void*)>* calc;
    const Context* ctx;
    void* out;
    int group;
  };
  struct Upd {
    const System* system;
    Context* ctx;
    int group;
  };
  struct Stop {
    std::string name;
    StopCheck check;
    long every;
  };
  void SetActive();
  void EvalOutputs();

  const Diagram* diagram_;
  DiagramContext context_;
  double h_;
  long tick_ = 0;
  bool initialized_ = false;
  bool reuse_outputs_ = false;
  long evaluated_tick_ = -1;  // tick of the last final evaluation of AdvanceTo or Initialize
  std::vector<long> group_period_;
  std::vector<char> active_;
  std::vector<Eval> evals_;
  std::vector<Upd> updates_;
  std::vector<Stop> stops_;
  SimResult result_;
};

}  // namespace braver
