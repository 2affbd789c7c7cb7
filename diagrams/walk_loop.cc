#include "diagrams/walk_loop.h"

#include "diagrams/walk_telemetry.h"
#include "plants/disturbance_source.h"
#include "solvers/dense_qp_solver.h"
#include "solvers/ipopt_qp_solver.h"
#include "systems/controllers/foot_placement.h"
#include "systems/controllers/gait_scheduler.h"
#include "systems/controllers/joint_feedback.h"
#include "systems/controllers/kin_wbc.h"
#include "systems/controllers/robot_model_block.h"
#include "systems/controllers/swing_trajectory.h"
#include "systems/controllers/torque_qp.h"
#include "systems/controllers/trunk_planner.h"
#include "systems/controllers/whole_body_planner.h"
#include "systems/framework/diagram_builder.h"
#include "systems/primitives/constant.h"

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
  auto& gait = b.Add<GaitScheduler>("gait_scheduler", c.gait, T);
  auto& place = b.Add<FootPlacement>("foot_placement", c.foot_placement, T);
  auto& swing = b.Add<SwingTrajectory>("swing_trajectory", c.swing_height, T);
  auto& trunk = b.Add<TrunkPlanner>("trunk_planner", c.trunk, T);
  auto& wbp = b.Add<WholeBodyPlanner>("whole_body_planner", c.tasks, T);
  auto& kin = b.Add<KinWbc>("kin_wbc", c.tasks, c.kinwbc_max_step, T);
  auto& tqp = b.Add<TorqueQp>("torque_qp", c.torque_qp, T, solver);
  Vector6d limits = model.effort_limits().tail<6>();
  auto& fb = b.Add<JointFeedback>("joint_feedback", c.joint_feedback, limits, T);

  b.Connect(rm.model(), place.model());
  b.Connect(gait.gait(), place.gait());
  b.Connect(gait.gait(), swing.gait());
  b.Connect(place.targets(), swing.targets());
  b.Connect(rm.model(), trunk.model());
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

  b.ExportInput(rm.state(), "state");
  b.ExportInput(fb.state(), "state");
  b.ExportInput(trunk.external_wrench(), "external_wrench");
  b.ExportInput(place.command(), "command");
  b.ExportInput(trunk.command(), "command");
  b.ExportOutput(fb.tau(), "tau");
  b.ExportOutput(tqp.command(), "joint_command");
  b.ExportOutput(trunk.body(), "body");
  b.ExportOutput(gait.gait(), "gait");
  return b.Build();
}

WalkLoop BuildWalkLoop(const WalkOptions& o) {
  WalkLoop loop;
  const double T = o.controller.period_s;
  DiagramBuilder b("walk");
  b.SetBaseStep(0.5e-3);
  PlantConfig pc = o.plant;
  if (pc.initial_joint_positions.size() == 0) pc.initial_joint_positions = BraverNominalStance();
  auto& plant = b.Add<BraverPlant>("plant", pc, T);
  loop.model = std::make_unique<RobotModel>(plant.model());
  auto& controller = b.Add(BuildWalkingController(*loop.model, o.controller, o.qp_solver));
  auto& command = b.Add<Constant<3>>("velocity_command", Eigen::Vector3d(o.speed, o.lateral_speed, 0.0), T);
  auto& disturbance = b.Add<DisturbanceSource>("disturbance", o.disturbances, T);
  auto& telemetry = b.Add<WalkTelemetry>("telemetry", T);
  auto& log = b.Add<LogSink>("log", o.log_period_s, o.duration_s);

  using V6 = Eigen::Matrix<double, 6, 1>;
  b.Connect(plant.state(), controller.GetInput<RobotState>("state"));
  b.Connect(command.GetOutput<Eigen::Vector3d>("y"), controller.GetInput<Eigen::Vector3d>("command"));
  b.Connect(controller.GetOutput<V6>("tau"), plant.tau());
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
  b.Connect(disturbance.wrench(), log.AddChannel<V6>("disturbance", {"dist_fx", "dist_fy", "dist_fz", "dist_tx", "dist_ty", "dist_tz"},
                                                     {"N", "N", "N", "N m", "N m", "N m"}));
  loop.diagram = b.Build();
  loop.plant = &plant;
  loop.log = &log;
  loop.controller = &controller;
  loop.tau = controller.GetOutput<V6>("tau");
  loop.command = controller.GetOutput<JointCommand>("joint_command");
  return loop;
}

}  // namespace braver
