#include "diagrams/block_library.h"

#include "systems/framework/register_framework_blocks.h"
#include "systems/primitives/register_primitive_blocks.h"
#include "systems/sensors/register_sensor_blocks.h"

namespace braver {

BlockRegistry MakeBlockLibrary() {
  BlockRegistry r;
  RegisterFrameworkBlocks(r);
  RegisterPrimitiveBlocks(r);
  RegisterSensorBlocks(r);
  return r;
}

}  // namespace braver
