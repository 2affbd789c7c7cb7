#pragma once
// `braver run drop`: BRAVER on the vertical gantry dropped from 2 cm above standing onto the
// ground, the legs held in the nominal stance by a joint PD fed by the encoders; writes
// DIR/log.csv and DIR/summary.json (the contact-force balance against m g once settled).
// Exit status 3 if the robot fell (torso origin below 30 % of its initial height) or the state
// became non-finite; 0 otherwise, settled or not (summary.json says).
#include <string>
#include <vector>

namespace braver {
int DropScenario(const std::vector<std::string>& args);
}
