#pragma once
// StepCache<Memory>: the work memory through which an estimator block computes its sample once.
//
// Every estimator block has one Step(ctx, &next) that computes the memory after this sample
// (and with it every output) from the memory before it and this sample's inputs. Its several
// outputs and its Update all need that one result, so the first of them computes it into this
// scratch and the others reuse it. The cached result stays valid while the block's state and
// the time are unchanged; the inputs cannot change then (the Simulator computes a block's
// outputs after those of the blocks feeding it, and outputs are pure functions of time, state
// and inputs), and Update and Initialize, the only places that change the state, invalidate it.
// An input without direct feedthrough may still change after the outputs were computed (its
// source can come later in the order): a block reads such an input again in its Update.
namespace braver {

template <class Memory>
struct StepCache {
  Memory next;         // the memory after the sample at `time`
  double time = 0.0;   // s
  bool valid = false;  // `next` is this sample's result

  // This sample's result: step(&next) runs once per sample time t, later calls reuse it.
  template <class StepFn>
  const Memory& Get(double t, StepFn step) {
    if (!valid || time != t) {
      step(&next);
      time = t;
      valid = true;
    }
    return next;
  }
};

}  // namespace braver
