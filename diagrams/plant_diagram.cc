#include "diagrams/plant_diagram.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "diagrams/plant_telemetry.h"
#include "plants/simbody_plant.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

std::vector<std::string> Prefixed(const std::string& prefix, const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const auto& n : names) out.push_back(prefix + n);
  return out;
}

std::vector<std::string> Concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

PlantDiagram BuildPlantDiagram(const PlantDiagramOptions& o) {
  using V6 = Eigen::Matrix<double, 6, 1>;
  PlantDiagram d;
  DiagramBuilder b(o.hold_stance ? "drop" : "plant");
  b.SetBaseStep(0.5e-3);
  PlantConfig pc = o.plant;
  if (pc.initial_joint_positions.size() == 0) pc.initial_joint_positions = BraverNominalStance();
  auto& plant = b.Add<BraverPlant>("plant", pc, o.period_s);
  auto& imu = b.Add<ImuModel>("imu", o.imu);
  auto& enc = b.Add<JointEncoders>("encoders", o.encoders);
  auto& telemetry = b.Add<PlantTelemetry>("telemetry", o.period_s);
  auto& log = b.Add<LogSink>("log", o.period_s, o.log_duration_s);
  b.Connect(plant.torso(), imu.torso());
  b.Connect(plant.state(), enc.state());
  b.Connect(plant.state(), telemetry.state());
  b.Connect(plant.contact(), telemetry.contact());
  if (o.hold_stance) {
    auto& hold = b.Add<JointPdHold>("stance_hold", o.hold);
    b.Connect(enc.sample(), hold.joints());
    b.Connect(hold.tau(), plant.tau());
    d.hold = &hold;
  }

  const std::vector<std::string>& joints = plant.model().joint_names();
  const std::vector<std::string> rad(6, "rad"), rads(6, "rad/s");
  b.Connect(telemetry.base(), log.AddChannel<Eigen::Matrix<double, 9, 1>>(
                                  "base", {"base_x", "base_y", "base_z", "roll", "pitch", "yaw", "base_vx", "base_vy", "base_vz"},
                                  {"m", "m", "m", "rad", "rad", "rad", "m/s", "m/s", "m/s"}));
  b.Connect(telemetry.joints(), log.AddChannel<Eigen::Matrix<double, 12, 1>>(
                                    "joints", Concat(Prefixed("q_", joints), Prefixed("qd_", joints)), Concat(rad, rads)));
  b.Connect(telemetry.grf(), log.AddChannel<V6>("grf", {"grf_left_x", "grf_left_y", "grf_left_z", "grf_right_x", "grf_right_y", "grf_right_z"},
                                                {"N", "N", "N", "N", "N", "N"}));
  std::vector<std::string> imu_cols, imu_units;
  for (int i = 0; i < 10; ++i) {
    imu_cols.push_back(std::string("imu_") + kImuLogSuffixes[i]);
    imu_units.push_back(kImuLogUnits[i]);
  }
  b.Connect(imu.sample(), log.AddChannel<ImuSample>("imu", imu_cols, imu_units));
  b.Connect(enc.sample(), log.AddChannel<JointSample>(
                              "encoders", Concat(Prefixed("enc_q_", joints), Prefixed("enc_qd_", joints)), Concat(rad, rads)));
  if (d.hold) b.Connect(d.hold->tau(), log.AddChannel<V6>("tau", Prefixed("tau_", joints), std::vector<std::string>(6, "N m")));

  d.diagram = b.Build();
  d.plant = &plant;
  d.imu = &imu;
  d.encoders = &enc;
  d.log = &log;
  return d;
}

PlantDiagramOptions DropPlantOptions(const DropOptions& o) {
  if (!(std::isfinite(o.clearance_m) && o.clearance_m >= 0.0 && o.clearance_m <= 1.0)) {
    throw InputError("drop: the clearance must be in [0, 1] m, got " + std::to_string(o.clearance_m));
  }
  if (!(std::isfinite(o.duration_s) && o.duration_s > 0.0)) {
    throw InputError("drop: the duration must be > 0 s, got " + std::to_string(o.duration_s));
  }
  PlantDiagramOptions p;
  p.plant.urdf_path = o.urdf_path;
  p.plant.engine = o.engine;
  p.plant.gantry = Gantry::kVerticalOnly;
  p.plant.initial_joint_positions = o.hold.q_ref;
  // The torso height at which the lowest foot sphere is `clearance_m` above the ground.
  p.plant.initial_torso_height = SimbodyPlant(p.plant).StandingConfiguration(o.hold.q_ref, o.clearance_m)[2];
  p.hold_stance = true;
  p.hold = o.hold;
  p.log_duration_s = o.duration_s;
  return p;
}

DropSummary SummarizeDrop(const LogSink& log, const Context& ctx, double mass, double gravity, double window_s) {
  DropSummary s;
  s.mass_kg = mass;
  s.weight_n = mass * gravity;
  s.window_s = window_s;
  const long n = log.num_rows(ctx);
  if (n < 2) return s;
  const auto t = log.Series(ctx, "t"), z = log.Series(ctx, "base_z"), vz = log.Series(ctx, "base_vz");
  const auto lx = log.Series(ctx, "grf_left_x"), ly = log.Series(ctx, "grf_left_y"), lz = log.Series(ctx, "grf_left_z");
  const auto rx = log.Series(ctx, "grf_right_x"), ry = log.Series(ctx, "grf_right_y"), rz = log.Series(ctx, "grf_right_z");
  s.duration_s = t.back() + (t[1] - t[0]);
  s.initial_torso_height_m = z.front();
  s.final_torso_height_m = z.back();
  long k0 = n - 1;
  while (k0 > 0 && t[k0 - 1] > t.back() - window_s + 1e-9) --k0;
  double zmin = z[k0], zmax = z[k0];
  bool loaded = true;
  for (long k = k0; k < n; ++k) {
    s.contact_force_sum_n += Eigen::Vector3d(lx[k] + rx[k], ly[k] + ry[k], lz[k] + rz[k]);
    zmin = std::min(zmin, z[k]);
    zmax = std::max(zmax, z[k]);
    s.max_abs_vz = std::max(s.max_abs_vz, std::abs(vz[k]));
    loaded = loaded && lz[k] > 0.0 && rz[k] > 0.0;
  }
  s.contact_force_sum_n /= static_cast<double>(n - k0);
  s.relative_error = s.weight_n > 0 ? std::abs(s.contact_force_sum_n.z() - s.weight_n) / s.weight_n : 0.0;
  s.height_range_m = zmax - zmin;
  s.settled = loaded && s.height_range_m < 1e-3 && s.max_abs_vz < 0.01;
  return s;
}

namespace {
std::string Num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}
}  // namespace

std::string ToJson(const DropSummary& s) {
  std::string o = "{\n";
  auto field = [&](const char* k, const std::string& v, bool last = false) {
    o += std::string("  \"") + k + "\": " + v + (last ? "\n" : ",\n");
  };
  field("engine", "\"" + s.engine + "\"");
  field("duration_s", Num(s.duration_s));
  field("initial_torso_height_m", Num(s.initial_torso_height_m));
  field("final_torso_height_m", Num(s.final_torso_height_m));
  field("mass_kg", Num(s.mass_kg));
  field("weight_n", Num(s.weight_n));
  field("window_s", Num(s.window_s));
  field("contact_force_sum_n", "[" + Num(s.contact_force_sum_n.x()) + ", " + Num(s.contact_force_sum_n.y()) + ", " +
                                   Num(s.contact_force_sum_n.z()) + "]");
  field("contact_force_relative_error", Num(s.relative_error));
  field("height_range_m", Num(s.height_range_m));
  field("max_abs_vz", Num(s.max_abs_vz));
  field("settled", s.settled ? "true" : "false");
  field("fell", s.fell ? "true" : "false");
  std::string reason = "\"";
  for (char c : s.reason) reason += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  field("reason", reason + "\"");
  field("wall_time_s", Num(s.wall_time_s));
  field("realtime_factor", Num(s.realtime_factor), true);
  return o + "}\n";
}

}  // namespace braver
