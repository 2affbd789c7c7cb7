#include "systems/controllers/controller_params.h"

namespace braver {
namespace {

template <int N>
void Vec(const Params& p, const std::string& key, Eigen::Matrix<double, N, 1>* v) {
  if (p.Has(key)) *v = p.GetVector(key, N);
}
void Num(const Params& p, const std::string& key, double* v) { *v = p.GetDouble(key, *v); }

}  // namespace

void ReadParams(const Params& p, GaitConfig* c) {
  Num(p, "cycle_s", &c->cycle_s);
  Num(p, "duty", &c->duty);
  Num(p, "start_s", &c->start_s);
  c->first_leg = p.GetInt("first_leg", c->first_leg);
  Num(p, "load_force", &c->load_force);
  Num(p, "load_start_s", &c->load_start_s);
}

void ReadParams(const Params& p, CommandLimitConfig* c) {
  Num(p, "accel", &c->accel);
  Num(p, "step_max", &c->step_max);
}

void ReadParams(const Params& p, FootPlacementConfig* c) {
  for (auto [k, v] : {std::pair{"k_v", &c->k_v}, {"k_i", &c->k_i}, {"max_integral", &c->max_integral}, {"integral_band", &c->integral_band},
                      {"lateral_offset", &c->lateral_offset}, {"min_width", &c->min_width}, {"max_width", &c->max_width}, {"max_width_slip", &c->max_width_slip},
                      {"max_step", &c->max_step}, {"freeze_after", &c->freeze_after}, {"foot_radius", &c->foot_radius},
                      {"touchdown_z", &c->touchdown_z}, {"k_y", &c->k_y}, {"k_ext", &c->k_ext}, {"ext_tau", &c->ext_tau},
                      {"ext_transient", &c->ext_transient}, {"ext_shift_max", &c->ext_shift_max}}) {
    Num(p, k, v);
  }
  c->lip_prediction = p.GetBool("lip_prediction", c->lip_prediction);
}

void ReadParams(const Params& p, SwingLeadConfig* c) {
  for (auto [k, v] : {std::pair{"lead_min", &c->lead_min}, {"lead_from", &c->lead_from}, {"lead_to", &c->lead_to}}) Num(p, k, v);
}

void ReadParams(const Params& p, TrunkPlannerConfig* c) {
  Num(p, "com_height", &c->com_height);
  Vec(p, "kp_com", &c->kp_com);
  Vec(p, "kd_com", &c->kd_com);
  Vec(p, "kp_rot", &c->kp_rot);
  Vec(p, "kd_rot", &c->kd_rot);
  Vec(p, "q1", &c->q1);
  for (auto [k, v] : {std::pair{"q2", &c->q2}, {"mu", &c->mu}, {"fz_min", &c->fz_min}, {"fz_max", &c->fz_max}, {"ramp", &c->ramp},
                      {"sway_shift", &c->sway.shift}, {"sway_speed", &c->sway.speed}, {"sway_s", &c->sway.duration_s},
                      {"kp_sway", &c->sway.kp}, {"kd_sway", &c->sway.kd}}) {
    Num(p, k, v);
  }
}

void ReadParams(const Params& p, GroundEstimatorConfig* c) {
  c->footholds = p.GetInt("footholds", c->footholds);
  for (auto [k, v] : {std::pair{"regularization", &c->regularization}, {"max_gradient", &c->max_gradient}, {"record_at", &c->record_at},
                      {"still_speed", &c->still_speed}, {"tau", &c->tau},
                      {"deadband", &c->deadband}}) {
    Num(p, k, v);
  }
}

void ReadParams(const Params& p, TaskGains* c) {
  Vec(p, "kp_rot", &c->kp_rot);
  Vec(p, "kd_rot", &c->kd_rot);
  Vec(p, "kp_com", &c->kp_com);
  Vec(p, "kd_com", &c->kd_com);
  Vec(p, "kp_swing", &c->kp_swing);
  Vec(p, "kd_swing", &c->kd_swing);
  Num(p, "damping", &c->damping);
  Vec(p, "kp_swing_fast", &c->kp_swing_fast);
  Vec(p, "kd_swing_fast", &c->kd_swing_fast);
  Num(p, "swing_fast_from", &c->swing_fast_from);
  Num(p, "swing_fast_to", &c->swing_fast_to);
}

void ReadParams(const Params& p, TorqueQpConfig* c) {
  Vec(p, "w1", &c->w1);
  Vec(p, "w2", &c->w2);
  for (auto [k, v] : {std::pair{"w_force", &c->w_force}, {"w_eps", &c->w_eps}, {"w_eta", &c->w_eta}, {"mu", &c->mu}, {"fz_max", &c->fz_max}}) {
    Num(p, k, v);
  }
}

void ReadParams(const Params& p, JointFeedbackConfig* c) {
  Vec(p, "kp_stance", &c->kp_stance);
  Vec(p, "kd_stance", &c->kd_stance);
  Vec(p, "kp_swing", &c->kp_swing);
  Vec(p, "kd_swing", &c->kd_swing);
  for (auto [k, v] : {std::pair{"chatter_threshold", &c->chatter_threshold}, {"chatter_tau", &c->chatter_tau}, {"chatter_scale", &c->chatter_scale},
                      {"chatter_arm_s", &c->chatter_arm_s},
                      {"chatter_kd_stance_scale", &c->chatter_kd_stance_scale}, {"chatter_scale_2", &c->chatter_scale_2},
                      {"chatter_persist_s", &c->chatter_persist_s}}) {
    Num(p, k, v);
  }
}

void ReadParams(const Params& p, SlipDetectorConfig* c) {
  for (auto [k, v] : {std::pair{"speed", &c->speed}, {"vertical_speed", &c->vertical_speed}, {"settle", &c->settle}, {"persist_s", &c->persist_s}, {"arm_s", &c->arm_s},
                      {"ramp_s", &c->ramp_s}}) {
    Num(p, k, v);
  }
}

}  // namespace braver
