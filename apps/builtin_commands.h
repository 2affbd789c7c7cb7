#pragma once
// RegisterBuiltinCommands: the commands of `braver`, in the order its help lists them, with the
// scenarios of `braver run` and `braver sweep push-map` (command_registry.h).
#include "apps/command_registry.h"

namespace braver {

void RegisterBuiltinCommands(CommandRegistry& registry);

}  // namespace braver
