#pragma once
// `braver run drop`: BRAVER on the vertical gantry dropped from 2 cm above standing onto the
// ground, the legs held in the nominal stance by a joint PD fed by the encoders; writes
// DIR/log.csv and DIR/summary.json (the contact-force balance against m g once settled).
#include <string>
#include <vector>

namespace braver {
int DropScenario(const std::vector<std::string>& args);
}
