#include "plants/terrain.h"

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <sstream>

#include <Eigen/Geometry>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

double Deg(double d) { return d * std::numbers::pi / 180.0; }

bool ParseNumber(const std::string& s, double* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return *end == '\0' && std::isfinite(*v);
}

}  // namespace

Terrain::Terrain(const TerrainConfig& c) : config_(c) {
  if (!(c.slope_deg >= 0.0 && c.slope_deg <= 30.0)) {
    throw InputError("terrain: the slope must be in [0, 30] deg, got " + std::to_string(c.slope_deg));
  }
  if (!std::isfinite(c.slope_heading_deg)) throw InputError("terrain: the slope heading must be a finite angle in deg");
  for (const TerrainStep& s : c.steps) {
    if (!std::isfinite(s.x) || !(std::abs(s.height) <= 0.1)) {
      throw InputError("terrain: a step needs a finite x (m) and a height within +-0.1 m, got x = " + std::to_string(s.x) +
                       ", height = " + std::to_string(s.height));
    }
  }
  const double h = Deg(c.slope_heading_deg);
  r_wg_ = Eigen::AngleAxisd(Deg(c.slope_deg), Eigen::Vector3d(std::sin(h), -std::cos(h), 0.0)).toRotationMatrix();
}

double Terrain::StepHeight(double x_ground) const {
  double z = 0.0;
  for (const TerrainStep& s : config_.steps)
    if (x_ground >= s.x) z += s.height;
  return z;
}

double Terrain::HeightAt(double x, double y) const {
  const Eigen::Vector3d n = normal();
  // On the surface n . p = H(x_G); x_G of the surface point, by two fixed-point passes (exact
  // away from the edges; the plane's own tilt moves x_G by O(z sin s)).
  double z = (-n.x() * x - n.y() * y) / n.z();
  for (int pass = 0; pass < 2; ++pass) {
    const double xg = r_wg_.col(0).dot(Eigen::Vector3d(x, y, z));
    z = (StepHeight(xg) - n.x() * x - n.y() * y) / n.z();
  }
  return z;
}

void Terrain::ParseSlope(const std::string& text, TerrainConfig* config, const std::string& flag) {
  const std::string form = " (expected DIRECTION:DEG, DIRECTION up | down | left | right, DEG in [0, 30], e.g. up:3)";
  const auto colon = text.find(':');
  double deg = 0.0;
  if (colon == std::string::npos || !ParseNumber(text.substr(colon + 1), &deg)) throw InputError(flag + ": bad value '" + text + "'" + form);
  const std::string dir = text.substr(0, colon);
  const double heading = dir == "up" ? 0.0 : dir == "down" ? 180.0 : dir == "left" ? 90.0 : dir == "right" ? -90.0 : NAN;
  if (std::isnan(heading)) throw InputError(flag + ": unknown direction '" + dir + "'" + form);
  if (!(deg >= 0.0 && deg <= 30.0)) throw InputError(flag + ": the slope " + text.substr(colon + 1) + " deg is outside [0, 30]" + form);
  config->slope_deg = deg;
  config->slope_heading_deg = heading;
}

TerrainStep Terrain::ParseStep(const std::string& text, const std::string& flag) {
  const std::string form = " (expected X:HEIGHT in m, the edge's x and its rise within +-0.1 m, e.g. 0.3:0.01 or 0.3:-0.01)";
  const auto colon = text.find(':');
  TerrainStep s;
  if (colon == std::string::npos || !ParseNumber(text.substr(0, colon), &s.x) || !ParseNumber(text.substr(colon + 1), &s.height)) {
    throw InputError(flag + ": bad value '" + text + "'" + form);
  }
  if (!(std::abs(s.height) <= 0.1)) throw InputError(flag + ": the height " + text.substr(colon + 1) + " m is outside +-0.1 m" + form);
  return s;
}

}  // namespace braver
