#include "systems/controllers/register_controller_blocks.h"

#include "systems/model/robot_model.h"
#include "systems/model/urdf_model.h"
#include "solvers/ipopt_qp_solver.h"
#include "systems/controllers/command_rate_limiter.h"
#include "systems/controllers/controller_params.h"
#include "systems/controllers/foot_placement.h"
#include "systems/controllers/gait_scheduler.h"
#include "systems/controllers/ground_estimator.h"
#include "systems/controllers/joint_feedback.h"
#include "systems/controllers/kin_wbc.h"
#include "systems/controllers/robot_model_block.h"
#include "systems/controllers/slip_detector.h"
#include "systems/controllers/swing_trajectory.h"
#include "systems/controllers/torque_qp.h"
#include "systems/controllers/trunk_planner.h"
#include "systems/controllers/whole_body_planner.h"

namespace braver {
namespace {

double Period(const Params& p) { return p.GetDouble("period", 0.002); }
std::string Urdf(const Params& p) { return p.GetString("urdf", UrdfModel::BraverUrdfPath()); }

template <class Config, class Make>
BlockRegistry::Factory WithConfig(Make make) {
  return [make](const std::string& name, const Params& p) -> std::unique_ptr<System> {
    Config c;
    ReadParams(p, &c);
    return make(name, p, c);
  };
}

}  // namespace

void RegisterControllerBlocks(BlockRegistry& r) {
  r.Register("RobotModel", "the controller's robot model (M, h, J, CoM) updated once per tick from the state",
             [](const std::string& name, const Params& p) -> std::unique_ptr<System> {
               return std::make_unique<RobotModelBlock>(name, Urdf(p), Period(p));
             });
  r.Register("GaitScheduler", "walking gait: phase and planned contact per leg (T 0.4 s, duty 0.55)",
             WithConfig<GaitConfig>([](const std::string& n, const Params& p, const GaitConfig& c) {
               return std::make_unique<GaitScheduler>(n, c, Period(p));
             }));
  r.Register("CommandRateLimiter", "acceleration limit on the commanded vx, vy (m/s^2; yaw rate passes)",
             WithConfig<CommandLimitConfig>([](const std::string& n, const Params& p, const CommandLimitConfig& c) {
               return std::make_unique<CommandRateLimiter>(n, c, Period(p));
             }));
  r.Register("FootPlacement", "touch-down targets: Raibert + capture point + integral term",
             WithConfig<FootPlacementConfig>([](const std::string& n, const Params& p, const FootPlacementConfig& c) {
               return std::make_unique<FootPlacement>(n, c, Period(p));
             }));
  r.Register("GroundEstimator", "the ground plane under the robot from the stance feet's footholds (ridge fit)",
             WithConfig<GroundEstimatorConfig>([](const std::string& n, const Params& p, const GroundEstimatorConfig& c) {
               return std::make_unique<GroundEstimator>(n, c, Period(p));
             }));
  r.Register("SlipDetector", "a sliding stance foot in the first steps latches the slippery-ground level (narrower steps)",
             WithConfig<SlipDetectorConfig>([](const std::string& n, const Params& p, const SlipDetectorConfig& c) {
               return std::make_unique<SlipDetector>(n, c, Period(p));
             }));
  r.Register("SwingTrajectory", "quintic swing-foot reference from lift-off to touch-down",
             [](const std::string& name, const Params& p) -> std::unique_ptr<System> {
               SwingLeadConfig lead;
               ReadParams(p, &lead);
               return std::make_unique<SwingTrajectory>(name, p.GetDouble("lift_height", 0.05), Period(p), lead);
             });
  r.Register("TrunkPlanner", "CoM wrench with disturbance compensation and force distribution QP (eqs. 19-23)",
             WithConfig<TrunkPlannerConfig>([](const std::string& n, const Params& p, const TrunkPlannerConfig& c) {
               return std::make_unique<TrunkPlanner>(n, c, Period(p));
             }));
  r.Register("WholeBodyPlanner", "null-space prioritized accelerations q_ddot^d (eqs. 24-28)",
             WithConfig<TaskGains>([](const std::string& n, const Params& p, const TaskGains& c) {
               return std::make_unique<WholeBodyPlanner>(n, c, Period(p));
             }));
  r.Register("KinWBC", "joint references q^d, q_dot^d by prioritized kinematics (eq. 31)",
             WithConfig<TaskGains>([](const std::string& n, const Params& p, const TaskGains& c) {
               return std::make_unique<KinWbc>(n, c, p.GetDouble("max_step", 0.3), Period(p));
             }));
  r.Register("TorqueQP", "torque optimization with relaxed contact and swing constraints (eq. 29)",
             WithConfig<TorqueQpConfig>([](const std::string& n, const Params& p, const TorqueQpConfig& c) {
               const std::string solver = p.GetString("solver", "dense");
               TorqueQp::SolverFactory make;
               if (solver == "ipopt") {
                 make = [] { return std::make_unique<IpoptQpSolver>(); };
               } else if (solver != "dense") {
                 p.Fail("solver", "must be dense or ipopt, got '" + solver + "'");
               }
               return std::make_unique<TorqueQp>(n, c, Period(p), make);
             }));
  r.Register("JointFeedback", "tau* = tau_cmd + Kp (q^d - q) + Kd (q_dot^d - q_dot), saturated (eqs. 30-31)",
             WithConfig<JointFeedbackConfig>([](const std::string& n, const Params& p, const JointFeedbackConfig& c) {
               const RobotModel model(Urdf(p));
               return std::make_unique<JointFeedback>(n, c, Vector6d(model.effort_limits().tail<6>()), Period(p));
             }));
}

}  // namespace braver
