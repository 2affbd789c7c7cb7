#pragma once
// A rig for the estimator diagrams (proposed_estimator.h, low_lag_estimator.h): the plant in
// flight (contact off, 5 m up), joints held in the nominal stance by a PD, a known wrench w(t)
// at the torso CoM, exact IMU readings, the gait saying both legs swing, and the estimator
// diagram(s) given, each fed the same model, torques, gait and IMU.
#include <functional>
#include <memory>
#include <vector>

#include "plants/braver_plant.h"
#include "systems/framework/diagram_builder.h"
#include "tests/estimators/estimator_test_util.h"

namespace braver::test {

struct Rig {
  std::unique_ptr<Diagram> diagram;
  std::unique_ptr<RobotModel> model;
  const BraverPlant* plant = nullptr;
  const Diagram* est = nullptr;               // the first estimator
  std::vector<const Diagram*> estimators;     // all, in the order given
};

// imu_input: false for diagrams without an imu input (the GM baseline).
inline Rig MakeRig(std::vector<std::unique_ptr<Diagram>> estimators, std::function<V6(double)> wrench, bool imu_input = true) {
  Rig r;
  PlantConfig pc;
  pc.contact.enabled = false;
  pc.initial_torso_height = 5.0;
  pc.initial_joint_positions = NominalStance();
  DiagramBuilder b("flight");
  b.SetBaseStep(0.5e-3);
  auto& plant = b.Add<BraverPlant>("plant", pc, kDt);
  r.model = std::make_unique<RobotModel>(plant.model());
  auto& model = b.Add<ModelBlock>("model", *r.model);
  auto& pd = b.Add<JointPd>("pd", NominalStance(), 100.0, 0.5);
  auto& w = b.Add<FunctionSource<V6>>("wrench", std::move(wrench));
  auto& imu = b.Add<ExactImu>("imu");
  auto& gait = b.Add<FunctionSource<GaitState>>("gait", [](double) { return Flying(); });
  b.Connect(plant.state(), model.state());
  b.Connect(plant.state(), pd.state());
  b.Connect(pd.tau(), plant.tau());
  b.Connect(w.y(), plant.wrench());
  b.Connect(plant.torso(), imu.torso());
  for (auto& estimator : estimators) {
    auto& est = b.Add(std::move(estimator));
    b.Connect(model.model(), est.GetInput<ModelView>("model"));
    b.Connect(pd.tau(), est.GetInput<V6>("tau"));
    b.Connect(gait.y(), est.GetInput<GaitState>("gait"));
    if (imu_input) b.Connect(imu.imu(), est.GetInput<ImuReading>("imu"));
    r.estimators.push_back(&est);
  }
  r.plant = &plant;
  r.est = r.estimators.front();
  r.diagram = b.Build();
  return r;
}

inline Rig MakeRig(std::unique_ptr<Diagram> estimator, std::function<V6(double)> wrench, bool imu_input = true) {
  std::vector<std::unique_ptr<Diagram>> one;
  one.push_back(std::move(estimator));
  return MakeRig(std::move(one), std::move(wrench), imu_input);
}

}  // namespace braver::test
