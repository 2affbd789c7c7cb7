#include "systems/model/robot_model.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include <stdexcept>

namespace braver {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

Eigen::Matrix3d Skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

// Spatial motion cross product [w; v] x [w2; v2] = [w x w2; w x v2 + v x w2].
Vector6 CrossMotion(const Vector6& a, const Vector6& b) {
  Vector6 out;
  out.head<3>() = a.head<3>().cross(b.head<3>());
  out.tail<3>() = a.head<3>().cross(b.tail<3>()) + a.tail<3>().cross(b.head<3>());
  return out;
}

// Spatial force cross product [w; v] x* [n; f] = [w x n + v x f; w x f].
Vector6 CrossForce(const Vector6& a, const Vector6& f) {
  Vector6 out;
  out.head<3>() = a.head<3>().cross(f.head<3>()) + a.tail<3>().cross(f.tail<3>());
  out.tail<3>() = a.head<3>().cross(f.tail<3>());
  return out;
}

}  // namespace

struct RobotModel::Impl {
  UrdfModel urdf;
  double gravity = 9.81;
  int nb = 0, n = 0, nq = 0, nv = 0;
  std::vector<std::string> foot_names;
  Eigen::VectorXd effort, velocity, lower, upper;
  std::vector<int> foot_body;
  std::vector<Eigen::Vector3d> foot_station;

  // Workspace, one entry per body. Spatial quantities: world axes, about the torso origin.
  std::vector<Eigen::Matrix3d> rotation;
  std::vector<Eigen::Vector3d> position;
  std::vector<Vector6> axis;     // joint motion subspace S of body b's joint (b >= 1)
  std::vector<Vector6> vel;      // spatial velocity
  std::vector<Vector6> acc;      // spatial bias acceleration (v_dot = 0, no gravity)
  std::vector<Vector6> force;    // then the composite (subtree) force
  std::vector<Matrix6> inertia;  // spatial inertia
  std::vector<Matrix6> composite;

  // Results.
  Eigen::VectorXd q, v;
  Eigen::MatrixXd mass_matrix;
  Eigen::VectorXd bias;
  std::vector<Eigen::Vector3d> foot_pos, foot_jdv;
  std::vector<Matrix3X> foot_jac;
  Eigen::Vector3d com = Eigen::Vector3d::Zero(), com_vel = Eigen::Vector3d::Zero();
  Matrix3X com_jac;
  Eigen::Matrix3d centroidal_inertia = Eigen::Matrix3d::Zero();
  Vector6 momentum = Vector6::Zero();

  Impl(const UrdfModel& model, double g) : urdf(model), gravity(g) {
    nb = static_cast<int>(urdf.bodies().size());
    n = urdf.num_joints();
    nq = 7 + n;
    nv = 6 + n;
    effort.resize(n);
    velocity.resize(n);
    lower.resize(n);
    upper.resize(n);
    for (int i = 0; i < n; ++i) {
      effort[i] = urdf.joint(i).effort;
      velocity[i] = urdf.joint(i).velocity;
      lower[i] = urdf.joint(i).lower;
      upper[i] = urdf.joint(i).upper;
    }
    for (const FootSphere& f : urdf.feet()) {
      foot_names.push_back(f.link);
      foot_body.push_back(f.body);
      foot_station.push_back(f.center);
    }
    rotation.assign(nb, Eigen::Matrix3d::Identity());
    position.assign(nb, Eigen::Vector3d::Zero());
    axis.assign(nb, Vector6::Zero());
    vel.assign(nb, Vector6::Zero());
    acc.assign(nb, Vector6::Zero());
    force.assign(nb, Vector6::Zero());
    inertia.assign(nb, Matrix6::Zero());
    composite.assign(nb, Matrix6::Zero());
    q = Eigen::VectorXd::Zero(nq);
    q[3] = 1.0;
    v = Eigen::VectorXd::Zero(nv);
    mass_matrix = Eigen::MatrixXd::Zero(nv, nv);
    bias = Eigen::VectorXd::Zero(nv);
    const int nf = static_cast<int>(foot_body.size());
    foot_pos.assign(nf, Eigen::Vector3d::Zero());
    foot_jdv.assign(nf, Eigen::Vector3d::Zero());
    foot_jac.assign(nf, Matrix3X::Zero(3, nv));
    com_jac = Matrix3X::Zero(3, nv);
  }

  void Update(const Eigen::VectorXd& q_in, const Eigen::VectorXd& v_in);
};

void RobotModel::Impl::Update(const Eigen::VectorXd& q_in, const Eigen::VectorXd& v_in) {
  q = q_in;
  v = v_in;
  const std::vector<UrdfBody>& bodies = urdf.bodies();
  // ---- Kinematics. The reference point of all spatial vectors is the torso origin. ----
  const Eigen::Vector3d origin = q.head<3>();
  rotation[0] = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  position[0] = origin;
  vel[0] << v.head<3>(), v.segment<3>(3);
  acc[0].head<3>().setZero();
  acc[0].tail<3>() = v.segment<3>(3).cross(v.head<3>());
  for (int b = 1; b < nb; ++b) {
    const UrdfBody& body = bodies[b];
    const int p = body.parent;
    const double qj = q[6 + b], qdj = v[5 + b];
    const Eigen::Matrix3d r_joint = rotation[p] * body.joint.parent_to_child.linear();
    const Eigen::Vector3d p_joint = position[p] + rotation[p] * body.joint.parent_to_child.translation();
    const Eigen::Vector3d a = r_joint * body.joint.axis;
    if (body.joint.type == UrdfJointType::kPrismatic) {
      rotation[b] = r_joint;
      position[b] = p_joint + a * qj;
      axis[b] << Eigen::Vector3d::Zero(), a;
    } else {
      rotation[b] = r_joint * Eigen::AngleAxisd(qj, body.joint.axis).toRotationMatrix();
      position[b] = p_joint;
      axis[b] << a, (p_joint - origin).cross(a);
    }
    vel[b] = vel[p] + axis[b] * qdj;
    acc[b] = acc[p] + CrossMotion(vel[b], axis[b]) * qdj;
  }
  // ---- Spatial inertias and Newton-Euler forces (gravity as an upward base acceleration). ----
  Vector6 lift = Vector6::Zero();
  lift[5] = gravity;
  com.setZero();
  for (int b = 0; b < nb; ++b) {
    const UrdfInertial& in = bodies[b].inertial;
    const Eigen::Vector3d c = position[b] + rotation[b] * in.com - origin;
    const Eigen::Matrix3d cx = Skew(c);
    Matrix6& i6 = inertia[b];
    i6.topLeftCorner<3, 3>() =
        rotation[b] * in.inertia * rotation[b].transpose() - in.mass * cx * cx;
    i6.topRightCorner<3, 3>() = in.mass * cx;
    i6.bottomLeftCorner<3, 3>() = -in.mass * cx;
    i6.bottomRightCorner<3, 3>() = in.mass * Eigen::Matrix3d::Identity();
    composite[b] = i6;
    force[b] = i6 * (acc[b] + lift) + CrossForce(vel[b], i6 * vel[b]);
    com += in.mass * c;
  }
  const double mass = urdf.total_mass();
  com /= mass;  // relative to the torso origin for now
  for (int b = nb - 1; b >= 1; --b) {
    const int p = bodies[b].parent;
    force[p] += force[b];
    composite[p] += composite[b];
  }
  // ---- h and M (composite-rigid-body algorithm). ----
  bias.head<6>() = force[0];
  mass_matrix.topLeftCorner<6, 6>() = composite[0];
  for (int b = 1; b < nb; ++b) {
    const int j = 5 + b;
    bias[j] = axis[b].dot(force[b]);
    const Vector6 f = composite[b] * axis[b];
    mass_matrix(j, j) = axis[b].dot(f);
    for (int k = bodies[b].parent; k >= 1; k = bodies[k].parent) {
      mass_matrix(5 + k, j) = mass_matrix(j, 5 + k) = axis[k].dot(f);
    }
    mass_matrix.block<6, 1>(0, j) = f;
    mass_matrix.block<1, 6>(j, 0) = f.transpose();
  }
  // ---- Centroidal quantities. ----
  momentum.noalias() = mass_matrix.topRows<6>() * v;  // [angular about torso origin; linear]
  com_vel = momentum.tail<3>() / mass;
  momentum.head<3>() -= com.cross(momentum.tail<3>());
  com_jac = mass_matrix.middleRows<3>(3) / mass;
  const Eigen::Matrix3d cx = Skew(com);
  centroidal_inertia = composite[0].topLeftCorner<3, 3>() + mass * cx * cx;
  com += origin;
  // ---- Feet. ----
  for (size_t i = 0; i < foot_body.size(); ++i) {
    const int b = foot_body[i];
    const Eigen::Vector3d world = position[b] + rotation[b] * foot_station[i];
    const Eigen::Vector3d r = world - origin;
    foot_pos[i] = world;
    Matrix3X& jac = foot_jac[i];
    jac.setZero();
    jac.leftCols<3>() = -Skew(r);
    jac.middleCols<3>(3).setIdentity();
    for (int k = b; k >= 1; k = bodies[k].parent) {
      jac.col(5 + k) = axis[k].tail<3>() + axis[k].head<3>().cross(r);
    }
    const Eigen::Vector3d w = vel[b].head<3>();
    const Eigen::Vector3d v_point = vel[b].tail<3>() + w.cross(r);
    foot_jdv[i] = acc[b].tail<3>() + acc[b].head<3>().cross(r) + w.cross(v_point);
  }
}

RobotModel::RobotModel(const UrdfModel& model, double gravity)
    : impl_(std::make_unique<Impl>(model, gravity)) {
  impl_->Update(impl_->q, impl_->v);
}

RobotModel::RobotModel(const std::string& urdf_path, double gravity)
    : RobotModel(UrdfModel::FromFile(urdf_path), gravity) {}

RobotModel::~RobotModel() = default;
RobotModel::RobotModel(RobotModel&&) noexcept = default;
RobotModel& RobotModel::operator=(RobotModel&&) noexcept = default;

void RobotModel::Update(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  if (q.size() != impl_->nq || v.size() != impl_->nv) {
    throw std::invalid_argument("RobotModel::Update: q must have " + std::to_string(impl_->nq) +
                     " entries and v " + std::to_string(impl_->nv) + " (got " +
                     std::to_string(q.size()) + " and " + std::to_string(v.size()) + ").");
  }
  impl_->Update(q, v);
}

int RobotModel::nq() const { return impl_->nq; }
int RobotModel::nv() const { return impl_->nv; }
int RobotModel::num_joints() const { return impl_->n; }
int RobotModel::num_feet() const { return static_cast<int>(impl_->foot_body.size()); }
double RobotModel::total_mass() const { return impl_->urdf.total_mass(); }
double RobotModel::gravity() const { return impl_->gravity; }
const UrdfModel& RobotModel::urdf() const { return impl_->urdf; }
const std::vector<std::string>& RobotModel::joint_names() const {
  return impl_->urdf.joint_names();
}
const std::vector<std::string>& RobotModel::foot_names() const { return impl_->foot_names; }
const Eigen::VectorXd& RobotModel::effort_limits() const { return impl_->effort; }
const Eigen::VectorXd& RobotModel::velocity_limits() const { return impl_->velocity; }
const Eigen::VectorXd& RobotModel::lower_limits() const { return impl_->lower; }
const Eigen::VectorXd& RobotModel::upper_limits() const { return impl_->upper; }
const Eigen::VectorXd& RobotModel::q() const { return impl_->q; }
const Eigen::VectorXd& RobotModel::v() const { return impl_->v; }
const Eigen::MatrixXd& RobotModel::mass_matrix() const { return impl_->mass_matrix; }
const Eigen::VectorXd& RobotModel::bias_forces() const { return impl_->bias; }
const Eigen::Vector3d& RobotModel::foot_position(int foot) const { return impl_->foot_pos[foot]; }
const RobotModel::Matrix3X& RobotModel::foot_jacobian(int foot) const {
  return impl_->foot_jac[foot];
}
const Eigen::Vector3d& RobotModel::foot_jacobian_dot_v(int foot) const {
  return impl_->foot_jdv[foot];
}
const Eigen::Vector3d& RobotModel::com_position() const { return impl_->com; }
const Eigen::Vector3d& RobotModel::com_velocity() const { return impl_->com_vel; }
const RobotModel::Matrix3X& RobotModel::com_jacobian() const { return impl_->com_jac; }
const Eigen::Matrix3d& RobotModel::centroidal_inertia() const {
  return impl_->centroidal_inertia;
}
const RobotModel::Vector6& RobotModel::centroidal_momentum() const { return impl_->momentum; }
const Eigen::Vector3d& RobotModel::torso_position() const { return impl_->position[0]; }
const Eigen::Matrix3d& RobotModel::torso_rotation() const { return impl_->rotation[0]; }

}  // namespace braver
