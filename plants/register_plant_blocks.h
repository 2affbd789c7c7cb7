#pragma once
// RegisterPlantBlocks: the plant's block types for text specs.
//   BraverPlant {urdf, period (s, 0.002), initial_joint_positions (6, rad; default the nominal
//                stance), loads: ["cart:mass=7", "box:mass=2:start=5:duration=10"]}
//   DisturbanceSource {period, disturbances: ["force:y:sine:amp=10:period=2", ...]}
#include "systems/framework/block_registry.h"

namespace braver {
void RegisterPlantBlocks(BlockRegistry& registry);
}
