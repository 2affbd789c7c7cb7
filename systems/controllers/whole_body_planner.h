#pragma once
// WholeBodyPlanner: the null-space projected whole-body acceleration planner of Sec. III-B
// (eqs. 24-28) with the paper's four prioritized tasks:
//   1. stance feet fixed:   x_ddot^d = 0                                   (J_st, J_st_dot v)
//   2. body orientation:    omega_dot^d = Kp_R e_R + Kd_R (omega^d - omega)   (J = [I3 0])
//   3. CoM position:        c_ddot^d = Kp_c (c^d - c) + Kd_c (c_dot^d - c_dot)  (J_com; J_com_dot v
//                           neglected)
//   4. swing foot:          p_ddot^d + Kp_s (p^d - p) + Kd_s (p_dot^d - p_dot)  (J_sw, J_sw_dot v)
//      with the swing gains scheduled on the commanded horizontal speed |v_d| (body.com_vel):
//        u = clamp((|v_d| - fast_from) / (fast_to - fast_from), 0, 1)
//        Kp_s = kp_swing + u (kp_swing_fast - kp_swing),  Kd_s likewise
//      so every walk commanded at or below fast_from (0.5 m/s) uses kp_swing, kd_swing exactly.
//      Why: a fast swing (steps of 0.4 m in T_sw = 0.18 s, foot speeds above 4 m/s at 0.8 m/s)
//      lags its reference with Kp_s 900 (30 rad/s): measured at 0.8 m/s the foot was 2.7 cm
//      behind (and 5 mm below) when it touched the ground at 87 % of the swing and stopped there,
//      3.5 cm short of its target; landing short speeds the walk up (0.95 m/s at 0.8 commanded),
//      which lengthens the next step: at 0.9 m/s the shortfall grew to 7.8 cm and the walk fell at
//      3.7 s. With 2500 (50 rad/s, critically damped by 100) every 0.1 m/s to 1.0 walked 20 s on
//      Simbody but 1.0 fell on MuJoCo at 4.5 s; with 4000 (63 rad/s, 126) both engines walked 1.0
//      and 1.1 walked on Simbody, 1.2 fell; with the default 6000 (77 rad/s, 155, still well below
//      the 500 Hz rate: omega T = 0.15) both engines walk -1.2 to 1.1 and Simbody 1.2 (README
//      `run walk`; max_torque_ratio <= 0.46 of the 40 N m limit).
// Recursion (eqs. 27-28, dynamically consistent inverses J^{M+} = M^-1 J' (J M^-1 J')^-1):
//   q_ddot_1 = J_1^{M+} (x_ddot_1^d - J_1_dot v),  N_1 = I - J_1^{M+} J_1
//   J_{i|pre} = J_i N_{i-1};  q_ddot_i = q_ddot_{i-1} + J_{i|pre}^{M+} (x_ddot_i^d - J_i_dot v - J_i q_ddot_{i-1})
//   N_i = N_{i-1} (I - J_{i|pre}^{M+} J_{i|pre})
// The commands use damped inverses (finite near singular tasks); the projectors N use truncated
// ones (exact, so a singular lower task cannot disturb higher ones).
// Output q_ddot^d (12). Tasks are filled by small functions (FillTasks), shared with KinWBC.
//
// Ports: inputs model ModelView, gait GaitState, body BodyReference, swing SwingReference;
//        output qdd Vector<12> (rad/s^2 and m/s^2, v order).
#include <string>

#include "systems/controllers/controller_types.h"
#include "systems/controllers/robot_model_block.h"
#include "systems/controllers/task_algebra.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

struct TaskGains {
  Eigen::Vector3d kp_rot{250.0, 250.0, 60.0}, kd_rot{25.0, 25.0, 12.0};     // 1/s^2, 1/s
  Eigen::Vector3d kp_com{0.0, 0.0, 300.0}, kd_com{4.0, 4.0, 30.0};          // 1/s^2, 1/s
  Eigen::Vector3d kp_swing{900.0, 900.0, 900.0}, kd_swing{60.0, 60.0, 60.0};  // 1/s^2, 1/s
  double damping = 1e-3;  // lambda of the damped inverses
  // The swing gains at and above fast_to (m/s of commanded horizontal speed), blended in from
  // fast_from (see the header). fast_from >= 0, fast_to > fast_from.
  Eigen::Vector3d kp_swing_fast{6000.0, 6000.0, 6000.0}, kd_swing_fast{155.0, 155.0, 155.0};  // 1/s^2, 1/s
  double swing_fast_from = 0.5, swing_fast_to = 1.0;  // m/s
};

// The blend u in [0, 1] of the fast swing gains at commanded horizontal speed `speed` (m/s).
double SwingGainBlend(const TaskGains& gains, double speed);
// Throws InputError naming the key unless the schedule's keys are valid (see TaskGains).
void CheckSwingSchedule(const TaskGains& gains);

// The tasks of the hierarchy in priority order (contact first); returns the number of tasks.
// Fills J, J_dot v, the commanded accelerations, the position errors and the task velocities.
int FillTasks(const RobotModel& m, const GaitState& g, const BodyReference& body, const SwingReference& swing,
              const TaskGains& gains, Task tasks[4]);

class WholeBodyPlanner final : public System {
 public:
  WholeBodyPlanner(std::string name, const TaskGains& gains, double period_s);
  std::string kind() const override { return "WholeBodyPlanner"; }
  InputPort<ModelView> model() const { return model_; }
  InputPort<GaitState> gait() const { return gait_; }
  InputPort<BodyReference> body() const { return body_; }
  InputPort<SwingReference> swing() const { return swing_; }
  OutputPort<Vector12d> qdd() const { return qdd_; }

 private:
  void CalcQdd(const Context& ctx, Vector12d* out) const;
  TaskGains gains_;
  InputPort<ModelView> model_;
  InputPort<GaitState> gait_;
  InputPort<BodyReference> body_;
  InputPort<SwingReference> swing_;
  OutputPort<Vector12d> qdd_;
};

}  // namespace braver
