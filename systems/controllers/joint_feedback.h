#pragma once
// JointFeedback: the joint-level output stage of eqs. 30-31,
//   tau* = tau^cmd + Kp^f (q^d - q) + Kd^f (q_dot^d - q_dot),  tau_min <= tau* <= tau_max,
// with per-leg gains for stance and swing legs (a stance leg is mostly torque controlled, a
// swing leg mostly position controlled) and the joint effort limits of the URDF. Non-finite
// inputs never reach the output: the last finite tau* is held and counted.
//
// Chatter guard (actuator delay). The swing leg is light and its PD loop stiff: a delay of a few
// samples between the controller and the drives (2-3 ticks, 4-6 ms) turns that loop into an
// oscillator (~80 Hz, a 6-sample period) that tips the robot within 0.2 s of its first lift-off.
// The guard watches the joint rates it reads: per joint j, with the second difference of the
// rate over three samples
//   d_k = qd_j,k - 2 qd_j,(k-1) + qd_j,(k-2)                         (rad/s)
// and its low-passed power  E_j,k = E_j,(k-1) + (d_k^2 - E_j,(k-1)) dt / (chatter_tau + dt)
// ((rad/s)^2), max_j E_j over the joints of the legs the gait has in swing above
// chatter_threshold during the first chatter_arm_s of the run latches the soft gains: chatter_scale x kp_swing, kd_swing and chatter_kd_stance_scale x
// kd_stance (a stance leg rings on after a delayed touch-down). The first steps are where a delay
// shows; a loop that passed them has its margin, and the guard is then disarmed so that a later
// push's impact (E 68 after a 70 N lateral push, ringing out) cannot soften it. Measured
// 2026-12-15 (10 s walks): the first 2.5 s of the nominal walk, the 7 kg cart, the box, 1.1 m/s
// forward and backward, a 0.5 m/s lateral walk, encoder noise 0.002 rad and contact stiffness x3
// peak at E <= 12.7 and never latch (their logs bit for bit those without the guard); 2 and 3
// ticks of delay reach 20 within 0.1 s of the first lift-off; with the soft gains 2 ticks walk
// 20 s at 0.05 and 0.3 m/s on every state (3 ticks: below; swing x0.2 from the first latch lets a
// foot scuff at the first lift-off under a 10 N lateral load from t = 0, which latches the guard
// too (E 4700), tilt the robot by 0.5 rad). Impacts that latch it: friction 0.5's stick-slip, the
// -10 N lateral start; both walk on with the soft gains.
// Only swing legs latch it: the delay's oscillation is the swing leg's (its knee, 0.07-0.1 s
// after the first lift-off, E 20-30 on the lifted leg and < 3 on the stance leg), while a
// touch-down impact rings in the leg entering stance (a 5 deg slope to the right on the Mahony
// attitude: the left knee E 20-28 at its first touch-down, 0.68 s, the right leg < 1), and the
// soft gains latched there tipped that walk at 1.05 s (measured 2026-12-15 on 2 s logs).
// Persistent chatter: if the swing power stays above the threshold for more than
// chatter_persist_s in all (inside the window), the swing gains drop further, to chatter_scale_2 x
// (3 ticks of delay, 6 ms: the soft gains alone left 0.3 m/s diverging or falling at 0.63-0.71 s
// on every set-up; with this it walks 20 s on all three). A scuff's impact (the -10 N lateral
// start: 18 ms above) stays at the soft gains. Measured 2026-12-15, 20 s `run walk` logs.
// chatter_threshold 0: no guard.
//
// Ports: inputs command JointCommand (tau^cmd), reference JointReference (q^d, q_dot^d),
//        state RobotState (q, q_dot), gait GaitState; output tau Vector<6> (N m).
#include <string>

#include "systems/controllers/controller_types.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

struct JointFeedbackConfig {
  Eigen::Vector3d kp_stance{20.0, 20.0, 20.0};  // N m/rad (abad, hip, knee)
  Eigen::Vector3d kd_stance{0.8, 0.8, 0.8};     // N m s/rad
  Eigen::Vector3d kp_swing{60.0, 60.0, 60.0};
  // N m s/rad. Low on purpose: a swing foot that meets the ground early is pinned by the stiff
  // contact, and with 1.5 the sampled D term (2 ms) chattered at +-40 N m between ticks and
  // bounced the robot into the air after large push-recovery steps.
  Eigen::Vector3d kd_swing{0.5, 0.5, 0.5};
  double chatter_threshold = 20.0;       // (rad/s)^2, on E above; 0: off
  double chatter_tau = 0.04;             // s, low pass of d^2
  double chatter_arm_s = 2.5;            // s, the guard watches the first this of the run
  double chatter_scale = 0.35;           // swing gains' factor once chattering (0-2 ticks of delay walk)
  double chatter_kd_stance_scale = 0.35; // the stance kd's factor once chattering
  double chatter_scale_2 = 0.2;          // swing gains' factor when the chatter persists (3 ticks)
  double chatter_persist_s = 0.03;       // s above the threshold that makes it persistent
};

class JointFeedback final : public System {
 public:
  JointFeedback(std::string name, const JointFeedbackConfig& config, const Vector6d& effort_limits, double period_s);
  std::string kind() const override { return "JointFeedback"; }
  InputPort<JointCommand> command() const { return command_; }
  InputPort<JointReference> reference() const { return reference_; }
  InputPort<RobotState> state() const { return state_; }
  InputPort<GaitState> gait() const { return gait_; }
  OutputPort<Vector6d> tau() const { return tau_; }
  OutputPort<double> faults() const { return faults_; }
  OutputPort<double> chatter() const { return chatter_; }  // max_j E_j ((rad/s)^2)
  void Update(Context& ctx) const override;

 private:
  struct Memory {
    Vector6d last = Vector6d::Zero();
    double faults = 0;
    Vector6d qd1 = Vector6d::Zero(), qd2 = Vector6d::Zero();  // the last two finite joint rates
    int rates_seen = 0;                                        // finite rates so far (up to 2)
    Vector6d power = Vector6d::Zero();                         // E_j
    int level = 0;                                             // 0 full gains, 1 soft, 2 softer (latched)
    double above_s = 0.0;                                      // s the swing power has been above the threshold
    double t = 0.0;                                            // s since the first sample
  };
  void CalcTau(const Context& ctx, Vector6d* out) const;
  void CalcFaults(const Context& ctx, double* out) const;
  void CalcChatter(const Context& ctx, double* out) const { *out = ctx.state(memory_).power.maxCoeff(); }

  JointFeedbackConfig config_;
  Vector6d limits_;
  double period_ = 0.0;
  InputPort<JointCommand> command_;
  InputPort<JointReference> reference_;
  InputPort<RobotState> state_;
  InputPort<GaitState> gait_;
  OutputPort<Vector6d> tau_;
  OutputPort<double> faults_;
  OutputPort<double> chatter_;
  StateIndex<Memory> memory_;
};

}  // namespace braver
