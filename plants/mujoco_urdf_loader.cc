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
  char error[1000] = "";
  if (!mj_saveLastXML(path.c_str(), fixed.get(), error, sizeof(error))) {
    throw std::runtime_error(std::string("mj_saveLastXML: ") + error);
  }
  std::ifstream saved(path);
  std::stringstream mjcf_text;
  mjcf_text << saved.rdbuf();
  std::remove(path.c_str());
  std::string mjcf = mjcf_text.str();
  const size_t world = mjcf.find("<worldbody");
  const size_t body = mjcf.find("<body", world);
  if (world == std::string::npos || body == std::string::npos) {
    throw std::runtime_error("MuJoCo saved '" + urdf_path + "' without a root body");
  }
  mjcf.insert(mjcf.find('>', body) + 1, options.root_joint);
  mjcf.insert(mjcf.rfind("</worldbody>"), options.world_xml);
  mjcf.insert(mjcf.rfind("</mujoco>"), options.model_xml);
  model_ = LoadText("robot.xml", mjcf);
  mjModel* m = model_.get();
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
    if (!link.has_inertial) continue;
    const int b = mj_name2id(m, mjOBJ_BODY, link.name.c_str());
    if (b < 0) throw std::runtime_error("MuJoCo has no body " + link.name);
    const Eigen::Quaterniond iq(m->body_iquat[4 * b], m->body_iquat[4 * b + 1], m->body_iquat[4 * b + 2],
                                m->body_iquat[4 * b + 3]);
    const Eigen::Matrix3d r = iq.normalized().toRotationMatrix();
    const Eigen::Vector3d diag = Eigen::Map<const Eigen::Vector3d>(m->body_inertia + 3 * b);
    const Eigen::Matrix3d mine = r * diag.asDiagonal() * r.transpose();
    const Eigen::Matrix3d& exact = link.inertial.inertia;
    inertia_discrepancy_ =
        std::max(inertia_discrepancy_, (mine - exact).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(exact);
    Eigen::Matrix3d axes = eig.eigenvectors();
    if (axes.determinant() < 0) axes.col(2) *= -1.0;
    const Eigen::Quaterniond q(axes);
    m->body_iquat[4 * b] = q.w();
    m->body_iquat[4 * b + 1] = q.x();
    m->body_iquat[4 * b + 2] = q.y();
    m->body_iquat[4 * b + 3] = q.z();
    for (int i = 0; i < 3; ++i) m->body_inertia[3 * b + i] = eig.eigenvalues()[i];
  }
  if (inertia_discrepancy_ > 1e-6) {
    char text[100];
    std::snprintf(text, sizeof(text), "%.3e", inertia_discrepancy_);
    throw std::runtime_error(std::string("MuJoCo's link inertias differ from the URDF's by ") + text +
                             " (relative)");
  }
}

}  // namespace braver
