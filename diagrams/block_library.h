#pragma once
// MakeBlockLibrary: the registry of every block type a text spec can name (framework,
// primitives, and the layers added later), so that `braver blocks` and specs see one list.
#include "systems/framework/block_registry.h"

namespace braver {
BlockRegistry MakeBlockLibrary();
}
