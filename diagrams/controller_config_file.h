#pragma once
// The walking controller's YAML configuration (diagrams/config/controller.yaml holds the
// shipped defaults, the same values as ControllerConfig's in C++). A file may set any subset of
// keys; an unknown key or a value of the wrong type is an InputError naming the file, line and
// key.
#include <string>

#include "systems/controllers/controller_config.h"

namespace braver {

// Reads `path` over the defaults in `config`.
void LoadControllerConfig(const std::string& path, ControllerConfig* config);
void LoadControllerConfigText(const std::string& text, const std::string& source, ControllerConfig* config);
// The shipped defaults file.
std::string DefaultControllerConfigPath();

}  // namespace braver
