#pragma once
// SweepFile: reads a sweep file (YAML) and expands it into the points of a SweepPlan.
//
//   scenario: walk                 # the `braver run` scenario of every point: walk | drop | observers
//   flags:                         # fixed flags of every point, in this order; a list repeats the
//     --duration: 6                #   flag; "" (or null) is a bare flag such as --plot
//     --disturbance: "force:x:pulse:amp={amp}:start={start}:duration=0.1"   # {axis} = its value
//   axes:                          # one entry per axis; exactly one of
//     - {name: amp, values: [20, 40, 60]}              #   values: a list
//     - {name: start, from: 3.0, to: 3.35, count: 8}   #   from, to, count: evenly spaced, ends included
//     - {flag: --speed, values: [0, 0.1]}              # a `run` flag: added as --speed VALUE
//     - {config: foot_placement.k_v, values: [0.1, 0.12]}  # a controller-config key (walk): written
//                                                      #   into the point's own config file; a
//                                                      #   value may be a list: [[0, 0, 300], ...]
//     - {flag: --seed, seeds: 4}                       #   seeds: N (1..N) or {first: F, count: N}
//     - {name: fault, cases: {nominal: "", mu: "--friction 0.5"}}  # named cases, each adding
//                                                      #   its flags (split at spaces)
//   zip: [[amp, start]]            # optional: axes that move together (same length); every other
//                                  #   axis, and every zip group, is crossed with the rest
//   table: [reason, drift_x_m]     # optional: summary.json fields results.md shows per point
//                                  #   (then every point is shown)
//
// An axis given by `name` only is a variable for {name} templates in flag values; a flag axis is
// also usable as {speed} (its name is the flag without dashes unless `name` is given). The
// product runs in file order, the last axis fastest. `--out` is the sweep's own (per point).
// Whether a flag or value is valid for the scenario is not checked here but by the app
// (SweepRunner's validator), which parses each point as `braver run` would.
// Every structural error is an InputError naming the file, the line and the entry.
#include <string>

#include "sweeps/sweep_plan.h"

namespace braver {

class SweepFile {
 public:
  static SweepPlan Load(const std::string& path);
  static SweepPlan Parse(const std::string& text, const std::string& source);
};

}  // namespace braver
