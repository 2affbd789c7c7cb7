// MomentumObserver (the GM baseline): first-order response to a step wrench on the
// free-floating plant in flight (63 % at t = 1 / K), the exact discrete pole at high cut-offs,
// the literal gain's stability limit, NaN inputs.
#include "systems/estimators/momentum_observer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "plants/braver_plant.h"
#include "systems/estimators/interaction_force_estimator.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/estimators/estimator_test_util.h"

namespace braver {
namespace {

using namespace test;

constexpr double kStep = 0.1;  // s, the wrench steps on at this time

struct FlightLoop {
  std::unique_ptr<Diagram> diagram;
  const BraverPlant* plant = nullptr;
  const MomentumObserver* gm = nullptr;
  std::unique_ptr<RobotModel> model;
};

// Plant in flight (contact off, 5 m up, gravity on), joints held by a PD, a wrench stepping on
// at kStep at the torso CoM; the ground reaction estimates (zero in flight) feed the observer.
FlightLoop MakeFlight(const V6& wrench, const MomentumObserverConfig& config) {
  FlightLoop l;
  PlantConfig pc;
  pc.contact.enabled = false;
  pc.initial_torso_height = 5.0;
  pc.initial_joint_positions = NominalStance();
  DiagramBuilder b("flight");
  b.SetBaseStep(0.5e-3);
  auto& plant = b.Add<BraverPlant>("plant", pc, kDt);
  l.model = std::make_unique<RobotModel>(plant.model());
  auto& model = b.Add<ModelBlock>("model", *l.model);
  auto& pd = b.Add<JointPd>("pd", NominalStance(), 100.0, 0.5);
  auto& w = b.Add<FunctionSource<V6>>("wrench", [wrench](double t) { return t >= kStep - 1e-9 ? wrench : V6::Zero(); });
  auto& gait = b.Add<FunctionSource<GaitState>>("gait", [](double) { return Flying(); });
  auto& grf = b.Add<InteractionForceEstimator>("grf");
  auto& gm = b.Add<MomentumObserver>("gm", config);
  b.Connect(plant.state(), model.state());
  b.Connect(plant.state(), pd.state());
  b.Connect(pd.tau(), plant.tau());
  b.Connect(w.y(), plant.wrench());
  b.Connect(pd.tau(), grf.tau());
  b.Connect(model.model(), grf.model());
  b.Connect(gait.y(), grf.gait());
  b.Connect(model.model(), gm.model());
  b.Connect(grf.forces(), gm.forces());
  l.plant = &plant;
  l.gm = &gm;
  l.diagram = b.Build();
  return l;
}

// The fraction of the final value reached at each sample after the step, per component `axis`
// of the linear (angular = false) or angular estimate, relative to `final`.
struct StepResponse {
  std::vector<double> t, fraction;
  double TimeTo(double level) const {  // linear interpolation between samples
    for (size_t i = 1; i < t.size(); ++i)
      if (fraction[i] >= level) return t[i - 1] + (level - fraction[i - 1]) / (fraction[i] - fraction[i - 1]) * (t[i] - t[i - 1]);
    return -1.0;
  }
};

StepResponse Record(FlightLoop& l, const V3& final, bool angular, double t_end, double* max_dev = nullptr) {
  Simulator sim(*l.diagram);
  sim.Initialize();
  StepResponse r;
  double dev = 0.0;
  const long n = std::lround(t_end / kDt);
  for (long k = 1; k <= n; ++k) {
    sim.AdvanceTo(k * kDt);
    const V3 est = angular ? sim.context().Get(l.gm->tau_ext()) : sim.context().Get(l.gm->f_ext());
    if (k * kDt < kStep - 1e-9) {
      dev = std::max(dev, est.norm());  // before the step: nothing to see
      continue;
    }
    // Projection on the final direction, and the largest deviation off it.
    const double along = est.dot(final) / final.squaredNorm();
    r.t.push_back(k * kDt - kStep);
    r.fraction.push_back(along);
    dev = std::max(dev, (est - along * final).norm());
  }
  if (max_dev) *max_dev = dev;
  return r;
}

TEST(MomentumObserverTest, StepForceGivesAFirstOrderResponseWithTheSetCutoff) {
  MomentumObserverConfig c;
  c.cutoff_hz = 5.0;  // K = 31.4 1/s, 1 / K = 31.8 ms
  V6 w = V6::Zero();
  w.head<3>() = V3(3.0, -2.0, 5.0);
  FlightLoop l = MakeFlight(w, c);
  double dev = 0.0;
  const StepResponse r = Record(l, w.head<3>(), false, kStep + 0.3, &dev);
  const double k = 2.0 * M_PI * c.cutoff_hz;
  const double t63 = r.TimeTo(1.0 - std::exp(-1.0));
  Report("step force, f_c 5 Hz: time to 63 % (ms)", 1e3 * t63);
  Report("step force, f_c 5 Hz: 1 / K (ms)", 1e3 / k);
  EXPECT_NEAR(t63, 1.0 / k, 0.02 / k);
  // First order: each sample on 1 - exp(-K t).
  double worst = 0.0;
  for (size_t i = 0; i < r.t.size(); ++i) worst = std::max(worst, std::abs(r.fraction[i] - (1.0 - std::exp(-k * r.t[i]))));
  Report("step force: largest deviation from 1 - exp(-K t) (fraction)", worst);
  EXPECT_LT(worst, 1e-3);
  EXPECT_NEAR(r.fraction.back(), 1.0, 1e-3);
  EXPECT_LT(dev, 1e-3 * w.head<3>().norm());  // no cross-talk off the force's direction
}

TEST(MomentumObserverTest, StepTorqueGivesAFirstOrderResponseWithTheSetCutoff) {
  MomentumObserverConfig c;
  c.cutoff_hz = 10.0;
  c.angular_cutoff_hz = 5.0;
  V6 w = V6::Zero();
  w.tail<3>() = V3(0.4, -0.3, 0.2);  // a pure torque is the same about every point
  FlightLoop l = MakeFlight(w, c);
  const StepResponse r = Record(l, w.tail<3>(), true, kStep + 0.3);
  const double k = 2.0 * M_PI * 5.0;
  const double t63 = r.TimeTo(1.0 - std::exp(-1.0));
  Report("step torque, f_c 5 Hz: time to 63 % (ms)", 1e3 * t63);
  EXPECT_NEAR(t63, 1.0 / k, 0.02 / k);
  EXPECT_NEAR(r.fraction.back(), 1.0, 2e-3);
}

TEST(MomentumObserverTest, ExactDiscretePoleIsStableAtTheSampleRate) {
  MomentumObserverConfig c;
  c.cutoff_hz = 200.0;  // K dt = 2.5: the literal gain would diverge
  V6 w = V6::Zero();
  w.head<3>() = V3(0.0, 10.0, 0.0);
  FlightLoop l = MakeFlight(w, c);
  const StepResponse r = Record(l, w.head<3>(), false, kStep + 0.05);
  const double gamma = std::exp(-2.0 * M_PI * 200.0 * kDt);
  // Sample i after the step: 1 - gamma^i (0.92 at the first, 0.993 at the second), no overshoot.
  for (size_t i = 0; i < r.fraction.size(); ++i) EXPECT_NEAR(r.fraction[i], 1.0 - std::pow(gamma, i), 1e-4);
  c.exact_discrete_pole = false;
  EXPECT_THROW(MomentumObserver("literal", c), InputError);
  c.cutoff_hz = 50.0;  // K dt = 0.63: the literal gain is fine
  EXPECT_NO_THROW(MomentumObserver("literal", c));
  EXPECT_DOUBLE_EQ(MomentumObserver("literal", c).linear_gain(), 2.0 * M_PI * 50.0);
}

TEST(MomentumObserverTest, NonFiniteInputsHoldTheOutputAndRaiseTheFlag) {
  MomentumObserverConfig c;
  c.cutoff_hz = 5.0;
  RobotModel model(UrdfModel::FromFile(UrdfModel::BraverUrdfPath()));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // A robot standing still on both feet with a known extra push: the force estimates carry
  // m g up, the momentum stays 0, so the observer sees f_ext = -sum F - m g.
  const double mg = model.total_mass() * kG;
  DiagramBuilder b("open");
  auto& state = b.Add<FunctionSource<RobotState>>("state", [nan](double t) {
    RobotState x;
    x.q.head<3>() = V3(0, 0, 0.4);
    x.q.tail<6>() = NominalStance();
    if (t > 0.2 - 1e-9 && t < 0.21) x.v[4] = nan;
    return x;
  });
  auto& mb = b.Add<ModelBlock>("model", model);
  auto& forces = b.Add<FunctionSource<V6>>("forces", [mg](double) {
    V6 f;
    f << 0, 0, 0.5 * mg - 4.0, 0, 0, 0.5 * mg - 4.0;
    return f;
  });
  auto& gm = b.Add<MomentumObserver>("gm", c);
  b.Connect(state.y(), mb.state());
  b.Connect(mb.model(), gm.model());
  b.Connect(forces.y(), gm.forces());
  auto d = b.Build();
  Simulator sim(*d);
  sim.Initialize();
  V3 last = V3::Zero();
  for (long k = 1; k <= 300; ++k) {
    sim.AdvanceTo(k * kDt);
    const V3 f = sim.context().Get(gm.f_ext());
    ASSERT_TRUE(f.allFinite() && sim.context().Get(gm.tau_ext()).allFinite());
    const double t = k * kDt;
    if (t > 0.2 - 1e-9 && t < 0.21) {
      EXPECT_EQ(f, last);
      EXPECT_FALSE(sim.context().Get(gm.health()).valid);
    }
    last = f;
  }
  EXPECT_EQ(sim.context().Get(gm.health()).bad_samples, 5);
  EXPECT_NEAR(last.z(), 8.0, 0.01);  // converged to the missing 8 N, through the gap
}

}  // namespace
}  // namespace braver
