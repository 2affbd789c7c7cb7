#pragma once
// `braver --version`: the project version, the git commit it was built from (with
// "+local-changes" when the tree had uncommitted edits at build time) and the data folder in use.
#include <string>

namespace braver {

std::string VersionText();

}  // namespace braver
