#pragma once
// Parse: runs a CLI11 parser over a subcommand's arguments. Returns -1 when parsing succeeded
// (go on), 0 after printing --help, 2 after printing a parse error with the usage.
// SplitList: "a,b,,c" -> {"a", "b", "c"} (empty items dropped).
// AddEngineOption: the --engine simbody|mujoco flag, written into *engine.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "plants/plant_config.h"

namespace braver {
int Parse(CLI::App& app, const std::vector<std::string>& args);
std::vector<std::string> SplitList(const std::string& text);
CLI::Option* AddEngineOption(CLI::App& app, PlantEngine* engine);
}
