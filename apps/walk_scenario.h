#pragma once
// `braver run walk`: the closed loop walking at a commanded speed, with optional disturbances
// and props; writes DIR/log.csv and DIR/summary.json; exit 3 if the robot fell.
#include <string>
#include <vector>

namespace braver {
int WalkScenario(const std::vector<std::string>& args);
// The main demo: the walk with a forward push and a lateral sine force, with plots.
int WalkDemo(const std::vector<std::string>& args);
}
