#include "plants/foot_contact_model.h"

#include <cmath>

namespace braver {

FootContactModel::FootContactModel(const ContactConfig& config, double radius, const Terrain& terrain)
    : config_(config), terrain_(terrain), radius_(radius), k_(4.0 / 3.0 * config.stiffness * std::sqrt(radius)) {}

double FootContactModel::Penetration(const Eigen::Vector3d& centre_g) const {
  return radius_ - (centre_g.z() - terrain_.StepHeight(centre_g.x()));
}

double FootContactModel::NormalForce(const Eigen::Vector3d& centre_g, const Eigen::Vector3d& velocity_g) const {
  const double d = Penetration(centre_g);
  if (d <= 0.0) return 0.0;
  const double fn = k_ * d * std::sqrt(d) * (1.0 + 1.5 * config_.dissipation * -velocity_g.z());
  return fn > 0.0 ? fn : 0.0;
}

Eigen::Vector3d FootContactModel::ContactPoint(const Eigen::Vector3d& centre) const {
  return centre - radius_ * terrain_.normal();
}

Eigen::Vector2d FootContactModel::RestAnchor(const Eigen::Vector3d& centre) const {
  return (terrain_.ground_to_world().transpose() * centre).head<2>();
}

FootContact FootContactModel::Calc(const Eigen::Vector3d& centre,
                                   const Eigen::Vector3d& point_velocity,
                                   const Eigen::Vector2d& anchor) const {
  const Eigen::Matrix3d& r = terrain_.ground_to_world();
  const Eigen::Vector3d cg = r.transpose() * centre, vg = r.transpose() * point_velocity;
  FootContact c;
  c.point = ContactPoint(centre);
  c.penetration = Penetration(cg);
  const double fn = NormalForce(cg, vg);
  if (fn <= 0.0) return c;
  c.active = true;
  const Eigen::Vector2d e = cg.head<2>() - anchor;
  Eigen::Vector2d ft = -config_.tangential_stiffness * e - config_.tangential_damping * vg.head<2>();
  const double limit = config_.friction * fn;
  const double norm = ft.norm();
  if (norm > limit) {
    ft *= limit / norm;
    c.sliding = true;
  }
  c.force = r * Eigen::Vector3d(ft.x(), ft.y(), fn);
  return c;
}

Eigen::Vector2d FootContactModel::UpdateAnchor(const Eigen::Vector3d& centre,
                                               const Eigen::Vector3d& point_velocity,
                                               const Eigen::Vector2d& anchor) const {
  const Eigen::Matrix3d& r = terrain_.ground_to_world();
  const Eigen::Vector3d cg = r.transpose() * centre;
  const Eigen::Vector2d p = cg.head<2>();  // the contact point is straight below the centre (G)
  const double fn = NormalForce(cg, r.transpose() * point_velocity);
  if (fn <= 0.0) return p;
  const Eigen::Vector2d e = p - anchor;
  const double stretch = e.norm();
  const double max_stretch = config_.friction * fn / config_.tangential_stiffness;
  if (stretch <= max_stretch) return anchor;
  return p - e * (max_stretch / stretch);
}

double FootContactModel::PotentialEnergy(const Eigen::Vector3d& centre,
                                         const Eigen::Vector2d& anchor) const {
  const Eigen::Vector3d cg = terrain_.ground_to_world().transpose() * centre;
  const double d = Penetration(cg);
  if (d <= 0.0) return 0.0;
  const double e2 = (cg.head<2>() - anchor).squaredNorm();
  return 0.4 * k_ * d * d * std::sqrt(d) + 0.5 * config_.tangential_stiffness * e2;
}

Eigen::Vector3d FootContactModel::Friction(double mu, double normal, const Eigen::Vector3d& slip,
                                           double transition_velocity) {
  const double speed = slip.norm();
  if (speed <= 0.0 || normal <= 0.0) return Eigen::Vector3d::Zero();
  if (speed < transition_velocity) return -(mu * normal / transition_velocity) * slip;
  return -(mu * normal / speed) * slip;
}

}  // namespace braver
