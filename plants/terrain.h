#pragma once
// Terrain: the ground the feet touch, a tilted plane with height steps on it (world z up).
//
// Ground frame G: the world frame rotated by the slope. R_wg (G to world) turns world z into the
// plane's normal n by the inclination s about the horizontal axis (sin h, -cos h, 0), h the
// heading of the steepest ascent (deg from world +x towards +y):
//   n = (-sin s cos h, -sin s sin h, cos s),  G's x axis = R_wg e_x (rises along h = 0).
// Both frames share the origin. In G the surface is z_G = H(x_G), the step profile
//   H(x_G) = sum of height_i over the steps with x_G >= x_i      (m; a step is a straight edge
//   across the path at x_i, rising by height_i, negative: a step down).
// A point p (world) lies below the surface when (R_wg' p)_z < H((R_wg' p)_x). The edges' vertical
// faces are not modelled: a foot sphere whose centre is over the higher side stands on it (the
// contact of plants/foot_contact_model.h is evaluated under the sphere's centre in G).
// Flat (the default): R_wg = I, no steps: the plane z = 0 of every plant.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace braver {

struct TerrainStep {
  double x = 0.0;       // m, ground-frame x of the edge
  double height = 0.0;  // m, rise at the edge (negative: a step down)
};

struct TerrainConfig {
  double slope_deg = 0.0;          // s, inclination of the ground plane, deg in [0, 30]
  double slope_heading_deg = 0.0;  // h, direction of steepest ascent, deg from +x (0 up, 180 down, 90 rises to the left)
  std::vector<TerrainStep> steps;  // in any order
  bool flat() const { return slope_deg == 0.0 && steps.empty(); }
};

class Terrain {
 public:
  // Throws InputError naming the field if the slope is outside [0, 30] deg, a heading or step
  // is not finite, or a step is higher than 0.1 m.
  explicit Terrain(const TerrainConfig& config = TerrainConfig());
  const TerrainConfig& config() const { return config_; }
  bool flat() const { return config_.flat(); }
  const Eigen::Matrix3d& ground_to_world() const { return r_wg_; }  // R_wg
  Eigen::Vector3d normal() const { return r_wg_.col(2); }             // n (world)
  // H(x_G), m.
  double StepHeight(double x_ground) const;
  // The world z of the surface straight below (or above) world (x, y), m.
  double HeightAt(double x, double y) const;

  // "up:3", "down:3", "left:3", "right:3" (direction:deg) -> slope and heading (InputError
  // otherwise, naming `flag`); "X:H" (m:m) -> a step.
  static void ParseSlope(const std::string& text, TerrainConfig* config, const std::string& flag = "--slope");
  static TerrainStep ParseStep(const std::string& text, const std::string& flag = "--step");

 private:
  TerrainConfig config_;
  Eigen::Matrix3d r_wg_;
};

}  // namespace braver
