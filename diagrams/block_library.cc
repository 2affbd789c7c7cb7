#include "diagrams/block_library.h"

#include "systems/framework/register_framework_blocks.h"
#include "systems/primitives/register_primitive_blocks.h"

namespace braver {

BlockRegistry MakeBlockLibrary() {
  BlockRegistry r;
  RegisterFrameworkBlocks(r);
  RegisterPrimitiveBlocks(r);
  return r;
}

}  // namespace braver
