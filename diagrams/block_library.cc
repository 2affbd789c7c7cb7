#include "diagrams/block_library.h"

#include "diagrams/state_attitude.h"
#include "diagrams/state_pv.h"
#include "diagrams/walk_telemetry.h"
#include "plants/register_plant_blocks.h"
#include "systems/controllers/register_controller_blocks.h"
#include "systems/estimators/register_estimator_blocks.h"
#include "systems/framework/register_framework_blocks.h"
#include "systems/primitives/register_primitive_blocks.h"
#include "systems/sensors/register_sensor_blocks.h"

namespace braver {

BlockRegistry MakeBlockLibrary() {
  BlockRegistry r;
  RegisterFrameworkBlocks(r);
  RegisterPrimitiveBlocks(r);
  RegisterPlantBlocks(r);
  RegisterControllerBlocks(r);
  r.Register("WalkTelemetry", "flattens the walking loop's struct ports into log vectors",
             [](const std::string& name, const Params& p) -> std::unique_ptr<System> {
               return std::make_unique<WalkTelemetry>(name, p.GetDouble("period", 0.002));
             });
  r.Register("StatePv", "the torso position and velocity of a RobotState (m, m/s, world), for the log",
             [](const std::string& name, const Params& p) -> std::unique_ptr<System> {
               return std::make_unique<StatePv>(name, p.GetDouble("period", 0.002));
             });
  r.Register("StateAttitude", "roll, pitch, yaw (rad) and angular velocity (rad/s, world) of a RobotState, for the log",
             [](const std::string& name, const Params& p) -> std::unique_ptr<System> {
               return std::make_unique<StateAttitude>(name, p.GetDouble("period", 0.002));
             });
  RegisterSensorBlocks(r);
  RegisterEstimatorBlocks(r);
  RegisterObserverBlocks(r, Observers());
  return r;
}

}  // namespace braver
