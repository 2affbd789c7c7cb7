#pragma once
// Text form of a diagram (YAML), built through a BlockRegistry:
//
//   name: filter_demo
//   base_step: 0.0005            # s (default 0.0005)
//   systems:
//     - {name: source, type: SineSource, size: 1, amplitude: 1.0, frequency_hz: 0.5}
//     - {name: lpf, type: LowPassFilter, size: 1, period: 0.002, cutoff_hz: 5}
//     - name: inner              # a nested diagram, same schema
//       diagram: {systems: [...], connections: [...], exports: {...}}
//   connections:
//     - source.y -> lpf.u
//   exports:                     # optional: the diagram's own ports
//     inputs:  {u: lpf.u}        # diagram input name: inner input (a list feeds several)
//     outputs: {y: lpf.y}
//
// Every key of a block entry other than name/type/diagram is a parameter of its factory. A spec
// may instead extend another and list its differences (`extends`: spec_overlay.h).
// Errors name the file and line, and the block or port.
#include <memory>
#include <string>

#include "systems/framework/block_registry.h"
#include "systems/framework/diagram.h"

namespace braver {

std::unique_ptr<Diagram> BuildDiagramFromSpecFile(const std::string& path, const BlockRegistry& registry);
// `source` names the text in error messages (e.g. a file name).
std::unique_ptr<Diagram> BuildDiagramFromSpecText(const std::string& text, const std::string& source,
                                                  const BlockRegistry& registry);

}  // namespace braver
