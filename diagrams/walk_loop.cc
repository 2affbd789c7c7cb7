#include "diagrams/walk_loop.h"

#include <sstream>


#include "diagrams/walk_log.h"
#include "diagrams/walk_telemetry.h"
#include "plants/disturbance_source.h"
#include "solvers/dense_qp_solver.h"
#include "solvers/ipopt_qp_solver.h"
#include "systems/controllers/foot_placement.h"
#include "systems/controllers/gait_scheduler.h"
#include "systems/controllers/ground_estimator.h"
#include "systems/controllers/joint_feedback.h"
#include "systems/controllers/kin_wbc.h"
#include "systems/controllers/robot_model_block.h"
#include "systems/controllers/slip_detector.h"
#include "systems/controllers/command_rate_limiter.h"
#include "systems/controllers/swing_trajectory.h"
#include "systems/controllers/torque_qp.h"
#include "systems/controllers/trunk_planner.h"
#include "systems/controllers/whole_body_planner.h"
#include "systems/framework/diagram_builder.h"
#include "systems/estimators/base_state_estimator.h"
#include "systems/estimators/observer_registry.h"
#include "systems/primitives/constant.h"
#include "systems/primitives/piecewise_linear_source.h"
#include "systems/sensors/encoder_stuck.h"
#include "systems/sensors/imu_dropout.h"
#include "systems/sensors/joint_encoders.h"

namespace braver {

std::unique_ptr<Diagram> BuildWalkingController(const RobotModel& model, const ControllerConfig& c,
                                                const std::string& qp_solver) {
  TorqueQp::SolverFactory solver;
  if (qp_solver == "ipopt") {
    solver = [] { return std::make_unique<IpoptQpSolver>(); };
  } else if (qp_solver != "dense") {
    throw InputError("unknown QP solver '" + qp_solver + "'; valid: dense, ipopt");
  }
  const double T = c.period_s;
  DiagramBuilder b("controller");
  auto& rm = b.Add<RobotModelBlock>("robot_model", model.urdf(), T);  // owns its copy of the model
  auto& limit = b.Add<CommandRateLimiter>("command_limit", c.command_limit, T);
  auto& gait = b.Add<GaitScheduler>("gait_scheduler", c.gait, T);
  auto& place = b.Add<FootPlacement>("foot_placement", c.foot_placement, T);
  auto& ground = b.Add<GroundEstimator>("ground_estimator", c.ground, T);
  auto& swing = b.Add<SwingTrajectory>("swing_trajectory", c.swing_height, T, c.swing_lead);
  auto& trunk = b.Add<TrunkPlanner>("trunk_planner", c.trunk, T);
  auto& wbp = b.Add<WholeBodyPlanner>("whole_body_planner", c.tasks, T);
  auto& kin = b.Add<KinWbc>("kin_wbc", c.tasks, c.kinwbc_max_step, T);
  auto& tqp = b.Add<TorqueQp>("torque_qp", c.torque_qp, T, solver);
  Vector6d limits = model.effort_limits().tail<6>();
  auto& fb = b.Add<JointFeedback>("joint_feedback", c.joint_feedback, limits, T);
  auto& slip = b.Add<SlipDetector>("slip_detector", c.slip, T);

  b.Connect(rm.model(), place.model());
  b.Connect(rm.model(), gait.model());
  b.Connect(gait.gait(), place.gait());
  b.Connect(gait.gait(), swing.gait());
  b.Connect(place.targets(), swing.targets());
  b.Connect(rm.model(), ground.model());
  b.Connect(gait.gait(), ground.gait());
  b.Connect(ground.ground(), place.ground());
  b.Connect(ground.ground(), trunk.ground());
  b.Connect(rm.model(), trunk.model());
  b.Connect(limit.out(), place.command());
  b.Connect(limit.out(), trunk.command());
  b.Connect(gait.gait(), trunk.gait());
  for (auto* planner : {static_cast<System*>(&wbp), static_cast<System*>(&kin)}) {
    b.Connect(rm.model(), planner->GetInput<ModelView>("model"));
    b.Connect(gait.gait(), planner->GetInput<GaitState>("gait"));
    b.Connect(trunk.body(), planner->GetInput<BodyReference>("body"));
    b.Connect(swing.reference(), planner->GetInput<SwingReference>("swing"));
  }
  b.Connect(rm.model(), tqp.model());
  b.Connect(gait.gait(), tqp.gait());
  b.Connect(trunk.plan(), tqp.plan());
  b.Connect(wbp.qdd(), tqp.qdd());
  b.Connect(tqp.command(), fb.command());
  b.Connect(kin.reference(), fb.reference());
  b.Connect(gait.gait(), fb.gait());
  b.Connect(rm.model(), slip.model());
  b.Connect(gait.gait(), slip.gait());
  b.Connect(slip.level(), place.slip());

  b.ExportInput(rm.state(), "state");
  b.ExportInput(fb.state(), "state");
  b.ExportInput(trunk.external_wrench(), "external_wrench");
  b.ExportInput(place.external_wrench(), "external_wrench");
  b.ExportInput(gait.load(), "load");
  b.ExportInput(limit.in(), "command");
  b.ExportOutput(fb.tau(), "tau");
  b.ExportOutput(tqp.command(), "joint_command");
  b.ExportOutput(trunk.body(), "body");
  b.ExportOutput(gait.gait(), "gait");
  b.ExportOutput(rm.model(), "model");
  return b.Build();
}

std::string EstimatorSpec(const std::string& name, double gm_cutoff_hz) {
  if (name != "gm") return name;
  std::ostringstream s;
  s << "gm:" << gm_cutoff_hz;
  return s.str();
}

namespace {

using V6 = Eigen::Matrix<double, 6, 1>;

// The controller's model: the nominal URDF, whatever model error the plant simulates.
std::unique_ptr<RobotModel> ControllerModel(const WalkOptions& o, const PlantConfig& pc, const BraverPlant& plant) {
  if (o.model_urdf_path.empty() && pc.model_error.identity()) return std::make_unique<RobotModel>(plant.model());
  const std::string& path = !o.model_urdf_path.empty() ? o.model_urdf_path : pc.urdf_path.empty() ? UrdfModel::BraverUrdfPath() : pc.urdf_path;
  auto model = std::make_unique<RobotModel>(UrdfModel::FromFile(path));
  if (model->joint_names() != plant.model().joint_names()) {
    throw InputError("the controller's URDF " + path + " and the plant's " + plant.model().source() +
                     " have different joints: a model error may change masses and inertias, not the robot's structure");
  }
  return model;
}

// The velocity command: a constant, or (t, v_x) knots interpolated linearly (the lateral speed
// and yaw rate stay constant).
System& AddCommand(DiagramBuilder& b, const WalkOptions& o, double T) {
  if (o.speed_profile.empty()) return b.Add<Constant<3>>("velocity_command", Eigen::Vector3d(o.speed, o.lateral_speed, o.yaw_rate), T);
  std::vector<double> times;
  std::vector<Eigen::Vector3d> values;
  for (const Eigen::Vector2d& k : o.speed_profile) {
    times.push_back(k.x());
    values.emplace_back(k.y(), o.lateral_speed, o.yaw_rate);
  }
  return b.Add<PiecewiseLinearSource<3>>("velocity_command", times, values, T);
}

// What the blocks of one walk share while it is wired.
struct Wiring {
  DiagramBuilder& b;
  const WalkOptions& o;
  const RobotModel& model;
  const BraverPlant& plant;
  const System& controller;
  LogSink& log;
  double T;
};

// The sensors' outputs after their faults, as the estimators read them.
struct Sensing {
  OutputPort<ImuSample> imu;
  const BaseStateEstimator* base = nullptr;
  OutputPort<ModelView> observer_model;  // where the observers' model is evaluated
};

// The Mahony attitude filter on the IMU `in` (after its faults); its input, health and bias are
// logged. Returns the IMU sample with the filter's orientation.
OutputPort<ImuSample> AddAttitudeFilter(Wiring& w, OutputPort<ImuSample> in, const MahonyFilter** attitude_filter) {
  auto& b = w.b;
  OutputPort<ImuSample> out = in;
  MahonyFilterConfig mc = w.o.mahony;
  mc.period_s = w.T;
  mc.gravity = w.o.imu.gravity;
  auto& attitude = b.Add<MahonyFilter>("attitude_filter", mc);
  *attitude_filter = &attitude;
  b.Connect(out, attitude.imu_in());
  std::vector<std::string> imu_cols, imu_units;  // what the filter gets (after the dropout)
  for (int i = 0; i < 10; ++i) {
    imu_cols.push_back(std::string("imu_") + kImuLogSuffixes[i]);
    imu_units.push_back(kImuLogUnits[i]);
  }
  b.Connect(out, w.log.AddChannel<ImuSample>("imu", imu_cols, imu_units));
  b.Connect(attitude.health(), w.log.AddChannel<EstimatorHealth>("health_attitude", {"attitude_valid", "attitude_bad_samples", "attitude_singular"}));
  b.Connect(attitude.bias(), w.log.AddChannel<Eigen::Vector3d>("attitude_bias", {"attitude_bias_x", "attitude_bias_y", "attitude_bias_z"},
                                                               {"rad/s", "rad/s", "rad/s"}));
  return attitude.imu();
}

// Sensors, their faults and the base state estimator (IMU + leg odometry); connects the state
// the controller reads.
Sensing AddSensing(Wiring& w) {
  auto& b = w.b;
  // The encoders are added right after the IMU, before the IMU's faults and filter (the order
  // of the blocks in the diagram and its graph).
  const MahonyFilter* attitude_filter = nullptr;
  JointEncodersConfig enc_config = w.o.encoders;
  enc_config.period_s = w.T;
  auto& imu = b.Add<ImuModel>("imu", w.o.imu);
  auto& encoders = b.Add<JointEncoders>("encoders", enc_config);
  b.Connect(w.plant.torso(), imu.torso());
  b.Connect(w.plant.state(), encoders.state());
  OutputPort<ImuSample> imu_out = imu.sample();
  if (w.o.imu_nan_start_s >= 0.0) {
    auto& dropout = b.Add<ImuDropout>("imu_dropout", w.o.imu_nan_start_s, w.o.imu_nan_duration_s, w.T);
    b.Connect(imu_out, dropout.in());
    imu_out = dropout.out();
  }
  if (w.o.attitude == "mahony") imu_out = AddAttitudeFilter(w, imu_out, &attitude_filter);
  OutputPort<JointSample> joints_out = encoders.sample();
  if (w.o.encoder_stuck_joint >= 0) {
    auto& stuck = b.Add<EncoderStuck>("encoder_stuck", w.o.encoder_stuck_joint, w.o.encoder_stuck_start_s, w.o.encoder_stuck_duration_s, w.T);
    b.Connect(joints_out, stuck.in());
    joints_out = stuck.out();
  }
  auto& base = b.Add<BaseStateEstimator>("base_state_estimator", w.model);
  if (attitude_filter) b.Connect(base.state(), attitude_filter->state_in());  // the velocity aid
  b.Connect(imu_out, base.imu());
  b.Connect(joints_out, base.joints());
  b.Connect(base.health(), w.log.AddChannel<EstimatorHealth>("health_base", {"base_est_valid", "base_est_bad_samples", "base_est_singular"}));
  b.Connect(w.controller.GetOutput<GaitState>("gait"), base.gait());
  b.Connect(w.o.estimated_state ? base.state() : w.plant.state(), w.controller.GetInput<RobotState>("state"));
  Sensing s{imu_out, &base, w.controller.GetOutput<ModelView>("model")};
  // The observers' model: at the estimated state (proprioceptive), shared with the controller
  // when the controller reads the estimate too.
  if (!w.o.estimated_state && !w.o.observers_on_controller_state) {
    // Its own copy of the model: the diagram outlives `loop.model` (the catalog keeps only the diagram).
    auto& rm = b.Add<RobotModelBlock>("observer_model", w.model.urdf(), w.T);
    b.Connect(base.state(), rm.state());
    s.observer_model = rm.model();
  }
  return s;
}

// The observers of `o.observers` (and the chosen one, appended when not listed), side by side on
// the same signals (observer_registry.h). The chosen estimate is the gait's start load and, with
// compensation, the trunk planner's W_ext (eq. 21).
std::vector<WalkLogObserver> AddObservers(Wiring& w, const Sensing& s, std::vector<std::string>* names) {
  const ObserverRegistry& registry = Observers();
  const ObserverChoice chosen = registry.Parse(w.o.estimator);
  std::vector<ObserverChoice> choices;
  for (const auto& spec : w.o.observers) {
    ObserverChoice c = registry.Parse(spec);
    for (const auto& prior : choices)
      if (prior.log_name == c.log_name) throw InputError("observer '" + spec + "' listed twice (as '" + prior.spec + "')");
    choices.push_back(std::move(c));
  }
  bool have_chosen = false;
  for (const auto& c : choices) have_chosen = have_chosen || c.log_name == chosen.log_name;
  if (!have_chosen) choices.push_back(chosen);
  ObserverSetup setup;
  setup.period_s = w.T;
  setup.gait_cycle_s = w.o.controller.gait.cycle_s;
  setup.gyro_noise_stddev = w.o.imu.gyro_noise_stddev.maxCoeff();
  setup.moving_average = w.o.moving_average;
  std::vector<WalkLogObserver> out;
  for (const auto& c : choices) {
    names->push_back(c.log_name);
    auto& e = w.b.Add(registry.Build(c, setup));
    w.b.Connect(s.observer_model, e.GetInput<ModelView>("model"));
    w.b.Connect(w.controller.GetOutput<V6>("tau"), e.GetInput<V6>("tau"));
    w.b.Connect(w.controller.GetOutput<GaitState>("gait"), e.GetInput<GaitState>("gait"));
    if (c.entry->reads_imu) w.b.Connect(s.imu, e.GetInput<ImuSample>("imu"));
    if (c.log_name == chosen.log_name) {
      // The gait's start senses the chosen estimate's load whether or not it is compensated.
      w.b.Connect(e.GetOutput<V6>("wrench"), w.controller.GetInput<V6>("load"));
      if (w.o.compensation) w.b.Connect(e.GetOutput<V6>("wrench"), w.controller.GetInput<V6>("external_wrench"));
    }
    out.push_back({c.log_name, &e, c.entry->health_port});
  }
  return out;
}

// Between the controller and the plant: the identity, or the actuator model (delay, noise,
// torque limit), whose output is logged as tau_applied_<joint>.
void AddActuators(Wiring& w) {
  if (w.o.actuators.identity()) {
    w.b.Connect(w.controller.GetOutput<V6>("tau"), w.plant.tau());
    return;
  }
  ActuatorModelConfig ac = w.o.actuators;
  ac.period_s = w.T;
  auto& actuators = w.b.Add<ActuatorModel>("actuators", ac, Vector6d(w.model.effort_limits().tail<6>()));
  w.b.Connect(w.controller.GetOutput<V6>("tau"), actuators.command());
  w.b.Connect(actuators.tau(), w.plant.tau());
  std::vector<std::string> cols;
  for (const auto& n : w.model.joint_names()) cols.push_back("tau_applied_" + n);
  w.b.Connect(actuators.tau(), w.log.AddChannel<V6>("tau_applied", cols, std::vector<std::string>(6, "N m")));
}

}  // namespace

WalkLoop BuildWalkLoop(const WalkOptions& o) {
  WalkLoop loop;
  const double T = o.controller.period_s;
  DiagramBuilder b("walk");
  b.SetBaseStep(0.5e-3);
  PlantConfig pc = o.plant;
  if (pc.initial_joint_positions.size() == 0) pc.initial_joint_positions = BraverNominalStance();
  auto& plant = b.Add<BraverPlant>("plant", pc, T);
  loop.model = ControllerModel(o, pc, plant);
  if (o.attitude != "exact" && o.attitude != "mahony") throw InputError("unknown attitude source '" + o.attitude + "'; valid: exact, mahony");
  auto& controller = b.Add(BuildWalkingController(*loop.model, o.controller, o.qp_solver));
  System& command = AddCommand(b, o, T);
  auto& disturbance = b.Add<DisturbanceSource>("disturbance", o.disturbances, T);
  auto& telemetry = b.Add<WalkTelemetry>("telemetry", T);
  auto& log = b.Add<LogSink>("log", o.log_period_s, o.duration_s);
  Wiring w{b, o, *loop.model, plant, controller, log, T};

  WalkLogSources sources;
  if (!o.sensors) {
    b.Connect(plant.state(), controller.GetInput<RobotState>("state"));
  } else {
    const Sensing s = AddSensing(w);
    sources.observers = AddObservers(w, s, &loop.observer_names);
    sources.base = s.base;
  }
  b.Connect(command.GetOutput<Eigen::Vector3d>("y"), controller.GetInput<Eigen::Vector3d>("command"));
  AddActuators(w);
  b.Connect(disturbance.wrench(), plant.wrench());
  b.Connect(plant.state(), telemetry.state());
  b.Connect(plant.contact(), telemetry.contact());
  b.Connect(plant.plant_state(), telemetry.plant_state());
  b.Connect(controller.GetOutput<BodyReference>("body"), telemetry.body());
  b.Connect(controller.GetOutput<GaitState>("gait"), telemetry.gait());

  sources.plant = &plant;
  sources.controller = &controller;
  sources.telemetry = &telemetry;
  sources.disturbance = &disturbance;
  sources.joint_names = loop.model->joint_names();
  sources.cart = pc.cart.enabled;
  sources.box = pc.box.enabled;
  sources.period_s = T;
  WireWalkLog(b, log, sources);
  if (o.extend) o.extend(b);
  loop.diagram = b.Build();
  loop.plant = &plant;
  loop.log = &log;
  loop.controller = &controller;
  loop.tau = controller.GetOutput<V6>("tau");
  loop.command = controller.GetOutput<JointCommand>("joint_command");
  return loop;
}

}  // namespace braver
