#pragma once
// BaseStateEstimator: the torso's position and velocity (world) from the IMU and leg odometry,
// a linear Kalman filter in the manner of MIT Cheetah's position/velocity estimator; the
// paper's "state estimation combines leg odometry and inertial sensing" (Sec. III, Fig. 2).
// Orientation and angular velocity come from the IMU; joint angles and rates from the encoders.
// Its output replaces the true state at the controller's input.
//
// State x = (p, v, s_0, s_1) (12): torso-origin position and velocity, and the two foot-sphere
// centres, all world.
//   Predict with the IMU:  a = R f + g_world;  p += v dt + a dt^2 / 2;  v += a dt;  s_i held.
//     Q: the accelerometer noise sigma_a as white acceleration noise on (p, v)
//        (sigma_a^2 [dt^4/4, dt^3/2; dt^3/2, dt^2]), and a foot random walk sigma_s^2 dt
//        per foot, multiplied by `untrusted_scale` (1 + (1 - trust) (untrusted_scale - 1)) so
//        that a swing foot follows its kinematics freely.
//   Correct with the legs (per foot i, 7 rows):
//     s_i - p = R r_i(theta)          foot position relative to the torso (kinematics)
//     v = -(omega x R r_i + R J_theta,i theta_dot)   a foot at rest (stance)
//     s_i,z = foot radius             the foot sphere on the ground plane z = 0
//     R: sigma_r^2, sigma_v^2, sigma_h^2, each scaled by (1 + (1 - trust) (untrusted_scale - 1))
//     (the relative-position rows by its square root: kinematics hold in swing too).
//   Contact trust from the gait phase (ContactTrust): 0 in swing, ramping 0 -> 1 over the first
//   and last `trust_window` of the stance phase (touch-down and lift-off), 1 when standing.
// The kinematics come from LegKinematics (the prototype's URDF chain at R and theta): R r_i and
// the foot velocity relative to the torso origin omega x R r_i + R J_theta,i theta_dot, which is
// RobotModel's J_i v at q = (0, R, theta), v = (omega, 0, theta_dot). (The controller's ModelView
// cannot be used: it is computed from this block's output.)
// Per axis: F, H, Q, R and the initial P couple no two world axes (x, y, z), so the filter is
// run as three exact 4-state filters, one per axis a, on (p_a, v_a, s_0,a, s_1,a) with that
// axis's rows (4 on x and y, 6 on z with the foot heights); P is kept per axis (the cross-axis
// terms of the 12 x 12 covariance are zero). The covariance update uses the Joseph form,
// P = (I - K H) P (I - K H)' + K R K', symmetrized.
// First sample: p = (initial_xy, z) with z such that the lower foot touches the ground, v = 0,
// s_i from the kinematics. A non-finite IMU or encoder sample holds the output and freezes the
// filter (health.bad_samples counts them); the next finite sample resumes with one prediction
// step.
//
// Ports:
//   inputs  imu     ImuReading    f (m/s^2, IMU frame), omega_b (rad/s, IMU frame), R (IMU to world)
//           joints  JointReading  q (rad), qd (rad/s), q order
//           gait    GaitState     planned stance and stance progress per leg
//   outputs state   RobotState    q = (p, quaternion of R, theta), v = (R omega_b, v, theta_dot)
//                                 (feedthrough from all inputs)
//           trust   Vector<2>     contact trust per leg used at this sample
//           health  EstimatorHealth
// Parameters (BaseStateEstimatorConfig), see the struct.
#include <string>

#include <Eigen/Core>

#include "systems/model/plant_ports.h"
#include "systems/model/robot_model.h"
#include "systems/estimators/leg_kinematics.h"
#include "systems/estimators/step_cache.h"
#include "systems/common/gait_state.h"
#include "systems/common/robot_dimensions.h"
#include "systems/estimators/estimator_health.h"
#include "systems/estimators/imu_reading.h"
#include "systems/estimators/joint_reading.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

struct BaseStateEstimatorConfig {
  double period_s = 2e-3;               // dt, s
  double gravity = 9.81;                // m/s^2
  double accel_noise = 0.5;             // sigma_a, m/s^2: accelerometer noise and model error
  double foot_drift = 0.01;             // sigma_s, m/sqrt(s): random walk of a stance foot (slip)
  double kinematic_position_noise = 0.005;  // sigma_r, m: leg kinematics (encoders, link lengths)
  double kinematic_velocity_noise = 0.05;   // sigma_v, m/s: foot-at-rest velocity
  double foot_height_noise = 0.005;     // sigma_h, m: ground height under a stance foot
  double untrusted_scale = 1e4;         // variance factor of a foot with trust 0 (swing)
  double trust_window = 0.15;           // fraction of the stance phase at each end with reduced trust
  Eigen::Vector2d initial_xy = Eigen::Vector2d::Zero();  // m, world, torso origin at the start
};

class BaseStateEstimator final : public System {
 public:
  using Vector12 = Eigen::Matrix<double, 12, 1>;

  struct Memory {
    static constexpr const char* kTypeName = "BaseStateEstimator::Memory";
    Vector12 x = Vector12::Zero();  // (p, v, s_0, s_1), m and m/s, world
    // Covariance of axis a's (p_a, v_a, s_0,a, s_1,a).
    Eigen::Matrix4d p[3] = {Eigen::Matrix4d::Identity(), Eigen::Matrix4d::Identity(), Eigen::Matrix4d::Identity()};
    RobotState out;  // the last output
    Eigen::Vector2d trust = Eigen::Vector2d::Zero();
    bool started = false;
    EstimatorHealth health;
  };

  // `prototype` gives the URDF (its leg kinematics; it need not outlive the block).
  BaseStateEstimator(std::string name, const RobotModel& prototype, const BaseStateEstimatorConfig& config = {});
  std::string kind() const override { return "BaseStateEstimator"; }

  InputPort<ImuReading> imu() const { return imu_; }
  InputPort<JointReading> joints() const { return joints_; }
  InputPort<GaitState> gait() const { return gait_; }
  OutputPort<RobotState> state() const { return state_; }
  OutputPort<Eigen::Vector2d> trust() const { return trust_; }
  OutputPort<EstimatorHealth> health() const { return health_; }
  const BaseStateEstimatorConfig& config() const { return config_; }

  void Initialize(Context& ctx) const override;
  void Update(Context& ctx) const override;

 private:
  void Step(const Context& ctx, Memory* next) const;
  // The leg correction of one axis's filter (M rows: 4 on x, y; 6 on z) on its state y and P.
  template <int M>
  void CorrectAxis(int axis, const Eigen::Vector3d rel[2], const Eigen::Vector3d vrel[2], const double scale[2],
                   Eigen::Vector4d* y, Eigen::Matrix4d* p) const;
  // This sample's Step result (computed once per sample, see StepCache).
  const Memory& Current(const Context& ctx) const;
  void CalcState(const Context& ctx, RobotState* out) const;
  void CalcTrust(const Context& ctx, Eigen::Vector2d* out) const;
  void CalcHealth(const Context& ctx, EstimatorHealth* out) const;

  BaseStateEstimatorConfig config_;
  LegKinematics kinematics_;
  double foot_radius_[2] = {0.0, 0.0};
  InputPort<ImuReading> imu_;
  InputPort<JointReading> joints_;
  InputPort<GaitState> gait_;
  OutputPort<RobotState> state_;
  OutputPort<Eigen::Vector2d> trust_;
  OutputPort<EstimatorHealth> health_;
  StateIndex<Memory> memory_;
  StateIndex<StepCache<Memory>> cache_;
};

}  // namespace braver
