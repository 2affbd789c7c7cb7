// ComTorqueEstimator (eqs. 9, 17): a known torque on the free-floating plant in flight with
// exact IMU readings (the Kalman filter's omega and omega_dot), legs held and swinging, with and
// without the leg-motion correction; a static case with known foot forces; NaN inputs.
#include "systems/estimators/com_torque_estimator.h"

#include <gtest/gtest.h>

#include "tests/estimators/flight_rig.h"

namespace braver {
namespace {

using namespace test;

TEST(ComTorqueEstimatorTest, RecoversAKnownTorqueInFlight) {
  FlightRig r = MakeFlightRig(PaperWrench);
  const WrenchErrors e = RunFlight(r, true, 0.05, 1.5);
  Report("flight, legs held: RMS of the true torque (N m)", Rms(e.truth));
  Report("flight, legs held: RMSE of tau_ext, corrected (N m)", Rms(e.corrected));
  Report("flight, legs held: RMSE of tau_ext, rigid-body d/dt(I omega) (paper) (N m)", Rms(e.literal));
  EXPECT_LT(Rms(e.corrected), 0.05 * Rms(e.truth));
}

TEST(ComTorqueEstimatorTest, LegMotionCorrectionRemovesTheSwingingLegs) {
  V6 amp;
  amp << 0.1, 0.5, 0.5, -0.1, -0.5, 0.5;  // both legs swinging at 2.5 Hz
  FlightRig r = MakeFlightRig([](double) {
    V6 w = V6::Zero();
    w.tail<3>() = V3(1.0, 0.0, 0.0);
    return w;
  }, amp, 2.5);
  const WrenchErrors e = RunFlight(r, true, 0.1, 1.3);
  Report("flight, legs swinging at 2.5 Hz: RMSE of tau_ext, corrected (N m)", Rms(e.corrected));
  Report("flight, legs swinging at 2.5 Hz: RMSE of tau_ext, rigid body (paper) (N m)", Rms(e.literal));
  EXPECT_LT(Rms(e.corrected), 0.1);
  EXPECT_LT(Rms(e.corrected), 0.1 * Rms(e.literal));
}

// The robot at rest: tau_ext = -sum (p_i - c) x F_i exactly (contact point at the sphere bottom).
struct StaticRig {
  std::unique_ptr<Diagram> diagram;
  const ComTorqueEstimator* est = nullptr;
  RobotModel model{UrdfModel::FromFile(UrdfModel::BraverUrdfPath())};
};

std::unique_ptr<StaticRig> MakeStatic(std::function<V3(double)> omega) {
  auto r = std::make_unique<StaticRig>();
  DiagramBuilder b("static");
  auto& state = b.Add<FunctionSource<RobotState>>("state", [](double) {
    RobotState x;
    x.q.head<3>() = V3(0, 0, 0.4);
    x.q.tail<6>() = NominalStance();
    return x;
  });
  auto& mb = b.Add<ModelBlock>("model", r->model);
  auto& forces = b.Add<FunctionSource<V6>>("forces", [](double) {
    V6 f;
    f << 2.0, -1.0, 40.0, -3.0, 1.0, 44.0;
    return f;
  });
  auto& w = b.Add<FunctionSource<V3>>("omega", std::move(omega));
  auto& zero = b.Add<FunctionSource<V3>>("zero", [](double) { return V3::Zero(); });
  auto& est = b.Add<ComTorqueEstimator>("torque");
  b.Connect(state.y(), mb.state());
  b.Connect(mb.model(), est.model());
  b.Connect(forces.y(), est.forces());
  b.Connect(w.y(), est.omega());
  b.Connect(zero.y(), est.omega_dot());
  r->est = &est;
  r->diagram = b.Build();
  return r;
}

TEST(ComTorqueEstimatorTest, StaticRobotWithKnownFootForces) {
  auto r = MakeStatic([](double) { return V3::Zero(); });
  RobotModel m(r->model.urdf());
  RobotState x;
  x.q.head<3>() = V3(0, 0, 0.4);
  x.q.tail<6>() = NominalStance();
  m.Update(x.q, x.v);
  V6 f;
  f << 2.0, -1.0, 40.0, -3.0, 1.0, 44.0;
  V3 expected = V3::Zero();
  for (int i = 0; i < 2; ++i) {
    const V3 p = m.foot_position(i) - V3(0, 0, m.urdf().feet()[i].radius);
    expected -= (p - m.com_position()).cross(f.segment<3>(3 * i));
  }
  Simulator sim(*r->diagram);
  sim.AdvanceTo(0.02);
  EXPECT_LT((sim.context().Get(r->est->tau_ext()) - expected).norm(), 1e-12);
  EXPECT_TRUE(sim.context().Get(r->est->health()).valid);
}

TEST(ComTorqueEstimatorTest, NonFiniteInputsHoldTheOutputAndRaiseTheFlag) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto r = MakeStatic([nan](double t) { return t > 0.1 - 1e-9 && t < 0.103 ? V3(nan, 0, 0) : V3::Zero(); });
  Simulator sim(*r->diagram);
  sim.Initialize();
  sim.AdvanceTo(0.05);
  const V3 before = sim.context().Get(r->est->tau_ext());
  for (long k = 26; k <= 100; ++k) {
    sim.AdvanceTo(k * kDt);
    const V3 t = sim.context().Get(r->est->tau_ext());
    ASSERT_TRUE(t.allFinite());
    EXPECT_LT((t - before).norm(), 1e-12);
  }
  EXPECT_EQ(sim.context().Get(r->est->health()).bad_samples, 2);
  EXPECT_TRUE(sim.context().Get(r->est->health()).valid);
}

}  // namespace
}  // namespace braver
