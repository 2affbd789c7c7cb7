#include "systems/framework/register_framework_blocks.h"

#include "systems/framework/log_sink.h"

namespace braver {
namespace {

template <int N>
void AddVectorChannel(LogSink& sink, const std::string& name, const std::vector<std::string>& cols,
                      const std::vector<std::string>& units) {
  sink.AddChannel<Eigen::Matrix<double, N, 1>>(name, cols, units);
}

std::unique_ptr<System> MakeLogSink(const std::string& name, const Params& p, const LogChannelTypes& types) {
  auto sink = std::make_unique<LogSink>(name, p.GetDouble("period"), p.GetDouble("max_duration", 60.0));
  const YAML::Node channels = p.GetNode("channels");
  if (!channels || !channels.IsSequence() || channels.size() == 0) {
    p.Fail("channels", "must be a list of {name, size[, columns, units]} or {name, type[, columns, units]}");
  }
  for (const YAML::Node& c : channels) {
    if (!c.IsMap() || !c["name"]) p.Fail("channels", "entries need a 'name'");
    const std::string ch = c["name"].Scalar();
    // The channel's own keys, read with the same typed getters (and errors) as a block's.
    const Params cp(c, p.where() + ", parameter 'channels', channel '" + ch + "'", {"name"});
    const std::string type = cp.GetString("type", "");
    const auto typed = types.types.find(type);
    if (!type.empty() && typed == types.types.end()) {
      std::string known;
      for (const auto& [k, v] : types.types) known += (known.empty() ? "" : ", ") + k;
      cp.Fail("type", "is '" + type + "', not a loggable type; known: " + (known.empty() ? "none" : known) + " (or give a size for a vector)");
    }
    if (!type.empty() && cp.Has("size")) cp.Fail("size", "is given by the channel's type '" + type + "'");
    const int size = type.empty() ? cp.GetInt("size", 1) : typed->second.first;
    if (size < 1) cp.Fail("size", "must be >= 1, got " + std::to_string(size));
    const YAML::Node col_node = cp.GetNode("columns");
    const YAML::Node unit_node = cp.GetNode("units");
    if (col_node && !col_node.IsSequence()) cp.Fail("columns", "must be a list of column names");
    if (unit_node && !unit_node.IsScalar() && !unit_node.IsSequence()) cp.Fail("units", "must be a unit or a list of units");
    std::vector<std::string> cols, units;
    if (col_node) {
      for (const auto& x : col_node) cols.push_back(x.Scalar());
    } else if (size == 1) {
      cols.push_back(ch);
    } else {
      for (int i = 0; i < size; ++i) cols.push_back(ch + "_" + std::to_string(i));
    }
    if (unit_node && unit_node.IsScalar()) {
      units.assign(static_cast<std::size_t>(size), unit_node.Scalar());
    } else if (unit_node) {
      for (const auto& x : unit_node) units.push_back(x.Scalar());
    }
    const bool scalar = cp.GetBool("scalar", false);  // a `double` port instead of Vector<1>
    cp.CheckAllUsed();
    if (!type.empty()) {
      if (cols.size() != static_cast<std::size_t>(size)) cp.Fail("columns", "must name the " + std::to_string(size) + " columns of a " + type);
      typed->second.second(*sink, ch, cols, units);
      continue;
    }
    if (scalar) {
      sink->AddChannel<double>(ch, cols, units);
      continue;
    }
    switch (size) {
      case 1: AddVectorChannel<1>(*sink, ch, cols, units); break;
      case 2: AddVectorChannel<2>(*sink, ch, cols, units); break;
      case 3: AddVectorChannel<3>(*sink, ch, cols, units); break;
      case 6: AddVectorChannel<6>(*sink, ch, cols, units); break;
      case 4: AddVectorChannel<4>(*sink, ch, cols, units); break;
      case 9: AddVectorChannel<9>(*sink, ch, cols, units); break;
      case 12: AddVectorChannel<12>(*sink, ch, cols, units); break;
      default: p.Fail("channels", "channel '" + ch + "' has size " + std::to_string(size) + "; supported sizes: 1, 2, 3, 4, 6, 9, 12");
    }
  }
  return sink;
}

}  // namespace

void RegisterFrameworkBlocks(BlockRegistry& registry) {
  std::shared_ptr<LogChannelTypes> types = registry.log_types();
  registry.Register("LogSink", "records its inputs at its period; writes CSV", [types](const std::string& name, const Params& p) {
    return MakeLogSink(name, p, *types);
  });
}

}  // namespace braver
