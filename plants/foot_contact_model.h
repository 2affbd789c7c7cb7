#pragma once
// FootContactModel: compliant contact of a foot sphere with the ground plane z = 0 (world frame,
// z up), and the regularized Coulomb law the cart uses.
//
// Ground: a Terrain (plants/terrain.h; default the plane z = 0). Every law below is evaluated in
// the terrain's ground frame G (z_G along the plane's normal), with the centre and velocities
// rotated into G, the surface height H(x_G) of the steps under the centre, and the force rotated
// back to world; on the flat default G is the world frame.
// Normal (Hunt-Crossley with Hertz stiffness for a sphere of radius R on a plane):
//   d = R - (z_c - H(x_c))               penetration (m) of the sphere centre height z_c (G)
//   k = (4/3) E sqrt(R)                  N/m^1.5, E = ContactConfig::stiffness (Pa)
//   f_n = k d^(3/2) (1 + (3/2) c d_dot)  d_dot = -(contact point velocity)_z, c = dissipation (s/m);
//   f_n = 0 when d <= 0 or when the damping term would make it negative (no pull).
// Tangential (stick-slip friction with an elastic anchor): the contact point p (the lowest point
// of the sphere) is tied to an anchor a on the ground by a spring-damper, e = p_xy - a (m),
//   f* = -k_t e - d_t v_xy              (k_t N/m, d_t N s/m, v the contact point's velocity)
//   f_t = f*                             if |f*| <= mu f_n (sticking)
//   f_t = mu f_n f* / |f*|               otherwise (sliding)
// After each integration step UpdateAnchor() drags the anchor so that k_t |e| <= mu f_n, and
// puts it under the contact point while the foot is off the ground (a touchdown starts
// unstrained). Unlike a velocity-regularized Coulomb law this has no creep under a static
// load and a bounded stiffness, which keeps 0.5 ms explicit steps stable on the light shank.
// The anchor is in G's x y. The force acts on the robot at p. Potential energy: (2/5) k d^(5/2) + (1/2) k_t |e|^2 (J).
#include <Eigen/Core>

#include "plants/plant_config.h"
#include "plants/terrain.h"

namespace braver {

struct FootContact {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // N, world, on the foot
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // m, world, where it acts
  double penetration = 0.0;                          // m (> 0 in contact)
  bool active = false;                               // f_n > 0
  bool sliding = false;                              // friction at the cone
};

class FootContactModel {
 public:
  FootContactModel(const ContactConfig& config, double radius, const Terrain& terrain = Terrain());

  // centre: sphere centre (m, world); point_velocity: velocity of the body point at the lowest
  // point of the sphere (m/s, world); anchor: friction anchor (m, ground-frame x y).
  FootContact Calc(const Eigen::Vector3d& centre, const Eigen::Vector3d& point_velocity,
                   const Eigen::Vector2d& anchor) const;
  // The anchor after a step that ended in this state.
  Eigen::Vector2d UpdateAnchor(const Eigen::Vector3d& centre,
                               const Eigen::Vector3d& point_velocity,
                               const Eigen::Vector2d& anchor) const;
  double PotentialEnergy(const Eigen::Vector3d& centre, const Eigen::Vector2d& anchor) const;
  // The sphere's lowest point towards the ground, centre - R n (m, world), and the anchor an
  // unstrained contact would have there (G x y of the centre).
  Eigen::Vector3d ContactPoint(const Eigen::Vector3d& centre) const;
  Eigen::Vector2d RestAnchor(const Eigen::Vector3d& centre) const;

  // Regularized Coulomb: -mu n min(|s| / v_t, 1) s / |s| for a slip velocity s (m/s) and a
  // normal force n (N).
  static Eigen::Vector3d Friction(double mu, double normal, const Eigen::Vector3d& slip,
                                  double transition_velocity);

  double radius() const { return radius_; }

 private:
  // Arguments in G (centre_g = R_wg' centre, velocity_g likewise).
  double NormalForce(const Eigen::Vector3d& centre_g, const Eigen::Vector3d& velocity_g) const;
  double Penetration(const Eigen::Vector3d& centre_g) const;

  ContactConfig config_;
  Terrain terrain_;
  double radius_;
  double k_;  // N/m^1.5
};

}  // namespace braver
