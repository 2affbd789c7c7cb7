#include "apps/fault_options.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

bool Number(const std::string& s, double* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return *end == '\0' && std::isfinite(*v);
}

std::vector<std::string> Split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, sep)) out.push_back(item);
  if (!text.empty() && text.back() == sep) out.push_back("");
  return out;
}

// "T0:DT" -> start, duration (s, both finite and >= 0).
void Window(const std::vector<std::string>& parts, size_t first, const std::string& flag, const std::string& form, double* start,
            double* duration) {
  if (!Number(parts[first], start) || !Number(parts[first + 1], duration) || *start < 0.0 || *duration < 0.0) {
    throw InputError(flag + ": the window '" + parts[first] + ":" + parts[first + 1] + "' must be START:DURATION in s, both >= 0" + form);
  }
}

}  // namespace

Eigen::Vector3d ParseAxes(const std::string& text, const std::string& flag) {
  const std::vector<std::string> parts = Split(text, ',');
  Eigen::Vector3d v;
  if (parts.size() == 1 && Number(parts[0], &v[0])) return Eigen::Vector3d::Constant(v[0]);
  if (parts.size() == 3 && Number(parts[0], &v[0]) && Number(parts[1], &v[1]) && Number(parts[2], &v[2])) return v;
  throw InputError(flag + ": bad value '" + text + "' (expected one number for every axis or X,Y,Z in the IMU frame, e.g. 0.05 or 0,0.05,0)");
}

void AddFaultOptions(CLI::App& app, FaultFlags* f) {
  app.add_option("--plant-urdf", f->plant_urdf, "model error: the URDF the plant simulates (the controller keeps --urdf)");
  app.add_option("--plant-scale", f->plant_scale,
                 "model error of the plant only: torso_mass=S,leg_mass=S,leg_inertia=S (scales), torso_com_x|y|z=M (m, torso frame), or none")
      ->capture_default_str();
  app.add_option("--friction", f->friction, "ground friction coefficient mu")->capture_default_str()->check(CLI::Range(0.05, 2.0));
  app.add_option("--ground-stiffness", f->ground_stiffness, "contact stiffness as a multiple of the default")->capture_default_str()->check(CLI::Range(0.01, 100.0));
  app.add_option("--slope", f->slope, "tilted ground DIR:DEG, DIR up | down | left | right, DEG in [0, 30] (e.g. up:3)");
  app.add_option("--step", f->steps, "terrain step X:H (m): the ground rises by H (negative: drops) for x >= X; repeatable");
  app.add_option("--gyro-bias", f->gyro_bias, "gyro bias, rad/s: B (every axis) or BX,BY,BZ (IMU frame)");
  app.add_option("--accel-bias", f->accel_bias, "accelerometer bias, m/s^2: B (every axis) or BX,BY,BZ (IMU frame)");
  app.add_option("--encoder-noise", f->encoder_noise, "encoder angle noise standard deviation, rad (every joint)")->capture_default_str()->check(CLI::Range(0.0, 0.1));
  app.add_option("--encoder-stuck", f->encoder_stuck, "JOINT:START:DURATION: one encoder stuck (URDF joint name or index 0-5; s, s)");
  app.add_option("--imu-dropout", f->imu_dropout, "START:DURATION: IMU samples lost (NaN) for this window, s");
  app.add_option("--attitude", f->attitude, "the IMU's orientation: exact (the truth) | mahony (the on-board attitude filter on the gyro and accelerometer)")
      ->capture_default_str()->check(CLI::IsMember({"exact", "mahony"}));
  app.add_option("--torque-limit", f->torque_limit, "actuator torque limit as a fraction of the URDF effort limits")->capture_default_str()->check(CLI::Range(0.05, 1.0));
  app.add_option("--actuator-delay", f->actuator_delay, "controller samples (2 ms each) between the controller and the plant")
      ->capture_default_str()->check(CLI::Range(0, ActuatorModel::kMaxDelay));
  app.add_option("--torque-noise", f->torque_noise, "white torque noise standard deviation, N m (every joint, seeded by --seed)")->capture_default_str()->check(CLI::Range(0.0, 20.0));
}

void ApplyFaultFlags(const FaultFlags& f, unsigned long seed, WalkOptions* o) {
  if (!f.plant_urdf.empty()) {
    o->model_urdf_path = o->plant.urdf_path.empty() ? UrdfModel::BraverUrdfPath() : o->plant.urdf_path;
    o->plant.urdf_path = f.plant_urdf;
  }
  ParseModelError(f.plant_scale, &o->plant.model_error);
  o->plant.contact.friction = f.friction;
  o->plant.contact.stiffness *= f.ground_stiffness;
  if (!f.slope.empty()) Terrain::ParseSlope(f.slope, &o->plant.terrain);
  for (const auto& s : f.steps) o->plant.terrain.steps.push_back(Terrain::ParseStep(s));
  if (!f.gyro_bias.empty()) o->imu.gyro_bias = ParseAxes(f.gyro_bias, "--gyro-bias");
  if (!f.accel_bias.empty()) o->imu.accel_bias = ParseAxes(f.accel_bias, "--accel-bias");
  if (o->imu.gyro_bias.cwiseAbs().maxCoeff() > 1.0) throw InputError("--gyro-bias: each axis must be within +-1 rad/s");
  if (o->imu.accel_bias.cwiseAbs().maxCoeff() > 5.0) throw InputError("--accel-bias: each axis must be within +-5 m/s^2");
  o->encoders.position_noise_stddev.setConstant(f.encoder_noise);
  o->encoders.seed = 2 * static_cast<std::uint64_t>(seed) + 1;
  if (!f.encoder_stuck.empty()) {
    const std::string form = " (expected JOINT:START:DURATION, JOINT a URDF joint name or an index 0-5, e.g. left_knee:4:0.05)";
    const std::vector<std::string> parts = Split(f.encoder_stuck, ':');
    if (parts.size() != 3) throw InputError("--encoder-stuck: bad value '" + f.encoder_stuck + "'" + form);
    const UrdfModel model = UrdfModel::FromFile(o->plant.urdf_path.empty() ? UrdfModel::BraverUrdfPath() : o->plant.urdf_path);
    int joint = model.JointIndex(parts[0]);
    double index = 0.0;
    if (joint < 0 && Number(parts[0], &index) && index == std::floor(index) && index >= 0 && index < model.num_joints()) joint = static_cast<int>(index);
    if (joint < 0) {
      std::string names;
      for (const auto& n : model.joint_names()) names += (names.empty() ? "" : ", ") + n;
      throw InputError("--encoder-stuck: unknown joint '" + parts[0] + "'; joints: " + names + " (or 0-" + std::to_string(model.num_joints() - 1) + ")");
    }
    o->encoder_stuck_joint = joint;
    Window(parts, 1, "--encoder-stuck", form, &o->encoder_stuck_start_s, &o->encoder_stuck_duration_s);
  }
  if (!f.imu_dropout.empty()) {
    const std::string form = " (expected START:DURATION in s, e.g. 4:0.02)";
    const std::vector<std::string> parts = Split(f.imu_dropout, ':');
    if (parts.size() != 2) throw InputError("--imu-dropout: bad value '" + f.imu_dropout + "'" + form);
    Window(parts, 0, "--imu-dropout", form, &o->imu_nan_start_s, &o->imu_nan_duration_s);
  }
  o->attitude = f.attitude;
  o->actuators.limit_fraction = f.torque_limit;
  o->actuators.delay_samples = f.actuator_delay;
  o->actuators.noise_stddev = f.torque_noise;
  o->actuators.seed = 2 * static_cast<std::uint64_t>(seed) + 2;
  ValidatePlantConfig(o->plant);
}

}  // namespace braver
