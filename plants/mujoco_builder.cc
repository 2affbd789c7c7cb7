#include "plants/mujoco_builder.h"

#include <cstdio>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "plants/plant_simulation.h"

namespace braver {
namespace {

std::string Num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The inertia of `a` and `b` together about their joint CoM, as mass, CoM and a principal
// frame (quaternion w x y z) with the principal moments, all in the body frame.
void Merge(const UrdfInertial& a, const UrdfInertial& b, mjModel* m, int body) {
  const double mass = a.mass + b.mass;
  const Eigen::Vector3d com = (a.mass * a.com + b.mass * b.com) / mass;
  auto shifted = [&com](const UrdfInertial& x) {
    const Eigen::Vector3d d = x.com - com;
    return Eigen::Matrix3d(x.inertia + x.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  const Eigen::Matrix3d inertia = shifted(a) + shifted(b);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) *= -1.0;
  const Eigen::Quaterniond q(axes);
  m->body_mass[body] = mass;
  for (int i = 0; i < 3; ++i) {
    m->body_ipos[3 * body + i] = com[i];
    m->body_inertia[3 * body + i] = eig.eigenvalues()[i];
  }
  m->body_iquat[4 * body] = q.w();
  m->body_iquat[4 * body + 1] = q.x();
  m->body_iquat[4 * body + 2] = q.y();
  m->body_iquat[4 * body + 3] = q.z();
}

}  // namespace

MujocoBuilder::MujocoBuilder(const std::string& urdf_path, const UrdfModel& model, const PlantConfig& config,
                             double torso_height)
    : urdf_path_(urdf_path), model_(model), config_(config), torso_height_(torso_height) {}

MjModelPtr MujocoBuilder::Build(bool with_box) const {
  MujocoUrdfOptions options;
  switch (config_.gantry) {
    case Gantry::kNone: options.root_joint = "<freejoint name=\"braver_root\"/>"; break;
    case Gantry::kVerticalOnly: options.root_joint = "<joint name=\"braver_root\" type=\"slide\" axis=\"0 0 1\"/>"; break;
    case Gantry::kFixedTorso: options.root_joint = ""; break;
  }
  options.world_xml = "<geom name=\"braver_ground\" type=\"plane\" size=\"0 0 1\"/>";
  if (config_.cart.enabled) {
    const double m = config_.cart.mass;
    options.world_xml += "<body name=\"braver_cart\" pos=\"0 0 " + Num(config_.cart.attachment_height) + "\">" +
                         "<joint name=\"braver_cart_x\" type=\"slide\" axis=\"1 0 0\"/>" +
                         "<joint name=\"braver_cart_y\" type=\"slide\" axis=\"0 1 0\"/>" +
                         "<inertial pos=\"0 0 0\" mass=\"" + Num(m) + "\" diaginertia=\"" + Num(m / 12.0 * (0.09 + 0.04)) +
                         " " + Num(m / 12.0 * (0.16 + 0.04)) + " " + Num(m / 12.0 * (0.16 + 0.09)) + "\"/></body>";
  }
  // One predefined pair per foot (ground with itself here; set to the foot's sphere below): the
  // only pairs that collide, so MuJoCo's broadphase is skipped (mjCOL_PAIR).
  options.model_xml = "<contact>";
  for (size_t f = 0; f < model_.feet().size(); ++f) {
    options.model_xml += "<pair geom1=\"braver_ground\" geom2=\"braver_ground\"/>";
  }
  options.model_xml += "</contact>";
  options.fuse_fixed_links = !options.root_joint.empty();  // fewer bodies to step
  MujocoUrdfLoader loader(urdf_path_, model_, options);
  MjModelPtr model = loader.Release();
  mjModel* m = model.get();

  m->opt.timestep = config_.integrator.max_step;
  m->opt.integrator = config_.integrator.kind == PlantIntegrator::kRungeKutta4 ? mjINT_RK4 : mjINT_EULER;
  m->opt.cone = config_.mujoco.elliptic_cone ? mjCONE_ELLIPTIC : mjCONE_PYRAMIDAL;
  m->opt.gravity[0] = m->opt.gravity[1] = 0.0;
  m->opt.gravity[2] = config_.gravity ? -config_.gravity_magnitude : 0.0;
  if (!config_.contact.enabled) m->opt.disableflags |= mjDSBL_CONTACT;
  // No passive forces (no joint damping, springs or fluid: mj_passive would add zeros); the
  // energies are computed on request (MujocoPlant), not at every step.
  m->opt.disableflags |= mjDSBL_PASSIVE;
  for (int j = 0; j < m->njnt; ++j) {
    m->jnt_limited[j] = 0;
    m->jnt_stiffness[j] = 0.0;
  }
  for (int j = 0; j < m->nv; ++j) {
    m->dof_damping[j] = 0.0;
    m->dof_frictionloss[j] = 0.0;
    m->dof_armature[j] = 0.0;
  }

  auto set_contact = [&](int g, int contype, int conaffinity) {
    m->geom_contype[g] = contype;
    m->geom_conaffinity[g] = conaffinity;
    m->geom_condim[g] = 3;
    m->geom_friction[3 * g] = config_.contact.friction;
    m->geom_friction[3 * g + 1] = m->geom_friction[3 * g + 2] = 0.0;
    m->geom_solref[mjNREF * g] = config_.mujoco.timeconst;
    m->geom_solref[mjNREF * g + 1] = config_.mujoco.dampratio;
    for (int i = 0; i < 3; ++i) m->geom_solimp[mjNIMP * g + i] = config_.mujoco.solimp[i];
    m->geom_margin[g] = 0.0;
    m->geom_gap[g] = 0.0;
  };
  for (int g = 0; g < m->ngeom; ++g) m->geom_contype[g] = m->geom_conaffinity[g] = 0;
  const int ground = mj_name2id(m, mjOBJ_GEOM, "braver_ground");
  set_contact(ground, 0, 1);
  int pair = 0;
  for (const FootSphere& f : model_.feet()) {
    const int geom = MujocoUrdfLoader::FootGeom(*m, model_, f);
    set_contact(geom, 1, 0);
    // The foot's pair: the parameters MuJoCo mixes from the two geoms' (equal) ones.
    const int p = pair++;
    m->pair_geom1[p] = ground;  // the plane first, as MuJoCo orders a plane-sphere contact
    m->pair_geom2[p] = geom;
    m->pair_signature[p] = ((m->geom_bodyid[ground] + 1) << 16) + m->geom_bodyid[geom] + 1;
    m->pair_dim[p] = m->geom_condim[geom];
    m->pair_margin[p] = m->pair_gap[p] = 0.0;
    m->pair_friction[5 * p] = m->pair_friction[5 * p + 1] = config_.contact.friction;
    for (int i = 2; i < 5; ++i) m->pair_friction[5 * p + i] = 0.0;
    for (int i = 0; i < mjNREF; ++i) m->pair_solref[mjNREF * p + i] = m->geom_solref[mjNREF * geom + i];
    for (int i = 0; i < mjNIMP; ++i) m->pair_solimp[mjNIMP * p + i] = m->geom_solimp[mjNIMP * geom + i];
  }
  m->opt.collision = mjCOL_PAIR;
  if (config_.gantry == Gantry::kFixedTorso) m->body_pos[3 * 1 + 2] = torso_height_;
  if (with_box) {
    UrdfInertial torso;
    torso.mass = m->body_mass[1];
    torso.com = Eigen::Map<const Eigen::Vector3d>(m->body_ipos + 3);
    const Eigen::Quaterniond iq(m->body_iquat[4], m->body_iquat[5], m->body_iquat[6], m->body_iquat[7]);
    const Eigen::Matrix3d r = iq.normalized().toRotationMatrix();
    torso.inertia = r * Eigen::Map<const Eigen::Vector3d>(m->body_inertia + 3).asDiagonal() * r.transpose();
    Merge(torso, BoxInertial(config_.box), m, 1);
  }
  return model;
}

}  // namespace braver
