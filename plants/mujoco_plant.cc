#include "plants/mujoco_plant.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "plants/foot_contact_model.h"
#include "plants/mujoco_builder.h"
#include "systems/model/robot_model.h"
#include "plants/rope.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

using RowMatrix3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

Eigen::Vector3d Vec(const mjtNum* p) { return Eigen::Vector3d(p[0], p[1], p[2]); }
Eigen::Matrix3d Rot(const mjData* d, int body) { return Eigen::Map<const RowMatrix3>(d->xmat + 9 * body); }

// [angular; linear] velocity (world axes) of body `b`'s frame origin.
void BodyVelocity(const mjModel* m, const mjData* d, int b, Eigen::Vector3d* w, Eigen::Vector3d* v) {
  mjtNum res[6];
  mj_objectVelocity(m, d, mjOBJ_XBODY, b, res, 0);
  *w = Vec(res);
  *v = Vec(res + 3);
}

// d->cacc of body 1 (the torso), as mj_rnePostConstraint computes it for every body (world
// cacc = [0; -gravity], then cacc_b = cacc_parent + cdof_dot qvel + cdof qacc over b's dofs;
// com-based spatial acceleration, world axes): the one body whose acceleration the outputs
// read (mj_objectAcceleration). Needs the velocity stage and qacc.
void TorsoComAcceleration(const mjModel* m, mjData* d) {
  mjtNum* a = d->cacc + 6;
  mju_zero(a, 6);
  if (!(m->opt.disableflags & mjDSBL_GRAVITY)) mju_scl3(a + 3, m->opt.gravity, -1.0);
  for (int j = m->body_dofadr[1]; j < m->body_dofadr[1] + m->body_dofnum[1]; ++j) {
    mju_addToScl(a, d->cdof_dot + 6 * j, d->qvel[j], 6);
    mju_addToScl(a, d->cdof + 6 * j, d->qacc[j], 6);
  }
}

}  // namespace

struct MujocoPlant::Impl {
  UrdfModel model;
  PlantConfig config;
  mutable RobotModel kinematics;  // for standing configurations
  MjModelPtr bare_model, boxed_model;
  MjDataPtr bare_data, boxed_data;
  mjModel* m = nullptr;  // the active model and data
  mjData* d = nullptr;
  bool ready = false;  // d holds the position and velocity stages of its current state

  Eigen::VectorXd tau;
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
  double gravity = 0.0;

  int root_q = -1, root_v = -1;  // root joint addresses (-1: welded)
  std::vector<int> joint_q, joint_v, foot_geom;
  int cart = -1, cart_q = -1, cart_v = -1;
  int robot_bodies = 0;
  std::vector<double> body_mass;          // robot bodies 1..robot_bodies (bare model)
  std::vector<Eigen::Vector3d> body_com;  // body frame (bare model)
  Eigen::Vector3d torso_com = Eigen::Vector3d::Zero();  // CoM of the torso body (root and fixed links), torso frame
  UrdfInertial box;
  PlantState out;
  long steps = 0;

  Impl(const PlantConfig& c)
      : model(UrdfModel::FromFile(c.urdf_path.empty() ? UrdfModel::BraverUrdfPath() : c.urdf_path)),
        config(c),
        kinematics(model) {
    config.engine = PlantEngine::kMujoco;
    ValidatePlantConfig(config);
    const int n = model.num_joints();
    tau = Eigen::VectorXd::Zero(n);
    gravity = config.gravity ? config.gravity_magnitude : 0.0;
    const Eigen::VectorXd joints = InitialJointPositions(model, config);
    Eigen::VectorXd q = braver::StandingConfiguration(model, &kinematics, joints, 0.0);
    if (config.initial_torso_height >= 0.0) q[2] = config.initial_torso_height;

    const std::string path = config.urdf_path.empty() ? UrdfModel::BraverUrdfPath() : config.urdf_path;
    const MujocoBuilder builder(path, model, config, q[2]);
    bare_model = builder.Build(false);
    bare_data.reset(mj_makeData(bare_model.get()));
    mj_setConst(bare_model.get(), bare_data.get());
    MujocoUrdfLoader::KeepFootWeights(model, bare_model.get(), bare_data.get());
    if (config.box.enabled) {
      box = BoxInertial(config.box);
      boxed_model = builder.Build(true);
      boxed_data.reset(mj_makeData(boxed_model.get()));
      mj_setConst(boxed_model.get(), boxed_data.get());
      MujocoUrdfLoader::KeepFootWeights(model, boxed_model.get(), boxed_data.get());
    }
    const mjModel* mm = bare_model.get();
    if (config.gantry != Gantry::kFixedTorso) {
      root_q = mm->jnt_qposadr[0];
      root_v = mm->jnt_dofadr[0];
    }
    for (const std::string& name : model.joint_names()) {
      const int j = mj_name2id(mm, mjOBJ_JOINT, name.c_str());
      if (j < 0) throw std::runtime_error("MuJoCo has no joint '" + name + "'");
      joint_q.push_back(mm->jnt_qposadr[j]);
      joint_v.push_back(mm->jnt_dofadr[j]);
    }
    for (const FootSphere& f : model.feet()) foot_geom.push_back(MujocoUrdfLoader::FootGeom(*mm, model, f));
    if (config.cart.enabled) {
      cart = mj_name2id(mm, mjOBJ_BODY, "braver_cart");
      const int j = mj_name2id(mm, mjOBJ_JOINT, "braver_cart_x");
      cart_q = mm->jnt_qposadr[j];
      cart_v = mm->jnt_dofadr[j];
    }
    // Robot bodies: 1 .. robot_bodies, the URDF's merged bodies (MujocoBuilder), or its links when
    // the root is welded (then MuJoCo keeps fixed links as bodies of their own).
    while (robot_bodies + 1 < mm->nbody && mm->body_rootid[robot_bodies + 1] == 1) ++robot_bodies;
    for (int b = 1; b <= robot_bodies; ++b) {
      body_mass.push_back(mm->body_mass[b]);
      body_com.push_back(Vec(mm->body_ipos + 3 * b));
    }
    torso_com = model.bodies()[0].inertial.com;  // the torso body with the links fixed to it

    out.q = Eigen::VectorXd::Zero(7 + n);
    out.v = Eigen::VectorXd::Zero(6 + n);
    out.joint_positions = Eigen::VectorXd::Zero(n);
    out.joint_velocities = Eigen::VectorXd::Zero(n);
    out.joint_torques = Eigen::VectorXd::Zero(n);
    const size_t nf = model.feet().size();
    out.contact_forces.assign(nf, Eigen::Vector3d::Zero());
    out.contact_points.assign(nf, Eigen::Vector3d::Zero());
    out.in_contact.assign(nf, false);
    out.mass = model.total_mass();
    SetState(0.0, q, Eigen::VectorXd::Zero(6 + n));
  }

  bool BoxAttachedAt(double t) const {
    return config.box.enabled && t >= config.box.start && t < config.box.start + config.box.duration;
  }

  void Activate(bool boxed) {
    m = boxed ? boxed_model.get() : bare_model.get();
    d = boxed ? boxed_data.get() : bare_data.get();
  }

  void SetState(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    const int n = model.num_joints();
    if (q.size() != 7 + n || v.size() != 6 + n) {
      throw std::invalid_argument("MujocoPlant::SetState: q must have " + std::to_string(7 + n) + " entries and v " +
                                  std::to_string(6 + n));
    }
    Activate(BoxAttachedAt(t));
    mj_resetData(m, d);
    d->time = t;
    if (config.gantry == Gantry::kNone) {
      const Eigen::Quaterniond quat = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized();
      const Eigen::Vector3d w_body = quat.toRotationMatrix().transpose() * v.head<3>();
      for (int i = 0; i < 3; ++i) {
        d->qpos[root_q + i] = q[i];
        d->qvel[root_v + i] = v[3 + i];
        d->qvel[root_v + 3 + i] = w_body[i];
      }
      d->qpos[root_q + 3] = quat.w();
      d->qpos[root_q + 4] = quat.x();
      d->qpos[root_q + 5] = quat.y();
      d->qpos[root_q + 6] = quat.z();
    } else if (config.gantry == Gantry::kVerticalOnly) {
      d->qpos[root_q] = q[2];
      d->qvel[root_v] = v[5];
    }
    for (int i = 0; i < n; ++i) {
      d->qpos[joint_q[i]] = q[7 + i];
      d->qvel[joint_v[i]] = v[6 + i];
    }
    if (cart >= 0) {
      mj_kinematics(m, d);
      const Eigen::Matrix3d r = Rot(d, 1);
      const Eigen::Vector3d a = Vec(d->xpos + 3) + r * config.cart.torso_attachment;
      const Eigen::Vector3d start = CartStartPosition(config.cart, a, r.col(0));
      d->qpos[cart_q] = start.x();
      d->qpos[cart_q + 1] = start.y();
    }
    ready = false;
    Finish();
  }

  struct RopeEval {
    RopeForce rope;
    Eigen::Vector3d torso_point, cart_point, cart_velocity, cart_friction;
  };

  // Needs the position and velocity stages.
  RopeEval EvalRope() const {
    RopeEval e;
    const Eigen::Matrix3d r = Rot(d, 1);
    const Eigen::Vector3d origin = Vec(d->xpos + 3);
    e.torso_point = origin + r * config.cart.torso_attachment;
    Eigen::Vector3d w, v;
    BodyVelocity(m, d, 1, &w, &v);
    const Eigen::Vector3d torso_velocity = v + w.cross(e.torso_point - origin);
    e.cart_point = Eigen::Vector3d(d->qpos[cart_q], d->qpos[cart_q + 1], config.cart.attachment_height);
    e.cart_velocity = Eigen::Vector3d(d->qvel[cart_v], d->qvel[cart_v + 1], 0.0);
    e.rope = Rope(config.cart).Calc(e.torso_point, torso_velocity, e.cart_point, e.cart_velocity);
    const double normal = config.cart.mass * gravity + e.rope.on_a.z();
    e.cart_friction = FootContactModel::Friction(config.cart.friction, normal, e.cart_velocity,
                                                 config.cart.transition_velocity);
    return e;
  }

  // The held inputs and the props' forces at the current state (position and velocity stages).
  void ApplyForces() {
    mju_zero(d->qfrc_applied, m->nv);
    mju_zero(d->xfrc_applied, 6 * m->nbody);
    for (size_t i = 0; i < joint_v.size(); ++i) d->qfrc_applied[joint_v[i]] = tau[i];
    // xfrc_applied acts at the body's CoM (xipos): move the wrench from the torso link's CoM.
    const Eigen::Vector3d link_com = Vec(d->xpos + 3) + Rot(d, 1) * torso_com;
    const Eigen::Vector3d moment = torque + (link_com - Vec(d->xipos + 3)).cross(force);
    for (int i = 0; i < 3; ++i) {
      d->xfrc_applied[6 + i] = force[i];
      d->xfrc_applied[9 + i] = moment[i];
    }
    if (cart >= 0) {
      const RopeEval e = EvalRope();
      const mjtNum zero[3] = {0, 0, 0};
      mj_applyFT(m, d, e.rope.on_a.data(), zero, e.torso_point.data(), 1, d->qfrc_applied);
      const Eigen::Vector3d on_cart = -e.rope.on_a + e.cart_friction;
      d->qfrc_applied[cart_v] += on_cart.x();
      d->qfrc_applied[cart_v + 1] += on_cart.y();
    }
  }

  void Step(double h) {
    if (!ready) mj_step1(m, d);
    ApplyForces();
    const double saved = m->opt.timestep;
    m->opt.timestep = h;
    if (config.integrator.kind == PlantIntegrator::kRungeKutta4) {
      mj_step(m, d);
    } else {
      mj_step2(m, d);
    }
    m->opt.timestep = saved;
    ready = false;
    ++steps;
  }

  // Evaluates the current state completely (accelerations, contact forces) and the outputs.
  void Finish() {
    mj_step1(m, d);
    ApplyForces();
    mj_fwdActuation(m, d);
    mj_fwdAcceleration(m, d);
    mj_fwdConstraint(m, d);
    TorsoComAcceleration(m, d);
    ready = true;
    FillOutputs();
  }

  void Integrate(double to) {
    const double h = config.integrator.max_step;
    while (to - d->time > 1e-12) {
      const double remaining = to - d->time;
      Step(remaining < h * (1.0 + 1e-6) ? remaining : h);
    }
    d->time = to;
  }

  void AdvanceTo(double t) {
    if (t < d->time - 1e-12) {
      throw std::invalid_argument("MujocoPlant::AdvanceTo(" + std::to_string(t) + "): time runs forward only (now " +
                                  std::to_string(d->time) + ")");
    }
    while (t - d->time > 1e-12) {
      const double event = NextBoxEvent(config.box, d->time);
      const double target = std::min(t, event);
      Integrate(target);
      if (std::abs(target - event) <= 1e-12 && BoxAttachedAt(target + 1e-12) != (m == boxed_model.get())) {
        mjData* from = d;
        Activate(BoxAttachedAt(target + 1e-12));
        d->time = from->time;
        mju_copy(d->qpos, from->qpos, m->nq);
        mju_copy(d->qvel, from->qvel, m->nv);
        mju_copy(d->qacc_warmstart, from->qacc_warmstart, m->nv);
        ready = false;
      }
    }
    Finish();
  }

  void FillOutputs() {
    const int n = model.num_joints();
    out.time = d->time;
    out.torso_position = Vec(d->xpos + 3);
    out.torso_rotation = Rot(d, 1);
    BodyVelocity(m, d, 1, &out.torso_angular_velocity, &out.torso_linear_velocity);
    mjtNum acc[6];
    mj_objectAcceleration(m, d, mjOBJ_XBODY, 1, acc, 0);  // includes -g (MuJoCo's world cacc)
    out.torso_angular_acceleration = Vec(acc);
    out.torso_linear_acceleration = Vec(acc + 3) + Vec(m->opt.gravity);
    Eigen::Quaterniond quat(out.torso_rotation);
    if (root_q >= 0 && config.gantry == Gantry::kNone) {
      quat = Eigen::Quaterniond(d->qpos[root_q + 3], d->qpos[root_q + 4], d->qpos[root_q + 5], d->qpos[root_q + 6]);
    }
    for (int i = 0; i < n; ++i) {
      out.joint_positions[i] = d->qpos[joint_q[i]];
      out.joint_velocities[i] = d->qvel[joint_v[i]];
    }
    AssembleCoordinates(quat, &out);
    out.joint_torques = tau;
    if (d->warning[mjWARN_BADQACC].number + d->warning[mjWARN_BADQPOS].number + d->warning[mjWARN_BADQVEL].number > 0) {
      // MuJoCo reset its state after a non-finite or huge value: report it as not finite.
      out.q.setConstant(std::numeric_limits<double>::quiet_NaN());
    }

    for (size_t f = 0; f < foot_geom.size(); ++f) {
      out.contact_forces[f].setZero();
      out.in_contact[f] = false;
      out.contact_points[f] = Vec(d->geom_xpos + 3 * foot_geom[f]) - Eigen::Vector3d(0, 0, model.feet()[f].radius);
    }
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      for (size_t f = 0; f < foot_geom.size(); ++f) {
        if (c.geom1 != foot_geom[f] && c.geom2 != foot_geom[f]) continue;
        mjtNum local[6];
        mj_contactForce(m, d, i, local);
        const Eigen::Map<const RowMatrix3> frame(c.frame);  // rows: normal (geom1 -> geom2), tangents
        const Eigen::Vector3d on_geom2 = frame.transpose() * Eigen::Vector3d(local[0], local[1], local[2]);
        out.contact_forces[f] += c.geom2 == foot_geom[f] ? on_geom2 : Eigen::Vector3d(-on_geom2);
        out.in_contact[f] = out.in_contact[f] || local[0] > 0.0;
      }
    }

    // Robot-only centre of mass (bare model masses: the box is not the robot's).
    Eigen::Vector3d com = Eigen::Vector3d::Zero(), com_vel = Eigen::Vector3d::Zero();
    double mass = 0.0;
    for (int b = 1; b <= robot_bodies; ++b) {
      const Eigen::Vector3d origin = Vec(d->xpos + 3 * b);
      const Eigen::Vector3d p = origin + Rot(d, b) * body_com[b - 1];
      Eigen::Vector3d w, v;
      BodyVelocity(m, d, b, &w, &v);
      com += body_mass[b - 1] * p;
      com_vel += body_mass[b - 1] * (v + w.cross(p - origin));
      mass += body_mass[b - 1];
    }
    out.com_position = com / mass;
    out.com_velocity = com_vel / mass;

    const Eigen::Vector3d c = out.com_position;
    Eigen::Vector3d rope_force = Eigen::Vector3d::Zero(), rope_point = Eigen::Vector3d::Zero();
    out.rope_tension = 0.0;
    out.rope_length = 0.0;
    if (cart >= 0) {
      const RopeEval e = EvalRope();
      rope_force = e.rope.on_a;
      rope_point = e.torso_point;
      out.rope_tension = e.rope.tension;
      out.rope_length = e.rope.length;
      out.cart_position = e.cart_point;
      out.cart_velocity = e.cart_velocity;
    }
    out.box_attached = m == boxed_model.get() && boxed_model != nullptr;
    Eigen::Matrix<double, 6, 1> box_reaction = Eigen::Matrix<double, 6, 1>::Zero();
    if (out.box_attached) {
      const Eigen::Vector3d r = out.torso_rotation * box.com;
      const Eigen::Vector3d& w = out.torso_angular_velocity;
      const Eigen::Vector3d a = out.torso_linear_acceleration + out.torso_angular_acceleration.cross(r) + w.cross(w.cross(r));
      box_reaction =
          BoxReaction(box, gravity, out.torso_rotation, out.torso_position + r, a, w, out.torso_angular_acceleration, c);
    }
    const Eigen::Vector3d link_com = out.torso_position + out.torso_rotation * torso_com;
    out.external_wrench = ExternalWrenchAboutCom(force, torque, link_com, rope_force, rope_point, box_reaction, c);
  }
};

MujocoPlant::MujocoPlant(const PlantConfig& config) : impl_(std::make_unique<Impl>(config)) {}
MujocoPlant::~MujocoPlant() = default;

const UrdfModel& MujocoPlant::model() const { return impl_->model; }
const PlantConfig& MujocoPlant::config() const { return impl_->config; }

void MujocoPlant::SetJointTorques(const Eigen::VectorXd& tau) {
  ClampJointTorques(impl_->model, tau, "MujocoPlant", &impl_->tau);
}

void MujocoPlant::SetExternalWrench(const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
  impl_->force = force;
  impl_->torque = torque;
}

void MujocoPlant::AdvanceTo(double t) { impl_->AdvanceTo(t); }
void MujocoPlant::SetState(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) { impl_->SetState(t, q, v); }

Eigen::VectorXd MujocoPlant::StandingConfiguration(const Eigen::VectorXd& joint_positions, double clearance) const {
  return braver::StandingConfiguration(impl_->model, &impl_->kinematics, joint_positions, clearance);
}

const PlantState& MujocoPlant::state() const { return impl_->out; }

// MuJoCo's energies of the current state (d holds its position and velocity stages after
// SetState and AdvanceTo), computed on request: with mjENBL_ENERGY set in the model MuJoCo
// would compute them at every step, so it is set only around the call (the functions compute
// nothing without it).
namespace {
double Energy(mjModel* m, mjData* d, void (*compute)(const mjModel*, mjData*), int index) {
  const int flags = m->opt.enableflags;
  m->opt.enableflags |= mjENBL_ENERGY;
  compute(m, d);
  m->opt.enableflags = flags;
  return d->energy[index];
}
}  // namespace

double MujocoPlant::KineticEnergy() const { return Energy(impl_->m, impl_->d, mj_energyVel, 1); }

double MujocoPlant::PotentialEnergy() const {
  double e = Energy(impl_->m, impl_->d, mj_energyPos, 0);
  if (impl_->cart >= 0) e += Rope(impl_->config.cart).PotentialEnergy(impl_->EvalRope().rope.length);
  return e;
}

long MujocoPlant::steps_taken() const { return impl_->steps; }

}  // namespace braver
