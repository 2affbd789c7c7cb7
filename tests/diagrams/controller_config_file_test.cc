#include "diagrams/controller_config_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::string& text) {
  ControllerConfig c;
  try {
    LoadControllerConfigText(text, "c.yaml", &c);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ControllerConfigFile, ShippedFileEqualsTheCppDefaults) {
  ControllerConfig defaults, loaded;
  loaded.trunk.q2 = -1;  // make sure the file really sets things
  loaded.gait.duty = 0.9;
  LoadControllerConfig(DefaultControllerConfigPath(), &loaded);
  EXPECT_EQ(loaded.period_s, defaults.period_s);
  EXPECT_EQ(loaded.swing_height, defaults.swing_height);
  EXPECT_EQ(loaded.command_limit.accel, defaults.command_limit.accel);
  EXPECT_EQ(loaded.command_limit.step_max, defaults.command_limit.step_max);
  EXPECT_EQ(loaded.swing_lead.lead_min, defaults.swing_lead.lead_min);
  EXPECT_EQ(loaded.swing_lead.lead_from, defaults.swing_lead.lead_from);
  EXPECT_EQ(loaded.swing_lead.lead_to, defaults.swing_lead.lead_to);
  EXPECT_EQ(loaded.kinwbc_max_step, defaults.kinwbc_max_step);
  EXPECT_EQ(loaded.gait.cycle_s, defaults.gait.cycle_s);
  EXPECT_EQ(loaded.gait.duty, defaults.gait.duty);
  EXPECT_EQ(loaded.gait.start_s, defaults.gait.start_s);
  EXPECT_EQ(loaded.gait.load_force, defaults.gait.load_force);
  EXPECT_EQ(loaded.gait.load_start_s, defaults.gait.load_start_s);
  EXPECT_EQ(loaded.gait.first_leg, defaults.gait.first_leg);
  const auto& a = loaded.foot_placement;
  const auto& b = defaults.foot_placement;
  EXPECT_EQ(a.k_v, b.k_v);
  EXPECT_EQ(a.k_i, b.k_i);
  EXPECT_EQ(a.max_integral, b.max_integral);
  EXPECT_EQ(a.integral_band, b.integral_band);
  EXPECT_EQ(a.lateral_offset, b.lateral_offset);
  EXPECT_EQ(a.min_width, b.min_width);
  EXPECT_EQ(a.max_width, b.max_width);
  EXPECT_EQ(a.max_step, b.max_step);
  EXPECT_EQ(a.freeze_after, b.freeze_after);
  EXPECT_EQ(a.foot_radius, b.foot_radius);
  EXPECT_EQ(a.touchdown_z, b.touchdown_z);
  EXPECT_EQ(a.lip_prediction, b.lip_prediction);
  EXPECT_EQ(a.k_y, b.k_y);
  EXPECT_EQ(a.k_ext, b.k_ext);
  EXPECT_EQ(a.ext_tau, b.ext_tau);
  EXPECT_EQ(a.ext_transient, b.ext_transient);
  EXPECT_EQ(a.ext_shift_max, b.ext_shift_max);
  EXPECT_EQ(loaded.trunk.com_height, defaults.trunk.com_height);
  EXPECT_EQ(loaded.trunk.kp_com, defaults.trunk.kp_com);
  EXPECT_EQ(loaded.trunk.kd_com, defaults.trunk.kd_com);
  EXPECT_EQ(loaded.trunk.kp_rot, defaults.trunk.kp_rot);
  EXPECT_EQ(loaded.trunk.kd_rot, defaults.trunk.kd_rot);
  EXPECT_EQ(loaded.trunk.q1, defaults.trunk.q1);
  EXPECT_EQ(loaded.trunk.q2, defaults.trunk.q2);
  EXPECT_EQ(loaded.trunk.mu, defaults.trunk.mu);
  EXPECT_EQ(loaded.trunk.fz_min, defaults.trunk.fz_min);
  EXPECT_EQ(loaded.trunk.fz_max, defaults.trunk.fz_max);
  EXPECT_EQ(loaded.trunk.ramp, defaults.trunk.ramp);
  EXPECT_EQ(loaded.trunk.sway.shift, defaults.trunk.sway.shift);
  EXPECT_EQ(loaded.trunk.sway.speed, defaults.trunk.sway.speed);
  EXPECT_EQ(loaded.trunk.sway.duration_s, defaults.trunk.sway.duration_s);
  EXPECT_EQ(loaded.trunk.sway.kp, defaults.trunk.sway.kp);
  EXPECT_EQ(loaded.trunk.sway.kd, defaults.trunk.sway.kd);
  EXPECT_EQ(loaded.tasks.kp_rot, defaults.tasks.kp_rot);
  EXPECT_EQ(loaded.tasks.kd_rot, defaults.tasks.kd_rot);
  EXPECT_EQ(loaded.tasks.kp_com, defaults.tasks.kp_com);
  EXPECT_EQ(loaded.tasks.kd_com, defaults.tasks.kd_com);
  EXPECT_EQ(loaded.tasks.kp_swing, defaults.tasks.kp_swing);
  EXPECT_EQ(loaded.tasks.kd_swing, defaults.tasks.kd_swing);
  EXPECT_EQ(loaded.tasks.damping, defaults.tasks.damping);
  EXPECT_EQ(loaded.tasks.kp_swing_fast, defaults.tasks.kp_swing_fast);
  EXPECT_EQ(loaded.tasks.kd_swing_fast, defaults.tasks.kd_swing_fast);
  EXPECT_EQ(loaded.tasks.swing_fast_from, defaults.tasks.swing_fast_from);
  EXPECT_EQ(loaded.tasks.swing_fast_to, defaults.tasks.swing_fast_to);
  EXPECT_EQ(loaded.torque_qp.w1, defaults.torque_qp.w1);
  EXPECT_EQ(loaded.torque_qp.w2, defaults.torque_qp.w2);
  EXPECT_EQ(loaded.torque_qp.w_force, defaults.torque_qp.w_force);
  EXPECT_EQ(loaded.torque_qp.w_eps, defaults.torque_qp.w_eps);
  EXPECT_EQ(loaded.torque_qp.w_eta, defaults.torque_qp.w_eta);
  EXPECT_EQ(loaded.torque_qp.mu, defaults.torque_qp.mu);
  EXPECT_EQ(loaded.torque_qp.fz_max, defaults.torque_qp.fz_max);
  EXPECT_EQ(loaded.joint_feedback.kp_stance, defaults.joint_feedback.kp_stance);
  EXPECT_EQ(loaded.joint_feedback.kd_stance, defaults.joint_feedback.kd_stance);
  EXPECT_EQ(loaded.joint_feedback.kp_swing, defaults.joint_feedback.kp_swing);
  EXPECT_EQ(loaded.joint_feedback.kd_swing, defaults.joint_feedback.kd_swing);
}

TEST(ControllerConfigFile, UnknownKeysAndWrongTypesAreNamed) {
  EXPECT_THAT(ErrorOf("gait: {cycle: 0.4}\n"), HasSubstr("c.yaml:1, section 'gait': unknown parameter 'cycle'"));
  EXPECT_THAT(ErrorOf("trunk: {kp_com: [1, 2]}\n"), HasSubstr("parameter 'kp_com' must be a number or a list of 3 numbers"));
  EXPECT_THAT(ErrorOf("swing_height: high\n"), HasSubstr("parameter 'swing_height' must be a number, got 'high'"));
  EXPECT_THAT(ErrorOf("gaits: {}\n"), HasSubstr("unknown parameter 'gaits'"));
  EXPECT_THAT(ErrorOf("gait: 3\n"), HasSubstr("'gait' must be a map"));
  EXPECT_THAT(ErrorOf("gait: [\n"), HasSubstr("YAML error"));
  ControllerConfig c;
  EXPECT_THROW(LoadControllerConfig("/nonexistent.yaml", &c), InputError);
}

// A value out of range is reported at load, naming the file and the key (not later by the block
// that receives it, e.g. "plant 'plant': period must be > 0 s").
TEST(ControllerConfigFile, OutOfRangeValuesNameTheFileAndTheKey) {
  EXPECT_THAT(ErrorOf("period_s: 0\n"), HasSubstr("c.yaml: period_s must be in (0, 0.1] s"));
  EXPECT_THAT(ErrorOf("period_s: 0.0013\n"), HasSubstr("c.yaml: period_s must be an integer multiple of the 0.5 ms base step, got 0.0013"));
  EXPECT_THAT(ErrorOf("gait: {cycle_s: -1}\n"), HasSubstr("c.yaml: section 'gait': gait: cycle_s must be > 0 s"));
  EXPECT_THAT(ErrorOf("gait: {duty: 0.4}\n"), HasSubstr("c.yaml: section 'gait': gait: duty must be in (0.5, 1)"));
  EXPECT_THAT(ErrorOf("foot_placement: {max_step: 0}\n"), HasSubstr("c.yaml: section 'foot_placement': foot placement: max_step"));
  EXPECT_THAT(ErrorOf("trunk: {mu: 0}\n"), HasSubstr("c.yaml: section 'trunk': trunk planner: need mu > 0"));
  EXPECT_THAT(ErrorOf("trunk: {kp_com: [1, -2, 3]}\n"), HasSubstr("c.yaml: trunk: kp_com must be >= 0, got -2 (entry 1)"));
  EXPECT_THAT(ErrorOf("swing_height: 0.5\n"), HasSubstr("c.yaml: swing_height: swing trajectory: lift height must be in [0, 0.3) m"));
  EXPECT_THAT(ErrorOf("kinwbc_max_step: 0\n"), HasSubstr("c.yaml: kinwbc_max_step: KinWBC: max_step must be > 0 rad"));
  EXPECT_THAT(ErrorOf("tasks: {damping: 0}\n"), HasSubstr("c.yaml: tasks: damping must be > 0, got 0"));
  EXPECT_THAT(ErrorOf("tasks: {swing_fast_to: 0.4}\n"), HasSubstr("c.yaml: tasks: swing_fast_to must be finite and > swing_fast_from (0.5 m/s), got 0.4"));
  EXPECT_THAT(ErrorOf("tasks: {kd_swing_fast: [100, -1, 100]}\n"), HasSubstr("c.yaml: tasks: kd_swing_fast must be finite and >= 0 (1/s), got -1 (entry 1)"));
  EXPECT_THAT(ErrorOf("torque_qp: {w_eps: -1}\n"), HasSubstr("c.yaml: torque_qp: w_eps must be > 0, got -1"));
  EXPECT_THAT(ErrorOf("torque_qp: {w2: 0}\n"), HasSubstr("c.yaml: torque_qp: w2 must be > 0, got 0 (entry 0)"));
  EXPECT_THAT(ErrorOf("joint_feedback: {kd_swing: -0.5}\n"), HasSubstr("c.yaml: joint_feedback: kd_swing must be >= 0"));
  EXPECT_THAT(ErrorOf("period_s: .nan\n"), HasSubstr("c.yaml: parameter 'period_s' must be finite"));
  // The shipped values pass.
  EXPECT_EQ(ErrorOf("period_s: 0.004\n"), "(no error)");
}

TEST(ControllerConfigFile, PartialFilesOverrideOnlyTheirKeys) {
  ControllerConfig c;
  LoadControllerConfigText("foot_placement: {k_v: 0.2}\n", "c.yaml", &c);
  EXPECT_EQ(c.foot_placement.k_v, 0.2);
  EXPECT_EQ(c.foot_placement.k_i, ControllerConfig{}.foot_placement.k_i);
}

}  // namespace
}  // namespace braver
