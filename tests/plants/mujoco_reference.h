#pragma once
// MujocoReference (tests only): the same URDF loaded into MuJoCo 2.2.2 as an independent check
// of RobotModel, converted to the project's coordinates.
//
// Loading: plants/mujoco_urdf_loader.h (a free joint on the root, full-precision geometry and
// inertias, MuJoCo's inertia decomposition checked against the URDF's tensors at 1e-6
// (inertia_discrepancy()) and replaced by an accurate one, so that the comparison can be made at
// 1e-9). Everything else (frames, fixed links as separate bodies, kinematics, dynamics) is
// MuJoCo's own.
//
// Coordinates: MuJoCo's free joint has qvel = [linear velocity of the root origin (world),
// angular velocity (root frame)]; ours v = [angular velocity (world), linear velocity (world)].
// With v = T v_mj:  M_mj = T' M T,  h_mj = T' h (T_dot v_mj = 0),  J_mj = J T.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "plants/mujoco_urdf_loader.h"
#include "systems/model/urdf_model.h"

namespace braver::testing {

class MujocoReference {
 public:
  using MatrixRM = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  MujocoReference(const std::string& urdf_path, const UrdfModel& model,
                  const std::vector<std::string>& foot_links) {
    const std::vector<std::string>& joint_names = model.joint_names();
    MujocoUrdfLoader loader(urdf_path, model);
    inertia_discrepancy_ = loader.inertia_discrepancy();
    m_ = loader.Release().release();
    d_ = mj_makeData(m_);
    mj_setConst(m_, d_);
    nv_ = m_->nv;
    for (const std::string& j : joint_names) {
      const int id = mj_name2id(m_, mjOBJ_JOINT, j.c_str());
      if (id < 0) throw std::runtime_error("MuJoCo has no joint " + j);
      qpos_index_.push_back(m_->jnt_qposadr[id]);
      dof_index_.push_back(m_->jnt_dofadr[id]);
    }
    for (const std::string& f : foot_links) {
      const int b = mj_name2id(m_, mjOBJ_BODY, f.c_str());
      if (b < 0) throw std::runtime_error("MuJoCo has no body " + f);
      int geom = -1;
      for (int g = 0; g < m_->ngeom; ++g) {
        if (m_->geom_bodyid[g] == b && m_->geom_type[g] == mjGEOM_SPHERE) geom = g;
      }
      foot_geom_.push_back(geom);
    }
    root_ = 1;
  }

  ~MujocoReference() {
    mj_deleteData(d_);
    mj_deleteModel(m_);
  }

  // Sets the state from our (q, v) and runs mj_forward.
  void Set(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    const int n = static_cast<int>(qpos_index_.size());
    const Eigen::Quaterniond quat = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized();
    const Eigen::Matrix3d r = quat.toRotationMatrix();
    for (int i = 0; i < 3; ++i) d_->qpos[i] = q[i];
    d_->qpos[3] = quat.w();
    d_->qpos[4] = quat.x();
    d_->qpos[5] = quat.y();
    d_->qpos[6] = quat.z();
    const Eigen::Vector3d w_body = r.transpose() * v.head<3>();
    for (int i = 0; i < 3; ++i) {
      d_->qvel[i] = v[3 + i];
      d_->qvel[3 + i] = w_body[i];
    }
    for (int i = 0; i < n; ++i) {
      d_->qpos[qpos_index_[i]] = q[7 + i];
      d_->qvel[dof_index_[i]] = v[6 + i];
    }
    mj_forward(m_, d_);
    mj_subtreeVel(m_, d_);
    // T: ours = T * mujoco (columns in MuJoCo dof order, rows in ours).
    t_ = Eigen::MatrixXd::Zero(nv_, nv_);
    t_.block<3, 3>(0, 3) = r;
    t_.block<3, 3>(3, 0).setIdentity();
    for (int i = 0; i < n; ++i) t_(6 + i, dof_index_[i]) = 1.0;
  }

  const Eigen::MatrixXd& T() const { return t_; }

  Eigen::MatrixXd MassMatrix() const {
    MatrixRM m(nv_, nv_);
    mj_fullM(m_, m.data(), d_->qM);
    return m;
  }
  Eigen::VectorXd Bias() const { return Eigen::Map<const Eigen::VectorXd>(d_->qfrc_bias, nv_); }

  Eigen::Vector3d FootPosition(int foot) const {
    return Eigen::Map<const Eigen::Vector3d>(d_->geom_xpos + 3 * foot_geom_[foot]);
  }
  Eigen::MatrixXd FootJacobian(int foot) const {
    MatrixRM jac(3, nv_);
    mj_jacGeom(m_, d_, jac.data(), nullptr, foot_geom_[foot]);
    return jac;
  }
  // Classical acceleration of the foot centre with qacc = 0 and no gravity.
  Eigen::Vector3d FootJacobianDotV(int foot) {
    mjtNum gravity[3];
    std::memcpy(gravity, m_->opt.gravity, sizeof(gravity));
    std::memset(m_->opt.gravity, 0, sizeof(gravity));
    for (int i = 0; i < nv_; ++i) d_->qacc[i] = 0.0;
    mj_rnePostConstraint(m_, d_);
    mjtNum acc[6];
    mj_objectAcceleration(m_, d_, mjOBJ_GEOM, foot_geom_[foot], acc, 0);
    std::memcpy(m_->opt.gravity, gravity, sizeof(gravity));
    return Eigen::Vector3d(acc[3], acc[4], acc[5]);
  }
  Eigen::Vector3d Com() const {
    return Eigen::Map<const Eigen::Vector3d>(d_->subtree_com + 3 * root_);
  }
  Eigen::MatrixXd ComJacobian() const {
    MatrixRM jac(3, nv_);
    mj_jacSubtreeCom(m_, d_, jac.data(), root_);
    return jac;
  }
  Eigen::Vector3d AngularMomentumAboutCom() const {
    return Eigen::Map<const Eigen::Vector3d>(d_->subtree_angmom + 3 * root_);
  }
  Eigen::Vector3d LinearMomentum() const {
    return Eigen::Map<const Eigen::Vector3d>(d_->subtree_linvel + 3 * root_) * m_->body_subtreemass[root_];
  }
  // Locked inertia about the CoM, world axes, summed from MuJoCo's body frames.
  Eigen::Matrix3d CentroidalInertia() const {
    const Eigen::Vector3d c = Com();
    Eigen::Matrix3d total = Eigen::Matrix3d::Zero();
    for (int b = 1; b < m_->nbody; ++b) {
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(d_->ximat + 9 * b);
      const Eigen::Vector3d diag = Eigen::Map<const Eigen::Vector3d>(m_->body_inertia + 3 * b);
      const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(d_->xipos + 3 * b) - c;
      const double mass = m_->body_mass[b];
      total += r * diag.asDiagonal() * r.transpose() +
               mass * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose());
    }
    return total;
  }
  double TotalMass() const { return m_->body_subtreemass[root_]; }
  // Largest relative difference of MuJoCo's own link inertia tensors from the URDF's.
  double inertia_discrepancy() const { return inertia_discrepancy_; }

 private:
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  int nv_ = 0;
  int root_ = 1;
  double inertia_discrepancy_ = 0.0;
  std::vector<int> qpos_index_, dof_index_, foot_geom_;
  Eigen::MatrixXd t_;
};

}  // namespace braver::testing
