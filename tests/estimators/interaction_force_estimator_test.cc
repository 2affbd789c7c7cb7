// InteractionForceEstimator (eqs. 2-7): a static case with a known answer (the sign check), the
// true contact forces of the Simbody plant standing and bobbing on the vertical gantry, zero
// force in flight with swinging legs (the C' v term), swing legs, a singular leg, NaN inputs.
#include "systems/estimators/interaction_force_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>

#include "plants/braver_plant.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/estimators/estimator_test_util.h"

namespace braver {
namespace {

using namespace test;

RobotModel& Model() {
  static RobotModel model(UrdfModel::FromFile(UrdfModel::BraverUrdfPath()));
  return model;
}

RobotState StateAt(const V6& joints, double height = 0.4) {
  RobotState x;
  x.q.head<3>() = V3(0.0, 0.0, height);
  x.q.tail<6>() = joints;
  return x;
}

// Joint torques that hold the robot still at `x` (v = 0) with ground forces `f` on the feet:
// S_theta (g - J' F) (eq. 2 with q_ddot = 0).
V6 HoldingTorques(const RobotState& x, const V6& f) {
  RobotModel m(Model().urdf());
  m.Update(x.q, x.v);
  Eigen::VectorXd gen = m.bias_forces();
  for (int i = 0; i < 2; ++i) gen -= m.foot_jacobian(i).transpose() * f.segment<3>(3 * i);
  return gen.tail<6>();
}

// A diagram: state source -> model -> estimator, tau and gait from sources.
struct OpenLoop {
  std::unique_ptr<Diagram> diagram;
  const InteractionForceEstimator* est = nullptr;
};

// The known answers below hold the force at the sphere centre (HoldingTorques uses its
// Jacobian), so these open-loop cases use the centre Jacobian unless told otherwise.
InteractionForceEstimatorConfig AtCentre() {
  InteractionForceEstimatorConfig c;
  c.at_contact_point = false;
  return c;
}

OpenLoop MakeOpenLoop(std::function<RobotState(double)> state, std::function<V6(double)> tau,
                      std::function<GaitState(double)> gait, const InteractionForceEstimatorConfig& config = AtCentre()) {
  DiagramBuilder b("open_loop");
  auto& src = b.Add<FunctionSource<RobotState>>("state", std::move(state));
  auto& model = b.Add<ModelBlock>("model", Model());
  auto& tau_src = b.Add<FunctionSource<V6>>("tau", std::move(tau));
  auto& gait_src = b.Add<FunctionSource<GaitState>>("gait", std::move(gait));
  auto& est = b.Add<InteractionForceEstimator>("grf", config);
  b.Connect(src.y(), model.state());
  b.Connect(model.model(), est.model());
  b.Connect(tau_src.y(), est.tau());
  b.Connect(gait_src.y(), est.gait());
  OpenLoop o;
  o.est = &est;
  o.diagram = b.Build();
  return o;
}

TEST(InteractionForceEstimatorTest, StaticLegPressingWithAKnownForce) {
  const RobotState x = StateAt(NominalStance());
  V6 f;
  f << 3.0, -2.0, 40.0, -1.0, 2.5, 45.0;  // ground on each foot, world
  const V6 tau = HoldingTorques(x, f);
  OpenLoop o = MakeOpenLoop([x](double) { return x; }, [tau](double) { return tau; },
                            [](double) { return Standing(); });
  Simulator sim(*o.diagram);
  sim.Initialize();
  const EstimatorHealth h0 = sim.context().Get(o.est->health());
  EXPECT_FALSE(h0.valid);  // the first sample has nothing to difference
  sim.AdvanceTo(10 * kDt);
  const V6 est = sim.context().Get(o.est->forces());
  Report("static known force: max error (N)", (est - f).cwiseAbs().maxCoeff());
  EXPECT_LT((est - f).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_TRUE(sim.context().Get(o.est->health()).valid);
  // At the nominal stance the legs are far from singular.
  const double cond = [] {
    RobotModel m(Model().urdf());
    const RobotState s = StateAt(NominalStance());
    m.Update(s.q, s.v);
    const Eigen::Matrix3d a = m.foot_jacobian(0).block<3, 3>(0, 6);
    const Eigen::Vector3d l = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(a.transpose() * a).eigenvalues();
    return std::sqrt(l[2] / l[0]);
  }();
  Report("cond(S_leg J') at the nominal stance", cond);
  EXPECT_LT(cond, 10.0);
}

// A vertical force has no moment about the sphere centre at the contact point below it: both
// Jacobians give the same answer; a tangential one differs by about radius / leg length.
TEST(InteractionForceEstimatorTest, ContactPointJacobianDiffersOnlyForTangentialForces) {
  const RobotState x = StateAt(NominalStance());
  for (const bool tangential : {false, true}) {
    V6 f;
    f << 0.0, 0.0, 40.0, 0.0, 0.0, 45.0;
    if (tangential) f[1] = f[4] = 10.0;
    const V6 tau = HoldingTorques(x, f);  // the force at the sphere centre
    InteractionForceEstimatorConfig c;    // at_contact_point = true
    OpenLoop o = MakeOpenLoop([x](double) { return x; }, [tau](double) { return tau; },
                              [](double) { return Standing(); }, c);
    Simulator sim(*o.diagram);
    sim.AdvanceTo(10 * kDt);
    const V6 est = sim.context().Get(o.est->forces());
    if (!tangential) {
      EXPECT_LT((est - f).norm(), 1e-9);
    } else {
      const double rel = std::abs(est[1] - f[1]) / f[1];
      Report("10 N lateral force held at the centre, read at the contact point: relative difference", rel);
      EXPECT_GT(rel, 0.02);
      EXPECT_LT(rel, 0.1);
    }
  }
}

// Planned swing legs: zero force (kPlanned), unless loaded above the threshold
// (kPlannedOrLoaded, default), or always estimated (kAllLegs).
TEST(InteractionForceEstimatorTest, ContactPoliciesForPlannedSwingLegs) {
  const RobotState x = StateAt(NominalStance());
  GaitState g = Standing();
  g.stance[1] = false;  // the right leg is planned to swing
  struct Case {
    ContactPolicy policy;
    double right_fz;   // N, what the right foot really carries
    double expected;   // N, the estimate of it
  };
  for (const Case& k : {Case{ContactPolicy::kPlanned, 40.0, 0.0}, Case{ContactPolicy::kPlannedOrLoaded, 40.0, 40.0},
                        Case{ContactPolicy::kPlannedOrLoaded, 10.0, 0.0}, Case{ContactPolicy::kAllLegs, 10.0, 10.0}}) {
    V6 f;
    f << 0.0, 0.0, 50.0, 0.0, 0.0, k.right_fz;
    const V6 tau = HoldingTorques(x, f);
    InteractionForceEstimatorConfig c = AtCentre();
    c.contact = k.policy;
    OpenLoop o = MakeOpenLoop([x](double) { return x; }, [tau](double) { return tau; }, [g](double) { return g; }, c);
    Simulator sim(*o.diagram);
    sim.AdvanceTo(5 * kDt);
    const V6 est = sim.context().Get(o.est->forces());
    EXPECT_LT((est.head<3>() - f.head<3>()).norm(), 1e-9);
    EXPECT_NEAR(est[5], k.expected, 1e-9) << static_cast<int>(k.policy) << " " << k.right_fz;
    EXPECT_EQ(sim.context().Get(o.est->contact())[1], k.expected > 0 ? 1.0 : 0.0);
    if (k.expected == 0.0) {
      EXPECT_EQ(est.tail<3>(), V3::Zero());
    }
  }
}

// The plant standing on the vertical gantry under a joint PD, pressing on the ground; then
// bobbing (sinusoidal hip and knee targets) so that M, C' v and the leg accelerations matter.
struct PlantLoop {
  std::unique_ptr<Diagram> diagram;
  const BraverPlant* plant = nullptr;
  const InteractionForceEstimator* est = nullptr;
  std::unique_ptr<RobotModel> model;
};

PlantLoop MakePlantLoop(const PlantConfig& pc, const V6& amplitude, double frequency_hz, GaitState gait,
                        const InteractionForceEstimatorConfig& config = {}) {
  PlantLoop l;
  DiagramBuilder b("standing");
  b.SetBaseStep(0.5e-3);
  auto& plant = b.Add<BraverPlant>("plant", pc, kDt);
  auto& model = b.Add<ModelBlock>("model", Model());
  auto& pd = b.Add<JointPd>("pd", NominalStance(), 100.0, 0.5, amplitude, frequency_hz);
  auto& gait_src = b.Add<FunctionSource<GaitState>>("gait", [gait](double) { return gait; });
  auto& est = b.Add<InteractionForceEstimator>("grf", config);
  b.Connect(plant.state(), model.state());
  b.Connect(plant.state(), pd.state());
  b.Connect(pd.tau(), plant.tau());
  b.Connect(pd.tau(), est.tau());
  b.Connect(model.model(), est.model());
  b.Connect(gait_src.y(), est.gait());
  l.plant = &plant;
  l.est = &est;
  l.diagram = b.Build();
  return l;
}

PlantConfig Gantry() {
  PlantConfig pc;
  pc.gantry = Gantry::kVerticalOnly;
  pc.initial_joint_positions = NominalStance();
  return pc;
}

// Runs to t_end and returns the RMSE of the estimate against the true contact forces after
// t_settle, and the largest true force seen.
double ForceRmse(PlantLoop& l, double t_settle, double t_end, double* max_true = nullptr) {
  Simulator sim(*l.diagram);
  sim.Initialize();
  std::vector<V6> errors;
  double peak = 0.0;
  const long n = std::lround(t_end / kDt);
  for (long k = 1; k <= n; ++k) {
    sim.AdvanceTo(k * kDt);
    if (k * kDt < t_settle) continue;
    const V6 truth = sim.context().Get(l.plant->contact()).forces;
    const V6 est = sim.context().Get(l.est->forces());
    EXPECT_TRUE(est.allFinite());
    errors.push_back(est - truth);
    peak = std::max(peak, truth.norm());
  }
  if (max_true) *max_true = peak;
  return Rms(errors);
}

TEST(InteractionForceEstimatorTest, MatchesTheTrueContactForcesOfThePlantStanding) {
  PlantLoop l = MakePlantLoop(Gantry(), V6::Zero(), 0.0, Standing());
  const double mg = Model().total_mass() * kG;
  const double rmse = ForceRmse(l, 0.5, 1.5);
  Report("standing: RMSE of [F_left; F_right] (N)", rmse);
  Report("standing: RMSE / (m g)", rmse / mg);
  EXPECT_LT(rmse, 0.05 * mg);
}

TEST(InteractionForceEstimatorTest, MatchesTheTrueContactForcesOfThePlantBobbing) {
  V6 amp;
  amp << 0.0, -0.15, 0.3, 0.0, -0.15, 0.3;  // hip and knee: the torso moves up and down
  PlantLoop l = MakePlantLoop(Gantry(), amp, 1.5, Standing());
  const double mg = Model().total_mass() * kG;
  double peak = 0.0;
  const double rmse = ForceRmse(l, 0.5, 2.0, &peak);
  Report("bobbing at 1.5 Hz: RMSE of [F_left; F_right] (N)", rmse);
  Report("bobbing at 1.5 Hz: RMSE / (m g)", rmse / mg);
  Report("bobbing at 1.5 Hz: peak true force (N)", peak);
  EXPECT_LT(rmse, 0.05 * mg);
}

// In flight the true ground force is zero; legs swinging at 2 Hz make large M v_dot and C' v
// terms that the observer must cancel (a wrong sign or a missing C' v shows here).
TEST(InteractionForceEstimatorTest, ZeroForceInFlightWithSwingingLegs) {
  PlantConfig pc;
  pc.contact.enabled = false;
  pc.initial_torso_height = 5.0;
  pc.initial_joint_positions = NominalStance();
  V6 amp;
  amp << 0.2, 0.4, 0.5, -0.2, -0.4, 0.5;
  PlantLoop l = MakePlantLoop(pc, amp, 2.0, Standing());  // estimate as if both feet stood
  const double rmse = ForceRmse(l, 0.1, 1.0);
  // The size of what is cancelled: the inertial joint torques M v_dot + h over the same run.
  Report("flight, legs swinging at 2 Hz: RMSE of the force estimate (N)", rmse);
  EXPECT_LT(rmse, 1.0);
}

TEST(InteractionForceEstimatorTest, SingularLegHoldsItsForceAndRaisesTheFlag) {
  V6 straight = NominalStance();
  straight[1] = 0.0;
  straight[2] = 0.0;  // left knee straight: the leg Jacobian loses rank
  const RobotState good = StateAt(NominalStance()), bad = StateAt(straight);
  V6 f;
  f << 0.0, 0.0, 40.0, 0.0, 0.0, 45.0;
  const V6 tau_good = HoldingTorques(good, f), tau_bad = HoldingTorques(bad, f);
  auto state = [=](double t) { return t < 0.1 - 1e-9 ? good : bad; };
  auto tau = [=](double t) { return t < 0.1 - 1e-9 ? tau_good : tau_bad; };
  OpenLoop o = MakeOpenLoop(state, tau, [](double) { return Standing(); });
  Simulator sim(*o.diagram);
  sim.AdvanceTo(0.1 - kDt);
  const V6 before = sim.context().Get(o.est->forces());
  EXPECT_LT((before - f).norm(), 1e-9);
  EXPECT_EQ(sim.context().Get(o.est->health()).singular, 0);
  sim.AdvanceTo(0.2);
  const V6 after = sim.context().Get(o.est->forces());
  const EstimatorHealth h = sim.context().Get(o.est->health());
  EXPECT_EQ(h.singular, 1);  // bit 0: the left leg
  EXPECT_FALSE(h.valid);
  EXPECT_EQ(after.head<3>(), before.head<3>());  // held
  EXPECT_TRUE(after.allFinite());
}

TEST(InteractionForceEstimatorTest, NonFiniteInputsHoldTheOutputAndRaiseTheFlag) {
  const RobotState x = StateAt(NominalStance());
  V6 f;
  f << 1.0, 0.0, 40.0, 0.0, -1.0, 45.0;
  const V6 tau = HoldingTorques(x, f);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto state = [=](double t) {
    RobotState s = x;
    if (t > 0.1 - 1e-9 && t < 0.11) s.v[7] = nan;  // an encoder rate
    return s;
  };
  auto torques = [=](double t) {
    V6 u = tau;
    if (t > 0.2 - 1e-9 && t < 0.205) u[2] = std::numeric_limits<double>::infinity();
    return u;
  };
  OpenLoop o = MakeOpenLoop(state, torques, [](double) { return Standing(); });
  Simulator sim(*o.diagram);
  sim.Initialize();
  int held = 0;
  for (long k = 1; k <= 150; ++k) {
    sim.AdvanceTo(k * kDt);
    const V6 est = sim.context().Get(o.est->forces());
    ASSERT_TRUE(est.allFinite()) << "t = " << k * kDt;
    if (k >= 10) {
      EXPECT_LT((est - f).norm(), 1e-9) << "t = " << k * kDt;  // held at the right value
    }
    if (!sim.context().Get(o.est->health()).valid) ++held;
  }
  const EstimatorHealth h = sim.context().Get(o.est->health());
  EXPECT_TRUE(h.valid);  // recovered
  EXPECT_EQ(h.bad_samples, 5 + 3);  // 5 samples of NaN rate, 3 of infinite torque
  Report("samples held (bad inputs and restarts)", held);
  EXPECT_GE(held, 8);
}

TEST(InteractionForceEstimatorTest, TorqueHasNoFeedthroughAndBadParametersAreErrors) {
  InteractionForceEstimator est("grf");
  for (int o = 0; o < est.num_outputs(); ++o) {
    for (int i : est.output_info(o).feedthrough) EXPECT_NE(i, est.tau().index);
  }
  InteractionForceEstimatorConfig bad;
  bad.cutoff_hz = -1.0;
  EXPECT_THROW(InteractionForceEstimator("x", bad), InputError);
  bad = {};
  bad.max_condition = 0.5;
  EXPECT_THROW(InteractionForceEstimator("x", bad), InputError);
  EXPECT_NEAR(est.gamma(), std::exp(-2.0 * M_PI * 500.0 * 2e-3), 1e-15);
}

}  // namespace
}  // namespace braver
