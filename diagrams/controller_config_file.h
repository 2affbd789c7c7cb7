#pragma once
// The walking controller's YAML configuration (diagrams/config/controller.yaml holds the
// shipped defaults, the same values as ControllerConfig's in C++). A file may set any subset of
// keys; an unknown key or a value of the wrong type is an InputError naming the file, line and
// key. The values are then checked (CheckControllerConfig); a bad one is an InputError naming the
// file and the key, e.g. "my.yaml: period_s must be in (0, 0.1] s (0.002 for 500 Hz), got 0".
#include <string>

#include "systems/controllers/controller_config.h"

namespace braver {

// The base step of the diagrams the controller runs in (diagrams/walk_loop.cc): period_s must be
// a multiple of it.
constexpr double kControllerBaseStepS = 0.5e-3;

// Reads `path` over the defaults in `config`.
void LoadControllerConfig(const std::string& path, ControllerConfig* config);
void LoadControllerConfigText(const std::string& text, const std::string& source, ControllerConfig* config);
// The shipped defaults file.
std::string DefaultControllerConfigPath();

}  // namespace braver
