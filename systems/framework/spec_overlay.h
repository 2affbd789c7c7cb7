#pragma once
// SpecOverlay: a diagram spec written as another spec and its differences, so that the paper's
// alternative wirings (another estimator, compensation on, the estimated state, ...) are
// declared, not copied. A spec file with `extends` is resolved into a plain spec before it is
// built (diagram_spec.h):
//
//   extends: walk.yaml                 # the base spec, relative to this file (it may extend another)
//   name: walk                         # optional: replaces the base's name (and its description)
//   set:                               # parameters of the base's systems, by system name;
//     proposed: {moving_average: false}    # a nested diagram's system as outer/inner
//   remove_systems: [observer_model]   # and every connection from or to them
//   add_systems: [...]                 # appended to `systems`, same schema
//   remove_connections: [plant.state -> controller.state]   # must exist in the base
//   add_connections: [...]             # appended to `connections`
//   add_channels:                      # log channels inserted into a LogSink's list
//     - {system: log, after: grf_est, channels: [...]}      # after or before a channel; neither: at the end
//
// Keys other than these are an error naming the key; so is a system, connection or channel the
// base does not have, or an `extends` chain deeper than 8 (a cycle).
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace braver {

// The plain spec of the file at `path` (extends resolved); the text of a file without `extends`
// unchanged. InputError naming the file and line of what is wrong. `extended` (optional) gets the
// files it extends, nearest first: a line number of the plain spec may be in any of them.
YAML::Node ResolveSpecFile(const std::string& path, std::vector<std::string>* extended = nullptr);
// The same for a text (`source` names it in errors; `extends` is relative to `base_dir`).
YAML::Node ResolveSpecText(const std::string& text, const std::string& source, const std::string& base_dir,
                           std::vector<std::string>* extended = nullptr);

}  // namespace braver
