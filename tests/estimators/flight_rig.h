#pragma once
// A test rig for the CoM wrench estimators: the free-floating plant in flight (gravity on,
// contact off, 5 m up), joints under a PD (held or swinging), a known wrench at the torso CoM,
// exact IMU readings from the plant's TorsoMotion, the Kalman filter on them, and the CoM force
// and torque estimators both with and without the leg-motion correction, fed by the interaction
// force estimator (zero forces in flight: the gait says both legs swing).
#include <functional>
#include <memory>

#include "plants/braver_plant.h"
#include "systems/estimators/angular_acceleration_kf.h"
#include "systems/estimators/com_force_estimator.h"
#include "systems/estimators/com_torque_estimator.h"
#include "systems/estimators/interaction_force_estimator.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/estimators/estimator_test_util.h"

namespace braver::test {

struct FlightRig {
  std::unique_ptr<Diagram> diagram;
  std::unique_ptr<RobotModel> model;
  const BraverPlant* plant = nullptr;
  const AngularAccelerationKf* kf = nullptr;
  const ComForceEstimator* force = nullptr;          // leg_motion_correction on
  const ComForceEstimator* force_literal = nullptr;  // the paper's c_ddot = IMU acceleration
  const ComTorqueEstimator* torque = nullptr;
  const ComTorqueEstimator* torque_literal = nullptr;
};

inline AngularAccelerationKfConfig ExactImuKf() {
  AngularAccelerationKfConfig c;
  c.gyro_noise = 1e-4;  // exact readings: trust them
  c.attitude_noise = 1e-5;
  c.max_angular_jerk = 1000.0;
  return c;
}

inline FlightRig MakeFlightRig(std::function<V6(double)> wrench, const V6& leg_amplitude = V6::Zero(),
                               double leg_frequency_hz = 0.0,
                               const AngularAccelerationKfConfig& kf_config = ExactImuKf()) {
  FlightRig r;
  PlantConfig pc;
  pc.contact.enabled = false;
  pc.initial_torso_height = 5.0;
  pc.initial_joint_positions = NominalStance();
  DiagramBuilder b("flight");
  b.SetBaseStep(0.5e-3);
  auto& plant = b.Add<BraverPlant>("plant", pc, kDt);
  r.model = std::make_unique<RobotModel>(plant.model());
  auto& model = b.Add<ModelBlock>("model", *r.model);
  auto& pd = b.Add<JointPd>("pd", NominalStance(), 100.0, 0.5, leg_amplitude, leg_frequency_hz);
  auto& w = b.Add<FunctionSource<V6>>("wrench", std::move(wrench));
  auto& imu = b.Add<ExactImu>("imu");
  auto& gait = b.Add<FunctionSource<GaitState>>("gait", [](double) { return Flying(); });
  auto& grf = b.Add<InteractionForceEstimator>("grf");
  auto& kf = b.Add<AngularAccelerationKf>("kf", kf_config);
  ComForceEstimatorConfig fc;
  auto& force = b.Add<ComForceEstimator>("force", fc);
  fc.leg_motion_correction = false;
  auto& force_literal = b.Add<ComForceEstimator>("force_literal", fc);
  ComTorqueEstimatorConfig tc;
  auto& torque = b.Add<ComTorqueEstimator>("torque", tc);
  tc.leg_motion_correction = false;
  auto& torque_literal = b.Add<ComTorqueEstimator>("torque_literal", tc);

  b.Connect(plant.state(), model.state());
  b.Connect(plant.state(), pd.state());
  b.Connect(pd.tau(), plant.tau());
  b.Connect(w.y(), plant.wrench());
  b.Connect(plant.torso(), imu.torso());
  b.Connect(pd.tau(), grf.tau());
  b.Connect(model.model(), grf.model());
  b.Connect(gait.y(), grf.gait());
  b.Connect(imu.imu(), kf.imu());
  for (const ComForceEstimator* f : {&force, &force_literal}) {
    b.Connect(imu.imu(), f->imu());
    b.Connect(grf.forces(), f->forces());
    b.Connect(model.model(), f->model());
  }
  b.Connect(kf.omega(), force.omega());
  b.Connect(kf.omega_dot(), force.omega_dot());
  for (const ComTorqueEstimator* t : {&torque, &torque_literal}) {
    b.Connect(model.model(), t->model());
    b.Connect(grf.forces(), t->forces());
    b.Connect(kf.omega(), t->omega());
    b.Connect(kf.omega_dot(), t->omega_dot());
  }
  r.plant = &plant;
  r.kf = &kf;
  r.force = &force;
  r.force_literal = &force_literal;
  r.torque = &torque;
  r.torque_literal = &torque_literal;
  r.diagram = b.Build();
  return r;
}

// Errors of both variants of one estimator against the plant's true external wrench.
struct WrenchErrors {
  std::vector<V3> corrected, literal, truth;
};

// Runs the rig to t_end; after t_from collects the force (torque = false) or torque errors.
inline WrenchErrors RunFlight(FlightRig& r, bool torque, double t_from, double t_end) {
  Simulator sim(*r.diagram);
  sim.Initialize();
  WrenchErrors e;
  const long n = std::lround(t_end / kDt);
  for (long k = 1; k <= n; ++k) {
    sim.AdvanceTo(k * kDt);
    if (k * kDt < t_from) continue;
    const V6 w = sim.context().Get(r.plant->external_wrench());
    const V3 truth = torque ? V3(w.tail<3>()) : V3(w.head<3>());
    const V3 a = torque ? sim.context().Get(r.torque->tau_ext()) : sim.context().Get(r.force->f_ext());
    const V3 b = torque ? sim.context().Get(r.torque_literal->tau_ext()) : sim.context().Get(r.force_literal->f_ext());
    EXPECT_TRUE(a.allFinite() && b.allFinite());
    e.corrected.push_back(a - truth);
    e.literal.push_back(b - truth);
    e.truth.push_back(truth);
  }
  return e;
}

// The paper's two case studies (Sec. IV-A) at once, plus constant parts: a 10 N sine force
// along y and a 2.5 N m sine torque about x (roll), both of period 2 s.
inline V6 PaperWrench(double t) {
  V6 w;
  w << 3.0, 10.0 * std::sin(M_PI * t), 5.0, 2.5 * std::sin(M_PI * t), -0.3, 0.2;
  return w;
}

}  // namespace braver::test
