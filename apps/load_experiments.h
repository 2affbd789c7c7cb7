#pragma once
// `braver run drag` (the paper's Sec. V-A, Fig. 8: a 7 kg cart on a rope) and `braver run box`
// (Sec. V-B, Fig. 10: a 2 kg box on the torso for 10 s): the walk with the load three times,
// compensation off, by the GM observer and by the proposed estimator. Writes
// DIR/<variant>/log.csv and summary.json for off, gm<cut-off> and proposed, DIR/table.md
// (printed too): pitch and roll RMS, the mean true external wrench and each estimate's RMSE.
// Exit 0, or 3 if the robot fell in any variant.
#include <string>
#include <vector>

namespace braver {
int DragScenario(const std::vector<std::string>& args);
int BoxScenario(const std::vector<std::string>& args);
}
