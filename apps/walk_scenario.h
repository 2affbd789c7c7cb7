#pragma once
// `braver run walk`: the closed loop walking at a commanded speed, with optional disturbances
// and props; writes DIR/log.csv and DIR/summary.json; exit 3 if the robot fell.
#include <string>
#include <vector>

#include "diagrams/walk_run.h"

namespace braver {

// A finished `run walk` handed to its caller: the run with its log in memory and the text of
// its summary.json.
struct WalkRun {
  WalkResult result;
  std::string summary_json;
};

int WalkScenario(const std::vector<std::string>& args);
// The same, handing the run to `run` (when it ran: not for --help, --validate or --graph).
int WalkScenarioRun(const std::vector<std::string>& args, WalkRun* run);
// The main demo: the walk with a forward push and a lateral sine force, with plots.
int WalkDemo(const std::vector<std::string>& args);
}
