#pragma once
// RegisterFrameworkBlocks: the framework's own block types for text specs: "LogSink".
//   - {name: log, type: LogSink, period: 0.002, max_duration: 10,
//      channels: [{name: raw, size: 1, columns: [raw], units: [m]}]}
// A channel of size N takes a Vector<N> (N in 1, 2, 3, 4, 6, 9, 12); `columns` defaults to
// name_0 .. name_{N-1} (or `name` alone for N = 1); `scalar: true` takes a double instead.
#include "systems/framework/block_registry.h"

namespace braver {
void RegisterFrameworkBlocks(BlockRegistry& registry);
}
