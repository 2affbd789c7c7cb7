#include "diagrams/walk_loop.h"

#include <cmath>
#include <sstream>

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
#include "systems/estimators/low_lag_estimator.h"
#include "systems/estimators/proposed_estimator.h"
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

double ObserverCutoff(const std::string& observer) {
  if (observer == "proposed" || observer == "lowlag") return 0.0;
  if (observer.rfind("gm:", 0) == 0) {
    try {
      size_t used = 0;
      const double f = std::stod(observer.substr(3), &used);
      if (used == observer.size() - 3 && f > 0.0 && std::isfinite(f)) return f;
    } catch (const std::exception&) {
    }
  }
  throw InputError("unknown observer '" + observer + "'; use proposed, lowlag or gm:<cut-off in Hz> (e.g. gm:10)");
}

std::string ObserverName(const std::string& observer) {
  return ObserverCutoff(observer) == 0.0 ? observer : "gm" + observer.substr(3);
}

namespace {

// The torso position and velocity of a RobotState, for the log.
class StatePv final : public System {
 public:
  StatePv(std::string name, double period) : System(std::move(name)) {
    DeclarePeriod(period);
    in_ = DeclareInput<RobotState>("state");
    out_ = DeclareOutput<Eigen::Matrix<double, 6, 1>>("pv", "m, m/s", &StatePv::Calc, {in_.index});
  }
  std::string kind() const override { return "StatePv"; }
  InputPort<RobotState> in_;
  OutputPort<Eigen::Matrix<double, 6, 1>> out_;

 private:
  void Calc(const Context& c, Eigen::Matrix<double, 6, 1>* out) const {
    const RobotState& x = c.input(in_);
    *out << x.q.head<3>(), x.v.segment<3>(3);
  }
};

// The attitude and angular velocity of a RobotState: roll, pitch, yaw (ZYX, rad) of its
// quaternion and its angular velocity (rad/s, world): what the controller receives.
class StateAttitude final : public System {
 public:
  StateAttitude(std::string name, double period) : System(std::move(name)) {
    DeclarePeriod(period);
    in_ = DeclareInput<RobotState>("state");
    out_ = DeclareOutput<Eigen::Matrix<double, 6, 1>>("attitude", "rad, rad/s", &StateAttitude::Calc, {in_.index});
  }
  std::string kind() const override { return "StateAttitude"; }
  InputPort<RobotState> in_;
  OutputPort<Eigen::Matrix<double, 6, 1>> out_;

 private:
  void Calc(const Context& c, Eigen::Matrix<double, 6, 1>* out) const {
    const RobotState& x = c.input(in_);
    *out << RollPitchYaw(x.q[3], x.q[4], x.q[5], x.q[6]), x.v.head<3>();
  }
};

// A system name from an observer's log name ('.' is not allowed in system names).
std::string SystemName(std::string name) {
  for (char& c : name)
    if (c == '.') c = '_';
  return name;
}

std::vector<std::string> Cols(const std::string& prefix, std::initializer_list<const char*> names) {
  std::vector<std::string> v;
  for (const char* n : names) v.push_back(prefix + n);
  return v;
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
  // The controller's model: the nominal URDF, whatever model error the plant simulates.
  if (o.model_urdf_path.empty() && pc.model_error.identity()) {
    loop.model = std::make_unique<RobotModel>(plant.model());
  } else {
    const std::string& path = !o.model_urdf_path.empty() ? o.model_urdf_path : pc.urdf_path.empty() ? UrdfModel::BraverUrdfPath() : pc.urdf_path;
    loop.model = std::make_unique<RobotModel>(UrdfModel::FromFile(path));
    if (loop.model->joint_names() != plant.model().joint_names()) {
      throw InputError("the controller's URDF " + path + " and the plant's " + plant.model().source() +
                       " have different joints: a model error may change masses and inertias, not the robot's structure");
    }
  }
  if (o.attitude != "exact" && o.attitude != "mahony") throw InputError("unknown attitude source '" + o.attitude + "'; valid: exact, mahony");
  auto& controller = b.Add(BuildWalkingController(*loop.model, o.controller, o.qp_solver));
  System* command_block = nullptr;
  if (o.speed_profile.empty()) {
    command_block = &b.Add<Constant<3>>("velocity_command", Eigen::Vector3d(o.speed, o.lateral_speed, o.yaw_rate), T);
  } else {  // (t, v_x) knots, interpolated linearly; the lateral speed and yaw rate stay constant
    std::vector<double> times;
    std::vector<Eigen::Vector3d> values;
    for (const Eigen::Vector2d& k : o.speed_profile) {
      times.push_back(k.x());
      values.emplace_back(k.y(), o.lateral_speed, o.yaw_rate);
    }
    command_block = &b.Add<PiecewiseLinearSource<3>>("velocity_command", times, values, T);
  }
  System& command = *command_block;
  auto& disturbance = b.Add<DisturbanceSource>("disturbance", o.disturbances, T);
  auto& telemetry = b.Add<WalkTelemetry>("telemetry", T);
  auto& log = b.Add<LogSink>("log", o.log_period_s, o.duration_s);

  using V6 = Eigen::Matrix<double, 6, 1>;
  struct Estimator {
    std::string name;
    const System* system;
    bool front_end;
  };
  std::vector<Estimator> estimators;
  const BaseStateEstimator* base_ptr = nullptr;
  if (!o.sensors) {
    b.Connect(plant.state(), controller.GetInput<RobotState>("state"));
  } else {
  // Sensors, base state estimation, disturbance observers.
  auto& imu = b.Add<ImuModel>("imu", o.imu);
  JointEncodersConfig enc_config = o.encoders;
  enc_config.period_s = T;
  auto& encoders = b.Add<JointEncoders>("encoders", enc_config);
  b.Connect(plant.torso(), imu.torso());
  b.Connect(plant.state(), encoders.state());
  OutputPort<ImuSample> imu_out = imu.sample();
  if (o.imu_nan_start_s >= 0.0) {
    auto& dropout = b.Add<ImuDropout>("imu_dropout", o.imu_nan_start_s, o.imu_nan_duration_s, T);
    b.Connect(imu_out, dropout.in());
    imu_out = dropout.out();
  }
  const MahonyFilter* attitude_filter = nullptr;
  if (o.attitude == "mahony") {
    MahonyFilterConfig mc = o.mahony;
    mc.period_s = T;
    mc.gravity = o.imu.gravity;
    auto& attitude = b.Add<MahonyFilter>("attitude_filter", mc);
    attitude_filter = &attitude;
    b.Connect(imu_out, attitude.imu_in());
    std::vector<std::string> imu_cols, imu_units;  // what the filter gets (after the dropout)
    for (int i = 0; i < 10; ++i) {
      imu_cols.push_back(std::string("imu_") + kImuLogSuffixes[i]);
      imu_units.push_back(kImuLogUnits[i]);
    }
    b.Connect(imu_out, log.AddChannel<ImuSample>("imu", imu_cols, imu_units));
    imu_out = attitude.imu();
    b.Connect(attitude.health(), log.AddChannel<EstimatorHealth>("health_attitude", {"attitude_valid", "attitude_bad_samples", "attitude_singular"}));
    b.Connect(attitude.bias(), log.AddChannel<Eigen::Vector3d>("attitude_bias", {"attitude_bias_x", "attitude_bias_y", "attitude_bias_z"},
                                                               {"rad/s", "rad/s", "rad/s"}));
  }
  OutputPort<JointSample> joints_out = encoders.sample();
  if (o.encoder_stuck_joint >= 0) {
    auto& stuck = b.Add<EncoderStuck>("encoder_stuck", o.encoder_stuck_joint, o.encoder_stuck_start_s, o.encoder_stuck_duration_s, T);
    b.Connect(joints_out, stuck.in());
    joints_out = stuck.out();
  }
  auto& base = b.Add<BaseStateEstimator>("base_state_estimator", *loop.model);
  base_ptr = &base;
  if (attitude_filter) b.Connect(base.state(), attitude_filter->state_in());  // the velocity aid
  b.Connect(imu_out, base.imu());
  b.Connect(joints_out, base.joints());
  b.Connect(base.health(), log.AddChannel<EstimatorHealth>("health_base", {"base_est_valid", "base_est_bad_samples", "base_est_singular"}));
  b.Connect(controller.GetOutput<GaitState>("gait"), base.gait());
  b.Connect(o.estimated_state ? base.state() : plant.state(), controller.GetInput<RobotState>("state"));
  // The observers' model: at the estimated state (proprioceptive), shared with the controller
  // when the controller reads the estimate too.
  OutputPort<ModelView> observer_model = controller.GetOutput<ModelView>("model");
  if (!o.estimated_state && !o.observers_on_controller_state) {
    // Its own copy of the model: the diagram outlives `loop.model` (the catalog keeps only the diagram).
    auto& rm = b.Add<RobotModelBlock>("observer_model", loop.model->urdf(), T);
    b.Connect(base.state(), rm.state());
    observer_model = rm.model();
  }

  std::vector<std::string> observers = o.observers;
  const std::string chosen = o.estimator != "gm" ? o.estimator : "gm:" + [&] {
    std::ostringstream s;
    s << o.gm_cutoff_hz;
    return s.str();
  }();
  if (o.estimator != "proposed" && o.estimator != "lowlag" && o.estimator != "gm")
    throw InputError("unknown estimator '" + o.estimator + "'; valid: proposed, lowlag, gm");
  bool have_chosen = false;
  for (const auto& obs : observers) have_chosen = have_chosen || ObserverName(obs) == ObserverName(chosen);
  if (!have_chosen) observers.push_back(chosen);
  for (const auto& obs : observers) {
    const std::string name = ObserverName(obs);
    for (const auto& n : loop.observer_names)
      if (n == name) throw InputError("observer '" + obs + "' listed twice");
    loop.observer_names.push_back(name);
    std::unique_ptr<Diagram> est;
    // The Kalman filter's gyro noise R follows the IMU's when that is larger (eq. 32's test);
    // eq. 18's window and the low-lag tables follow the controller's gait cycle.
    auto front = [&](auto c) {
      c.period_s = T;
      c.kf.gyro_noise = std::max(c.kf.gyro_noise, o.imu.gyro_noise_stddev.maxCoeff());
      c.gait_cycle_s = o.controller.gait.cycle_s;
      return c;
    };
    if (obs == "proposed") {
      DisturbanceEstimatorConfig c = front(DisturbanceEstimatorConfig{});
      c.moving_average = o.moving_average;
      est = BuildDisturbanceEstimator(c, SystemName(name));
    } else if (obs == "lowlag") {
      est = BuildLowLagEstimator(front(LowLagEstimatorConfig{}), SystemName(name));
    } else {
      BaselineEstimatorConfig c;
      c.period_s = T;
      c.observer.cutoff_hz = ObserverCutoff(obs);
      est = BuildBaselineEstimator(c, SystemName(name));
    }
    auto& e = b.Add(std::move(est));
    b.Connect(observer_model, e.GetInput<ModelView>("model"));
    b.Connect(controller.GetOutput<Eigen::Matrix<double, 6, 1>>("tau"), e.GetInput<Eigen::Matrix<double, 6, 1>>("tau"));
    b.Connect(controller.GetOutput<GaitState>("gait"), e.GetInput<GaitState>("gait"));
    const bool front_end = ObserverCutoff(obs) == 0.0;  // proposed, lowlag: the IMU-based front end
    if (front_end) b.Connect(imu_out, e.GetInput<ImuSample>("imu"));
    // The gait's start senses the chosen estimate's load whether or not it is compensated.
    if (name == ObserverName(chosen)) b.Connect(e.GetOutput<Eigen::Matrix<double, 6, 1>>("wrench"), controller.GetInput<Eigen::Matrix<double, 6, 1>>("load"));
    if (o.compensation && name == ObserverName(chosen)) {
      b.Connect(e.GetOutput<Eigen::Matrix<double, 6, 1>>("wrench"), controller.GetInput<Eigen::Matrix<double, 6, 1>>("external_wrench"));
    }
    estimators.push_back({name, &e, front_end});
  }
  }
  b.Connect(command.GetOutput<Eigen::Vector3d>("y"), controller.GetInput<Eigen::Vector3d>("command"));
  if (o.actuators.identity()) {
    b.Connect(controller.GetOutput<V6>("tau"), plant.tau());
  } else {
    ActuatorModelConfig ac = o.actuators;
    ac.period_s = T;
    auto& actuators = b.Add<ActuatorModel>("actuators", ac, Vector6d(loop.model->effort_limits().tail<6>()));
    b.Connect(controller.GetOutput<V6>("tau"), actuators.command());
    b.Connect(actuators.tau(), plant.tau());
    std::vector<std::string> cols;
    for (const auto& n : loop.model->joint_names()) cols.push_back("tau_applied_" + n);
    b.Connect(actuators.tau(), log.AddChannel<V6>("tau_applied", cols, std::vector<std::string>(6, "N m")));
  }
  b.Connect(disturbance.wrench(), plant.wrench());
  b.Connect(plant.state(), telemetry.state());
  b.Connect(plant.contact(), telemetry.contact());
  b.Connect(plant.plant_state(), telemetry.plant_state());
  b.Connect(controller.GetOutput<BodyReference>("body"), telemetry.body());
  b.Connect(controller.GetOutput<GaitState>("gait"), telemetry.gait());

  const auto& names = loop.model->joint_names();
  std::vector<std::string> jq, jqd, tau_cols, rad, rads, nm;
  for (const auto& n : names) {
    jq.push_back("q_" + n);
    jqd.push_back("qd_" + n);
    tau_cols.push_back("tau_" + n);
    rad.push_back("rad");
    rads.push_back("rad/s");
    nm.push_back("N m");
  }
  std::vector<std::string> joint_cols = jq, joint_units = rad;
  joint_cols.insert(joint_cols.end(), jqd.begin(), jqd.end());
  joint_units.insert(joint_units.end(), rads.begin(), rads.end());
  b.Connect(telemetry.base(), log.AddChannel<Eigen::Matrix<double, 9, 1>>(
                                  "base", {"base_x", "base_y", "base_z", "roll", "pitch", "yaw", "base_vx", "base_vy", "base_vz"},
                                  {"m", "m", "m", "rad", "rad", "rad", "m/s", "m/s", "m/s"}));
  b.Connect(telemetry.joints(), log.AddChannel<Eigen::Matrix<double, 12, 1>>("joints", joint_cols, joint_units));
  b.Connect(telemetry.grf(), log.AddChannel<V6>("grf", {"grf_left_x", "grf_left_y", "grf_left_z", "grf_right_x", "grf_right_y", "grf_right_z"},
                                                {"N", "N", "N", "N", "N", "N"}));
  b.Connect(controller.GetOutput<V6>("tau"), log.AddChannel<V6>("tau", tau_cols, nm));
  b.Connect(telemetry.feet(), log.AddChannel<V6>("feet", {"foot_left_x", "foot_left_y", "foot_left_z", "foot_right_x", "foot_right_y", "foot_right_z"},
                                                  {"m", "m", "m", "m", "m", "m"}));
  b.Connect(telemetry.com_des(), log.AddChannel<Eigen::Vector3d>("com_des", {"com_des_x", "com_des_y", "com_des_z"}, {"m", "m", "m"}));
  b.Connect(telemetry.gait_flags(), log.AddChannel<Eigen::Vector4d>("gait", {"phase_left", "phase_right", "contact_left", "contact_right"}));
  b.Connect(telemetry.com(), log.AddChannel<Eigen::Vector3d>("com", {"com_x", "com_y", "com_z"}, {"m", "m", "m"}));
  if (pc.cart.enabled) b.Connect(telemetry.cart(), log.AddChannel<Eigen::Vector4d>("cart", {"cart_x", "cart_y", "cart_z", "rope_tension"}, {"m", "m", "m", "N"}));
  if (pc.box.enabled) b.Connect(telemetry.box(), log.AddChannel<Eigen::Matrix<double, 1, 1>>("box", {"box_attached"}));
  b.Connect(disturbance.wrench(), log.AddChannel<V6>("disturbance", {"dist_fx", "dist_fy", "dist_fz", "dist_tx", "dist_ty", "dist_tz"},
                                                     {"N", "N", "N", "N m", "N m", "N m"}));
  // Estimates against the truth.
  using V3 = Eigen::Vector3d;
  if (o.sensors) {
  b.Connect(plant.external_wrench(), log.AddChannel<V6>("ext_true", {"f_ext_true_x", "f_ext_true_y", "f_ext_true_z", "tau_ext_true_x",
                                                                    "tau_ext_true_y", "tau_ext_true_z"},
                                                        {"N", "N", "N", "N m", "N m", "N m"}));
  for (const auto& [name, e, front_end] : estimators) {
    b.Connect(e->GetOutput<V3>("f_ext"), log.AddChannel<V3>("f_" + SystemName(name), Cols("f_ext_" + name + "_", {"x", "y", "z"}), {"N", "N", "N"}));
    b.Connect(e->GetOutput<V3>("tau_ext"), log.AddChannel<V3>("tau_" + SystemName(name), Cols("tau_ext_" + name + "_", {"x", "y", "z"}), {"N m", "N m", "N m"}));
    b.Connect(e->GetOutput<EstimatorHealth>(front_end ? "f_ext_health" : "observer_health"),
              log.AddChannel<EstimatorHealth>("health_" + SystemName(name), Cols(name + "_", {"valid", "bad_samples", "singular"})));
    if (name == loop.observer_names.front()) {
      b.Connect(e->GetOutput<V6>("forces"), log.AddChannel<V6>("grf_est", Cols("grf_est_", {"left_x", "left_y", "left_z", "right_x", "right_y", "right_z"}),
                                                                {"N", "N", "N", "N", "N", "N"}));
    }
  }
  auto& pv = b.Add<StatePv>("state_estimate", T);
  b.Connect(base_ptr->state(), pv.in_);
  b.Connect(pv.out_, log.AddChannel<V6>("base_est", Cols("base_est_", {"x", "y", "z", "vx", "vy", "vz"}), {"m", "m", "m", "m/s", "m/s", "m/s"}));
  auto& att = b.Add<StateAttitude>("state_estimate_attitude", T);
  b.Connect(base_ptr->state(), att.in_);
  b.Connect(att.out_, log.AddChannel<V6>("base_est_attitude", Cols("base_est_", {"roll", "pitch", "yaw", "wx", "wy", "wz"}),
                                         {"rad", "rad", "rad", "rad/s", "rad/s", "rad/s"}));
  }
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

