#include "plants/register_plant_blocks.h"

#include "plants/braver_plant.h"
#include "plants/disturbance_source.h"

namespace braver {
namespace {

std::vector<std::string> Strings(const Params& p, const std::string& key) {
  std::vector<std::string> out;
  const YAML::Node n = p.GetNode(key);
  if (!n) return out;
  if (!n.IsSequence()) p.Fail(key, "must be a list of strings");
  for (const auto& x : n) out.push_back(x.Scalar());
  return out;
}

}  // namespace

void RegisterPlantBlocks(BlockRegistry& r) {
  r.Register("BraverPlant", "BRAVER in Simbody: torques and wrench in, true state, torso motion, contact out",
             [](const std::string& name, const Params& p) -> std::unique_ptr<System> {
               PlantConfig c;
               c.urdf_path = p.GetString("urdf", "");
               c.initial_joint_positions = p.Has("initial_joint_positions") ? p.GetVector("initial_joint_positions", 6)
                                                                              : BraverNominalStance();
               for (const auto& l : Strings(p, "loads")) ApplyLoadSpec(l, &c);
               return std::make_unique<BraverPlant>(name, c, p.GetDouble("period", 0.002));
             });
  r.Register("DisturbanceSource", "external wrench at the torso CoM from --disturbance specs",
             [](const std::string& name, const Params& p) -> std::unique_ptr<System> {
               return std::make_unique<DisturbanceSource>(name, DisturbanceSpec::ParseAll(Strings(p, "disturbances")),
                                                          p.GetDouble("period", 0.002));
             });
}

}  // namespace braver
