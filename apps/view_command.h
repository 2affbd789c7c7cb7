#pragma once
// `braver view DIR... [-o FILE.html] [--urdf F]`: the replay page of existing run folders.
// One folder: DIR/replay.html by default. Several folders, or one folder whose sub-folders hold
// the runs (run drag / run box: off, gm10, proposed, ...): one page comparing them, written to
// their common parent's replay.html by default. --urdf: the model the runs used (default
// plants/models/braver.urdf). A folder without log.csv (and without runs below it) exits 2
// naming the file.
#include <string>
#include <vector>

namespace braver {
int ViewCommand(const std::vector<std::string>& args);
}
