#pragma once
// The replay page template: apps/viewer/template.html with the esbuild bundle of apps/viewer/src
// inlined, generated at build time (apps/CMakeLists.txt -> build/apps/replay_template.cc). The
// data block holds the placeholder kReplayDataPlaceholder, which ReplayPage replaces.
namespace braver {
extern const char* const kReplayDataPlaceholder;
const char* ReplayTemplate();
}
