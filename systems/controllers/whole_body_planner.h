#pragma once
// WholeBodyPlanner: the null-space projected whole-body acceleration planner of Sec. III-B
// (eqs. 24-28) with the paper's four prioritized tasks:
//   1. stance feet fixed:   x_ddot^d = 0                                   (J_st, J_st_dot v)
//   2. body orientation:    omega_dot^d = Kp_R e_R + Kd_R (omega^d - omega)   (J = [I3 0])
//   3. CoM position:        c_ddot^d = Kp_c (c^d - c) + Kd_c (c_dot^d - c_dot)  (J_com; J_com_dot v
//                           neglected)
//   4. swing foot:          p_ddot^d + Kp_s (p^d - p) + Kd_s (p_dot^d - p_dot)  (J_sw, J_sw_dot v)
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
};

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
