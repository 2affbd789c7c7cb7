#pragma once
// GroundPlane: the ground under the robot as the controller measures it, a plane through the
// stance feet's recent footholds (GroundEstimator):
//   z_foot(x, y) = a + b x + c y     (m, world: the height of a stance foot's sphere centre at
//                                      (x, y); b = dz/dx, c = dz/dy the slope's gradient)
// and rise(x, y) = z_foot(x, y) - z_initial, how far the ground at (x, y) is above the initial
// stance (z_initial: the mean height of the feet at the first sample), less a deadband d (m):
//   Rise(x, y) = sign(r) max(0, |r| - d),   r = z_foot(x, y) - z_initial
// so that the millimetres of a flat ground's foothold scatter (contact penetration, a foot set
// down while still settling) change nothing: on level rigid ground the consumers' references are
// bit for bit those without the plane; a slope or a step shows once it exceeds d. The default
// plane is flat with zero rise (level ground at the initial stance), what an unconnected input
// gives.
#include <Eigen/Core>

namespace braver {

struct GroundPlane {
  static constexpr const char* kTypeName = "GroundPlane";
  Eigen::Vector3d coeff = Eigen::Vector3d::Zero();  // (a m, b, c): z_foot = a + b x + c y
  double z_initial = 0.0;                            // m, world
  double deadband = 0.0;                             // m, d above

  double FootHeight(double x, double y) const { return coeff(0) + coeff(1) * x + coeff(2) * y; }
  double Rise(double x, double y) const {
    const double r = FootHeight(x, y) - z_initial;
    return r > deadband ? r - deadband : (r < -deadband ? r + deadband : 0.0);
  }
};

}  // namespace braver
