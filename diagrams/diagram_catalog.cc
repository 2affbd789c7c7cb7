#include "diagrams/diagram_catalog.h"

#include "diagrams/filter_demo.h"
#include "diagrams/plant_diagram.h"
#include "diagrams/walk_loop.h"
#include "systems/estimators/low_lag_estimator.h"
#include "systems/estimators/proposed_estimator.h"

namespace braver {

const std::vector<CatalogEntry>& DiagramCatalog() {
  static const std::vector<CatalogEntry> catalog = {
      {"demo", "the filter demo: sine -> Gaussian noise -> low-pass (eq. 4) -> moving average (eq. 18) -> log",
       [] { return BuildFilterDemo().diagram; }},
      {"filter-demo", "same as demo", [] { return BuildFilterDemo().diagram; }},
      {"plant", "BRAVER with its sensors: plant -> IMU, joint encoders, telemetry -> log", [] { return BuildPlantDiagram().diagram; },
       [](PlantEngine e) {
         PlantDiagramOptions o;
         o.plant.engine = e;
         return BuildPlantDiagram(o).diagram;
       }},
      {"drop", "the drop scenario: plant on the vertical gantry, encoders -> joint PD stance hold -> plant, IMU, log",
       [] { return BuildPlantDiagram(DropPlantOptions({})).diagram; },
       [](PlantEngine e) {
         DropOptions o;
         o.engine = e;
         return BuildPlantDiagram(DropPlantOptions(o)).diagram;
       }},
      {"closed-loop", "the paper's Fig. 2: plant, gait scheduler, foot placement, swing, trunk planner, whole-body "
                      "planner, KinWBC, torque QP, joint feedback, disturbance, log",
       [] { return BuildWalkLoop(WalkOptions{}).diagram; },
       [](PlantEngine e) {
         WalkOptions o;
         o.plant.engine = e;
         return BuildWalkLoop(o).diagram;
       }},
      {"observers", "the closed loop with the paper's observers side by side (proposed, GM at 100, 10, 5, 1, 0.1 Hz), "
                    "the proposed one compensating (any other wiring: braver run walk ... --graph FILE)",
       [] {
         WalkOptions o;
         o.observers = {"proposed", "gm:100", "gm:10", "gm:5", "gm:1", "gm:0.1"};
         o.compensation = true;
         return BuildWalkLoop(o).diagram;
       }},
      {"estimator", "the proposed disturbance estimator alone (Fig. 1: eqs. 2-18)", [] { return BuildDisturbanceEstimator(); }},
      {"gm-observer", "the generalized-momentum baseline alone (10 Hz)", [] { return BuildBaselineEstimator(); }},
      {"lowlag-estimator", "the low-lag estimator alone (eqs. 2-17, then gait noise cancellers in place of eq. 18; issue 11)",
       [] { return BuildLowLagEstimator(); }},
      {"controller", "the walking controller alone (the nested diagram of closed-loop)",
       [] {
         const RobotModel model(UrdfModel::BraverUrdfPath());
         return BuildWalkingController(model, ControllerConfig{}, "dense");
       }},
  };
  return catalog;
}

const CatalogEntry* FindDiagram(const std::string& name) {
  for (const auto& e : DiagramCatalog())
    if (e.name == name) return &e;
  return nullptr;
}

std::string DiagramNames() {
  std::string s;
  for (const auto& e : DiagramCatalog()) s += (s.empty() ? "" : ", ") + e.name;
  return s;
}

}  // namespace braver
