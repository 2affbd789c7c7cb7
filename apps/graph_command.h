#pragma once
// `braver graph DIAGRAM -o FILE`: draws a named diagram (or a .yaml spec) as .svg, .png or .dot.
#include <string>
#include <vector>

namespace braver {
int GraphCommand(const std::vector<std::string>& args);
}
