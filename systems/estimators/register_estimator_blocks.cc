#include "systems/estimators/register_estimator_blocks.h"

#include <memory>

#include "systems/model/urdf_model.h"
#include "systems/estimators/angular_acceleration_kf.h"
#include "systems/estimators/base_state_estimator.h"
#include "systems/estimators/com_force_estimator.h"
#include "systems/estimators/com_torque_estimator.h"
#include "systems/estimators/estimator_health.h"
#include "systems/estimators/interaction_force_estimator.h"
#include "systems/estimators/mahony_filter.h"
#include "systems/estimators/momentum_observer.h"
#include "systems/estimators/wrench_mux.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

// Constructs B; a parameter error from its constructor gets the spec location in front.
template <class B, class... A>
std::unique_ptr<System> Construct(const Params& p, A&&... args) {
  try {
    return std::make_unique<B>(std::forward<A>(args)...);
  } catch (const InputError& e) {
    throw InputError(p.where() + ": " + e.what());
  }
}

}  // namespace

void RegisterEstimatorBlocks(BlockRegistry& r) {
  r.RegisterLogType<EstimatorHealth>("EstimatorHealth");
  r.Register("InteractionForceEstimator",
             "ground reaction forces from joint torques and motion: GM observer on the joint rows, (S J')^-1 (eqs. 2-7)",
             [](const std::string& name, const Params& p) {
               InteractionForceEstimatorConfig c;
               c.period_s = p.GetDouble("period", c.period_s);
               c.cutoff_hz = p.GetDouble("cutoff_hz", c.cutoff_hz);
               c.max_condition = p.GetDouble("max_condition", c.max_condition);
               c.contact_threshold = p.GetDouble("contact_threshold", c.contact_threshold);
               c.at_contact_point = p.GetBool("at_contact_point", c.at_contact_point);
               const std::string contact = p.GetString("contact", "planned_or_loaded");
               if (contact == "planned") {
                 c.contact = ContactPolicy::kPlanned;
               } else if (contact == "planned_or_loaded") {
                 c.contact = ContactPolicy::kPlannedOrLoaded;
               } else if (contact == "all_legs") {
                 c.contact = ContactPolicy::kAllLegs;
               } else {
                 p.Fail("contact", "must be planned, planned_or_loaded or all_legs, got '" + contact + "'");
               }
               return Construct<InteractionForceEstimator>(p, name, c);
             });
  r.Register("ComForceEstimator", "external force at the CoM from the IMU acceleration (eqs. 8, 10)",
             [](const std::string& name, const Params& p) {
               ComForceEstimatorConfig c;
               c.period_s = p.GetDouble("period", c.period_s);
               c.cutoff_hz = p.GetDouble("cutoff_hz", c.cutoff_hz);
               c.leg_motion_correction = p.GetBool("leg_motion_correction", c.leg_motion_correction);
               c.gravity = p.GetDouble("gravity", c.gravity);
               return Construct<ComForceEstimator>(p, name, c);
             });
  r.Register("AngularAccelerationKf", "Kalman filter on (phi, omega, omega_dot) from the IMU (eqs. 11-16)",
             [](const std::string& name, const Params& p) {
               AngularAccelerationKfConfig c;
               c.period_s = p.GetDouble("period", c.period_s);
               c.max_angular_jerk = p.GetDouble("max_angular_jerk", c.max_angular_jerk);
               c.attitude_noise = p.GetDouble("attitude_noise", c.attitude_noise);
               c.gyro_noise = p.GetDouble("gyro_noise", c.gyro_noise);
               c.phi_process_noise = p.GetDouble("phi_process_noise", c.phi_process_noise);
               c.omega_process_noise = p.GetDouble("omega_process_noise", c.omega_process_noise);
               c.omega_dot_process_noise = p.GetDouble("omega_dot_process_noise", c.omega_dot_process_noise);
               c.initial_omega_dot_stddev = p.GetDouble("initial_omega_dot_stddev", c.initial_omega_dot_stddev);
               return Construct<AngularAccelerationKf>(p, name, c);
             });
  r.Register("ComTorqueEstimator", "external torque about the CoM from d/dt(I omega) and the foot forces (eqs. 9, 17)",
             [](const std::string& name, const Params& p) {
               ComTorqueEstimatorConfig c;
               c.period_s = p.GetDouble("period", c.period_s);
               c.cutoff_hz = p.GetDouble("cutoff_hz", c.cutoff_hz);
               c.leg_motion_correction = p.GetBool("leg_motion_correction", c.leg_motion_correction);
               return Construct<ComTorqueEstimator>(p, name, c);
             });
  r.Register("MomentumObserver", "GM baseline: first-order centroidal momentum observer of the CoM wrench",
             [](const std::string& name, const Params& p) {
               MomentumObserverConfig c;
               c.period_s = p.GetDouble("period", c.period_s);
               c.cutoff_hz = p.GetDouble("cutoff_hz", c.cutoff_hz);
               c.angular_cutoff_hz = p.GetDouble("angular_cutoff_hz", c.angular_cutoff_hz);
               c.gravity = p.GetDouble("gravity", c.gravity);
               c.exact_discrete_pole = p.GetBool("exact_discrete_pole", c.exact_discrete_pole);
               return Construct<MomentumObserver>(p, name, c);
             });
  r.Register("WrenchMux", "joins force and torque into a wrench [f; tau]", [](const std::string& name, const Params& p) {
    return Construct<WrenchMux>(p, name, p.GetDouble("period", 0.0));
  });
  r.Register("BaseStateEstimator", "torso position and velocity from the IMU and leg odometry (a Kalman filter per axis)",
             [](const std::string& name, const Params& p) {
               BaseStateEstimatorConfig c;
               c.period_s = p.GetDouble("period", c.period_s);
               c.gravity = p.GetDouble("gravity", c.gravity);
               c.accel_noise = p.GetDouble("accel_noise", c.accel_noise);
               c.foot_drift = p.GetDouble("foot_drift", c.foot_drift);
               c.kinematic_position_noise = p.GetDouble("kinematic_position_noise", c.kinematic_position_noise);
               c.kinematic_velocity_noise = p.GetDouble("kinematic_velocity_noise", c.kinematic_velocity_noise);
               c.foot_height_noise = p.GetDouble("foot_height_noise", c.foot_height_noise);
               c.untrusted_scale = p.GetDouble("untrusted_scale", c.untrusted_scale);
               c.trust_window = p.GetDouble("trust_window", c.trust_window);
               const RobotModel model(UrdfModel::FromFile(p.GetString("urdf", UrdfModel::BraverUrdfPath())));
               return Construct<BaseStateEstimator>(p, name, model, c);
             });
  r.Register("MahonyFilter", "the IMU's attitude and gyro bias from its gyro and accelerometer (Mahony's complementary filter)",
             [](const std::string& name, const Params& p) {
               MahonyFilterConfig c;
               c.period_s = p.GetDouble("period", c.period_s);
               c.kp = p.GetDouble("kp", c.kp);
               c.ki = p.GetDouble("ki", c.ki);
               c.accel_gate = p.GetDouble("accel_gate", c.accel_gate);
               c.align_window_s = p.GetDouble("align_window", c.align_window_s);
               c.window_s = p.GetDouble("window", c.window_s);
               c.gravity = p.GetDouble("gravity", c.gravity);
               return Construct<MahonyFilter>(p, name, c);
             });
}

void RegisterObserverBlocks(BlockRegistry& r, const ObserverRegistry& observers) {
  for (const ObserverEntry& e : observers.entries()) {
    std::string summary = "observer '" + e.name + "': " + e.summary;
    for (const auto& param : e.params) summary += "; " + param.name + " (" + param.unit + ", " + param.Range() + ")";
    r.Register(e.BlockType(), summary, [&e, &observers](const std::string& name, const Params& p) -> std::unique_ptr<System> {
      ObserverSetup s;
      s.period_s = p.GetDouble("period", s.period_s);
      s.gait_cycle_s = p.GetDouble("gait_cycle", s.gait_cycle_s);
      s.gyro_noise_stddev = p.GetDouble("gyro_noise", s.gyro_noise_stddev);
      s.moving_average = p.GetBool("moving_average", s.moving_average);
      std::vector<double> values;
      for (const auto& param : e.params) {
        values.push_back(p.GetDouble(param.name, param.default_value));
        param.Check(values.back(), p.where());
      }
      const ObserverChoice c = ObserverRegistry::Choose(e, std::move(values), e.BlockType());
      try {
        return observers.Build(c, s, name);  // named as in the spec, not by its log name
      } catch (const InputError& err) {
        throw InputError(p.where() + ": " + err.what());
      }
    });
  }
}

}  // namespace braver
