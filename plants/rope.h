#pragma once
// Rope: a tension-only spring-damper between two points (the cart's rope of SimbodyPlant).
//   L = |b - a| (m), L_dot = d/dt L (m/s), rest length L0 (m)
//   T = max(0, k (L - L0) + c L_dot) when L > L0, else 0 (slack: a rope cannot push)
//   force on end a: +T (b - a) / L (towards b); on end b the opposite.
// Units: N, m, s; the points and velocities in any one frame (the plant uses world).
#include <Eigen/Core>

#include "plants/plant_config.h"

namespace braver {

struct RopeForce {
  double tension = 0.0;                                // N (>= 0)
  double length = 0.0;                                 // m
  Eigen::Vector3d on_a = Eigen::Vector3d::Zero();      // N, force on end a
};

class Rope {
 public:
  Rope(double rest_length, double stiffness, double damping);
  explicit Rope(const CartConfig& cart)
      : Rope(cart.rope_rest_length, cart.rope_stiffness, cart.rope_damping) {}

  RopeForce Calc(const Eigen::Vector3d& a, const Eigen::Vector3d& a_dot, const Eigen::Vector3d& b,
                 const Eigen::Vector3d& b_dot) const;
  double PotentialEnergy(double length) const;  // J, (1/2) k (L - L0)^2 when stretched

 private:
  double rest_length_, stiffness_, damping_;
};

}  // namespace braver
