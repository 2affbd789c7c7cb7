#include "plants/mujoco_urdf_loader.h"

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read the URDF file '" + path + "' (MuJoCo plant)");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void Copy(mjtNum* dst, const mjtNum* src, int n) { std::memcpy(dst, src, n * sizeof(mjtNum)); }

// Body b's mass properties from `inertial` (body frame), with an accurate principal
// decomposition of its inertia tensor (MuJoCo's own is good to ~1e-8 relative only).
void SetInertial(mjModel* m, int b, const UrdfInertial& inertial, bool with_mass) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertial.inertia);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) *= -1.0;
  const Eigen::Quaterniond q(axes);
  m->body_iquat[4 * b] = q.w();
  m->body_iquat[4 * b + 1] = q.x();
  m->body_iquat[4 * b + 2] = q.y();
  m->body_iquat[4 * b + 3] = q.z();
  for (int i = 0; i < 3; ++i) m->body_inertia[3 * b + i] = eig.eigenvalues()[i];
  if (!with_mass) return;
  m->body_mass[b] = inertial.mass;
  for (int i = 0; i < 3; ++i) m->body_ipos[3 * b + i] = inertial.com[i];
}

// The MJCF text of `m`, the model MuJoCo loaded last (mj_saveLastXML, through the file `path`).
std::string SavedXml(const mjModel& m, const std::string& path) {
  char error[1000] = "";
  if (!mj_saveLastXML(path.c_str(), &m, error, sizeof(error))) {
    throw std::runtime_error(std::string("mj_saveLastXML: ") + error);
  }
  std::ifstream saved(path);
  std::stringstream text;
  text << saved.rdbuf();
  std::remove(path.c_str());
  return text.str();
}

int BodyId(const mjModel* m, const std::string& name) {
  const int b = mj_name2id(m, mjOBJ_BODY, name.c_str());
  if (b < 0) throw std::runtime_error("MuJoCo has no body " + name);
  return b;
}

}  // namespace

MjModelPtr MujocoUrdfLoader::LoadText(const std::string& name, const std::string& text) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(text.size()));
  const int file = mj_findFileVFS(vfs.get(), name.c_str());
  std::memcpy(vfs->filedata[file], text.data(), text.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name.c_str(), vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw std::runtime_error(std::string("MuJoCo: ") + error);
  return MjModelPtr(m);
}

MujocoUrdfLoader::MujocoUrdfLoader(const std::string& urdf_path, const UrdfModel& model,
                                   const MujocoUrdfOptions& options) {
  // mj_saveLastXML saves MuJoCo's global "last loaded model": load and save under one lock.
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  std::string urdf = ReadFile(urdf_path);
  const size_t robot = urdf.find("<robot");
  if (robot == std::string::npos) throw InputError("'" + urdf_path + "' has no <robot> element");
  urdf.insert(urdf.find('>', robot) + 1,
              "<mujoco><compiler discardvisual=\"true\" fusestatic=\"false\"/></mujoco>");
  const MjModelPtr fixed = LoadText("robot.urdf", urdf);
  const std::string path = "/tmp/braver_mujoco_" + std::to_string(getpid()) + "_" +
                           std::to_string(reinterpret_cast<std::uintptr_t>(this)) + ".xml";
  std::string mjcf = SavedXml(*fixed, path);
  const size_t world = mjcf.find("<worldbody");
  const size_t body = mjcf.find("<body", world);
  if (world == std::string::npos || body == std::string::npos) {
    throw std::runtime_error("MuJoCo saved '" + urdf_path + "' without a root body");
  }
  mjcf.insert(mjcf.find('>', body) + 1, options.root_joint);
  if (options.fuse_fixed_links) {
    if (options.root_joint.empty()) throw std::runtime_error("MuJoCo: fuse_fixed_links needs a root joint");
    const size_t compiler = mjcf.find("<compiler");
    if (compiler == std::string::npos) throw std::runtime_error("MuJoCo saved '" + urdf_path + "' without <compiler>");
    mjcf.insert(compiler + 9, " fusestatic=\"true\"");
  }
  mjcf.insert(mjcf.rfind("</worldbody>"), options.world_xml);
  // MuJoCo merges no links of a model with a <contact> section: merge first, then add it.
  if (options.fuse_fixed_links) mjcf = SavedXml(*LoadText("robot.xml", mjcf), path);
  mjcf.insert(mjcf.rfind("</mujoco>"), options.model_xml);
  model_ = LoadText("robot.xml", mjcf);
  mjModel* m = model_.get();
  for (const UrdfLink& link : model.links()) {
    if (!link.has_inertial) continue;
    const int b = BodyId(fixed.get(), link.name);
    const Eigen::Quaterniond iq(fixed->body_iquat[4 * b], fixed->body_iquat[4 * b + 1], fixed->body_iquat[4 * b + 2],
                                fixed->body_iquat[4 * b + 3]);
    const Eigen::Matrix3d r = iq.normalized().toRotationMatrix();
    const Eigen::Vector3d diag = Eigen::Map<const Eigen::Vector3d>(fixed->body_inertia + 3 * b);
    const Eigen::Matrix3d mine = r * diag.asDiagonal() * r.transpose();
    const Eigen::Matrix3d& exact = link.inertial.inertia;
    inertia_discrepancy_ =
        std::max(inertia_discrepancy_, (mine - exact).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff());
  }
  if (inertia_discrepancy_ > 1e-6) {
    char text[100];
    std::snprintf(text, sizeof(text), "%.3e", inertia_discrepancy_);
    throw std::runtime_error(std::string("MuJoCo's link inertias differ from the URDF's by ") + text +
                             " (relative)");
  }
  if (options.fuse_fixed_links) {
    SetMergedBodies(model);
    return;
  }
  const int root_joints = m->njnt > 0 && m->jnt_bodyid[0] == 1 && !options.root_joint.empty() ? 1 : 0;
  // MuJoCo numbers geoms body by body: the world's first, then the robot's, then world_xml's bodies'.
  int g0 = 0;
  while (g0 < m->ngeom && m->geom_bodyid[g0] == 0) ++g0;
  if (m->nbody < fixed->nbody || g0 + fixed->ngeom > m->ngeom ||
      (fixed->ngeom > 0 && m->geom_bodyid[g0 + fixed->ngeom - 1] >= fixed->nbody)) {
    throw std::runtime_error("MuJoCo models of '" + urdf_path + "' differ in structure");
  }
  robot_bodies_ = fixed->nbody - 1;
  const int nb = fixed->nbody;
  Copy(m->body_pos, fixed->body_pos, 3 * nb);
  Copy(m->body_quat, fixed->body_quat, 4 * nb);
  Copy(m->body_ipos, fixed->body_ipos, 3 * nb);
  Copy(m->body_iquat, fixed->body_iquat, 4 * nb);
  Copy(m->body_mass, fixed->body_mass, nb);
  Copy(m->body_inertia, fixed->body_inertia, 3 * nb);
  Copy(m->jnt_pos + 3 * root_joints, fixed->jnt_pos, 3 * fixed->njnt);
  Copy(m->jnt_axis + 3 * root_joints, fixed->jnt_axis, 3 * fixed->njnt);
  Copy(m->geom_pos + 3 * g0, fixed->geom_pos, 3 * fixed->ngeom);
  Copy(m->geom_quat + 4 * g0, fixed->geom_quat, 4 * fixed->ngeom);
  Copy(m->geom_size + 3 * g0, fixed->geom_size, 3 * fixed->ngeom);
  for (const UrdfLink& link : model.links()) {
    if (link.has_inertial) SetInertial(m, BodyId(m, link.name), link.inertial, false);
  }
}

int MujocoUrdfLoader::FootGeom(const mjModel& m, const UrdfModel& model, const FootSphere& f) {
  int link = 0;
  while (link < static_cast<int>(model.links().size()) && model.links()[link].name != f.link) ++link;
  int b = mj_name2id(&m, mjOBJ_BODY, f.link.c_str());
  Eigen::Vector3d center = f.center;  // in the frame of MuJoCo's body b
  if (b >= 0 && link < static_cast<int>(model.links().size())) {
    center = model.link_in_body(link).inverse() * f.center;
  } else {
    b = mj_name2id(&m, mjOBJ_BODY, model.bodies()[f.body].name.c_str());
  }
  int geom = -1;
  double best = 1e-4;  // m: the saved MJCF's ~6 digits
  for (int g = 0; g < m.ngeom; ++g) {
    if (b < 0 || m.geom_bodyid[g] != b || m.geom_type[g] != mjGEOM_SPHERE) continue;
    const double d = (Eigen::Map<const Eigen::Vector3d>(m.geom_pos + 3 * g) - center).norm();
    if (d < best) {
      best = d;
      geom = g;
    }
  }
  if (geom < 0) throw std::runtime_error("MuJoCo has no sphere on the foot link '" + f.link + "'");
  return geom;
}

void MujocoUrdfLoader::KeepFootWeights(const UrdfModel& model, mjModel* m, mjData* d) {
  mju_copy(d->qpos, m->qpos0, m->nq);
  mj_fwdPosition(m, d);
  std::vector<mjtNum> jac(3 * m->nv), minv_jac(3 * m->nv);
  for (const FootSphere& f : model.feet()) {
    if (mj_name2id(m, mjOBJ_BODY, f.link.c_str()) >= 0) continue;  // a body of its own
    int link = 0;
    while (model.links()[link].name != f.link) ++link;
    const int b = m->geom_bodyid[FootGeom(*m, model, f)];
    const Eigen::Vector3d com_local = model.link_in_body(link) * model.links()[link].inertial.com;
    Eigen::Vector3d com;
    mj_local2Global(d, com.data(), nullptr, com_local.data(), nullptr, b, 0);
    mj_jac(m, d, jac.data(), nullptr, com.data(), b);
    for (int r = 0; r < 3; ++r) mj_solveM(m, d, minv_jac.data() + r * m->nv, jac.data() + r * m->nv, 1);
    m->body_invweight0[2 * b] = mju_dot(jac.data(), minv_jac.data(), 3 * m->nv) / 3.0;
  }
}

void MujocoUrdfLoader::SetMergedBodies(const UrdfModel& model) {
  mjModel* m = model_.get();
  const std::vector<UrdfBody>& bodies = model.bodies();
  robot_bodies_ = static_cast<int>(bodies.size());
  for (size_t i = 0; i < bodies.size(); ++i) {
    const UrdfBody& body = bodies[i];
    const int b = BodyId(m, body.name);
    if (b > robot_bodies_ || (i == 0) != (b == 1) ||
        (i > 0 && m->body_parentid[b] != BodyId(m, bodies[body.parent].name))) {
      throw std::runtime_error("MuJoCo merged the links of '" + model.source() + "' into other bodies than UrdfModel");
    }
    SetInertial(m, b, body.inertial, true);
    if (i == 0) continue;
    const Eigen::Vector3d p = body.joint.parent_to_child.translation();
    const Eigen::Quaterniond q(body.joint.parent_to_child.rotation());
    const mjtNum quat[4] = {q.w(), q.x(), q.y(), q.z()};
    Copy(m->body_pos + 3 * b, p.data(), 3);
    Copy(m->body_quat + 4 * b, quat, 4);
    const int j = mj_name2id(m, mjOBJ_JOINT, body.joint.name.c_str());
    if (j < 0 || m->jnt_bodyid[j] != b) throw std::runtime_error("MuJoCo has no joint " + body.joint.name + " on " + body.name);
    mju_zero3(m->jnt_pos + 3 * j);  // a URDF joint sits at its child frame's origin
    Copy(m->jnt_axis + 3 * j, body.joint.axis.data(), 3);
  }
  for (const FootSphere& f : model.feet()) {
    const int geom = FootGeom(*m, model, f);
    Copy(m->geom_pos + 3 * geom, f.center.data(), 3);
    m->geom_size[3 * geom] = f.radius;
  }
}

}  // namespace braver
