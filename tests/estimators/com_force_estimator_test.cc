// ComForceEstimator (eqs. 8, 10): a known wrench on the free-floating plant in flight with
// exact IMU readings made from the plant's TorsoMotion, legs held and legs swinging, with and
// without the leg-motion correction; NaN readings; ports.
#include "systems/estimators/com_force_estimator.h"

#include <gtest/gtest.h>

#include "tests/estimators/flight_rig.h"

namespace braver {
namespace {

using namespace test;

TEST(ComForceEstimatorTest, RecoversAKnownForceInFlight) {
  FlightRig r = MakeFlightRig(PaperWrench);
  const WrenchErrors e = RunFlight(r, false, 0.05, 1.5);
  Report("flight, legs held: RMS of the true force (N)", Rms(e.truth));
  Report("flight, legs held: RMSE of f_ext, corrected (N)", Rms(e.corrected));
  Report("flight, legs held: RMSE of f_ext, c_ddot = IMU (paper) (N)", Rms(e.literal));
  EXPECT_LT(Rms(e.corrected), 0.1);
  EXPECT_LT(Rms(e.corrected), 0.2 * Rms(e.literal));
}

TEST(ComForceEstimatorTest, LegMotionCorrectionRemovesTheSwingingLegs) {
  V6 amp;
  amp << 0.1, 0.5, 0.5, -0.1, -0.5, 0.5;  // both legs swinging at 2.5 Hz (the stepping frequency)
  FlightRig r = MakeFlightRig([](double) {
    V6 w = V6::Zero();
    w.head<3>() = V3(0.0, 10.0, 0.0);
    return w;
  }, amp, 2.5);
  const WrenchErrors e = RunFlight(r, false, 0.1, 1.3);
  Report("flight, legs swinging at 2.5 Hz: RMSE of f_ext, corrected (N)", Rms(e.corrected));
  Report("flight, legs swinging at 2.5 Hz: RMSE of f_ext, c_ddot = IMU (paper) (N)", Rms(e.literal));
  EXPECT_LT(Rms(e.corrected), 0.5);
  EXPECT_LT(Rms(e.corrected), 0.05 * Rms(e.literal));
}

TEST(ComForceEstimatorTest, NonFiniteReadingsHoldTheOutputAndRaiseTheFlag) {
  RobotModel model(UrdfModel::FromFile(UrdfModel::BraverUrdfPath()));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  DiagramBuilder b("open");
  auto& state = b.Add<FunctionSource<RobotState>>("state", [](double) {
    RobotState x;
    x.q.head<3>() = V3(0, 0, 0.4);
    x.q.tail<6>() = NominalStance();
    return x;
  });
  auto& mb = b.Add<ModelBlock>("model", model);
  auto& imu = b.Add<FunctionSource<ImuReading>>("imu", [nan](double t) {
    ImuReading s;  // at rest, level: f = (0, 0, g), plus a 1 m/s^2 push along x
    s.specific_force = V3(1.0, 0.0, kG);
    if (t > 0.1 - 1e-9 && t < 0.105) s.specific_force.y() = nan;
    return s;
  });
  auto& forces = b.Add<FunctionSource<V6>>("forces", [&model](double) {
    V6 f = V6::Zero();
    f[2] = f[5] = 0.5 * model.total_mass() * kG;
    return f;
  });
  auto& zero = b.Add<FunctionSource<V3>>("zero", [](double) { return V3::Zero(); });
  auto& est = b.Add<ComForceEstimator>("force");
  b.Connect(state.y(), mb.state());
  b.Connect(mb.model(), est.model());
  b.Connect(imu.y(), est.imu());
  b.Connect(forces.y(), est.forces());
  b.Connect(zero.y(), est.omega());
  b.Connect(zero.y(), est.omega_dot());
  auto d = b.Build();
  Simulator sim(*d);
  sim.Initialize();
  const V3 expected(model.total_mass(), 0.0, 0.0);  // M a
  for (long k = 1; k <= 100; ++k) {
    sim.AdvanceTo(k * kDt);
    const V3 f = sim.context().Get(est.f_ext());
    ASSERT_TRUE(f.allFinite());
    EXPECT_LT((f - expected).norm(), 1e-9) << "k = " << k;  // held at the right value in the gap
    const double t = k * kDt;
    // Invalid in the gap and at the first sample after it (the CoM-offset difference restarts).
    EXPECT_EQ(sim.context().Get(est.health()).valid, !(t > 0.1 - 1e-9 && t < 0.107)) << "k = " << k;
  }
  EXPECT_EQ(sim.context().Get(est.health()).bad_samples, 3);
}

TEST(ComForceEstimatorTest, PortsFollowTheCorrectionSwitch) {
  ComForceEstimator corrected("a");
  EXPECT_EQ(corrected.num_inputs(), 5);
  ComForceEstimatorConfig c;
  c.leg_motion_correction = false;
  ComForceEstimator literal("b", c);
  EXPECT_EQ(literal.num_inputs(), 3);
  EXPECT_THROW(literal.omega(), std::logic_error);
  c.cutoff_hz = 0.0;
  EXPECT_THROW(ComForceEstimator("c", c), InputError);
}

}  // namespace
}  // namespace braver
