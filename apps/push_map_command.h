#pragma once
// `braver sweep push-map`: the push-recovery map. While BRAVER walks, one 0.1 s push (a force
// pulse at the torso CoM) per point: direction (deg in the horizontal plane, 0 = forward +x,
// 90 = left +y) x impulse (N s; force = impulse / 0.1 s, split into x and y components) x gait
// phase (the push starts at push_at + phase * cycle / phases). Each point is a `run walk`
// whose summary gives survival (it did not fall) and push_recovery_s (apps/walk_scenario.cc).
// Writes, besides the sweep's results: DIR/envelope.csv and DIR/envelope.md (per direction and
// phase the largest impulse survived and the largest recovered from), DIR/envelope.png (polar:
// that impulse against the direction, one curve per phase, and their minimum) and
// DIR/heatmap_<direction>.png (impulse x phase, colour = recovery time, X = fell).
#include <string>
#include <vector>

namespace braver {
int PushMapCommand(const std::vector<std::string>& args);
}
