#include "plants/model_error.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

void RequireScale(double s, const char* field) {
  if (!(s >= 0.2 && s <= 5.0)) {
    std::ostringstream m;
    m << "model error: " << field << " = " << s << " must be a scale in [0.2, 5]";
    throw InputError(m.str());
  }
}

}  // namespace

void ValidateModelError(const ModelErrorConfig& e) {
  RequireScale(e.torso_mass_scale, "torso_mass");
  RequireScale(e.leg_mass_scale, "leg_mass");
  RequireScale(e.leg_inertia_scale, "leg_inertia");
  for (int i = 0; i < 3; ++i) {
    if (!(std::abs(e.torso_com_offset[i]) <= 0.1)) {
      std::ostringstream m;
      m << "model error: torso_com_" << "xyz"[i] << " = " << e.torso_com_offset[i] << " m must be within +-0.1 m";
      throw InputError(m.str());
    }
  }
}

UrdfModel ApplyModelError(const UrdfModel& model, const ModelErrorConfig& e) {
  ValidateModelError(e);
  UrdfModel out = model;
  for (int i = 0; i < static_cast<int>(model.links().size()); ++i) {
    const UrdfLink& link = model.links()[i];
    if (!link.has_inertial) continue;
    UrdfInertial in = link.inertial;
    if (link.parent < 0) {
      in.mass *= e.torso_mass_scale;
      in.inertia *= e.torso_mass_scale;
      in.com += e.torso_com_offset;
    } else {
      in.mass *= e.leg_mass_scale;
      in.inertia *= e.leg_inertia_scale;
    }
    out = out.WithLinkInertial(i, in);
  }
  return out;
}

void ParseModelError(const std::string& text, ModelErrorConfig* e, const std::string& flag) {
  const std::string keys = " (keys: torso_mass, leg_mass, leg_inertia (scales), torso_com_x, torso_com_y, torso_com_z (m); "
                           "e.g. torso_mass=1.2,torso_com_x=0.015; or none)";
  if (text == "none") return;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    char* end = nullptr;
    const double v = eq == std::string::npos ? NAN : std::strtod(item.c_str() + eq + 1, &end);
    if (eq == std::string::npos || eq + 1 == item.size() || *end != '\0' || !std::isfinite(v)) {
      throw InputError(flag + ": bad entry '" + item + "', expected KEY=NUMBER" + keys);
    }
    const std::string k = item.substr(0, eq);
    if (k == "torso_mass") e->torso_mass_scale = v;
    else if (k == "leg_mass") e->leg_mass_scale = v;
    else if (k == "leg_inertia") e->leg_inertia_scale = v;
    else if (k == "torso_com_x") e->torso_com_offset.x() = v;
    else if (k == "torso_com_y") e->torso_com_offset.y() = v;
    else if (k == "torso_com_z") e->torso_com_offset.z() = v;
    else throw InputError(flag + ": unknown key '" + k + "'" + keys);
  }
  try {
    ValidateModelError(*e);
  } catch (const InputError& err) {
    throw InputError(flag + ": " + err.what());
  }
}

}  // namespace braver
