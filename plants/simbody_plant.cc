#include "plants/simbody_plant.h"

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "plants/foot_contact_model.h"
#include "systems/model/robot_model.h"
#include "plants/rope.h"
#include "plants/simbody_builder.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

using SimTK::MobilizedBodyIndex;
using SimTK::Stage;

SimTK::Vec3 ToVec3(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
Eigen::Vector3d ToEigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
Eigen::Matrix3d ToEigen(const SimTK::Rotation& r) {
  const SimTK::Mat33& a = r.asMat33();
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = a(i, j);
  }
  return m;
}

// Held inputs, read by the force element during integration, and the friction anchors of the
// feet (updated between integration steps).
struct Inputs {
  Eigen::VectorXd tau;  // clamped joint torques
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector2d> anchors;  // m, ground-frame x y (plants/terrain.h), one per foot
};

// What the force element knows; identical for both worlds (same mobilized-body numbering).
struct ForceModel {
  PlantConfig config;
  Inputs* inputs = nullptr;
  int num_joints = 0;
  int root_nu = 0;
  MobilizedBodyIndex torso;
  Eigen::Vector3d torso_com = Eigen::Vector3d::Zero();  // torso link CoM, torso frame
  std::vector<MobilizedBodyIndex> foot_body;
  std::vector<Eigen::Vector3d> foot_centre;  // body frame
  std::vector<FootContactModel> foot_model;
  MobilizedBodyIndex cart;  // invalid without a cart
  double gravity = 0.0;     // m/s^2 (0 when gravity is off)
};

// Sphere centre and contact-point velocity of foot i at state s (realized to Velocity), and the
// station (body frame) of the contact point.
void FootKinematics(const ForceModel& fm, const SimTK::SimbodyMatterSubsystem& matter,
                    const SimTK::State& s, int i, Eigen::Vector3d* centre,
                    Eigen::Vector3d* point_velocity, SimTK::Vec3* station) {
  const SimTK::MobilizedBody& body = matter.getMobilizedBody(fm.foot_body[i]);
  const SimTK::Transform& x_gb = body.getBodyTransform(s);
  const SimTK::Vec3 c = x_gb * ToVec3(fm.foot_centre[i]);
  const SimTK::Vec3 point = ToVec3(fm.foot_model[i].ContactPoint(ToEigen(c)));
  *station = ~x_gb * point;
  *centre = ToEigen(c);
  *point_velocity = ToEigen(body.findStationVelocityInGround(s, *station));
}

// One foot's contact at state s, and the station (body frame) where its force acts.
FootContact EvalFoot(const ForceModel& fm, const SimTK::SimbodyMatterSubsystem& matter,
                     const SimTK::State& s, int i, SimTK::Vec3* station) {
  Eigen::Vector3d centre, point_velocity;
  FootKinematics(fm, matter, s, i, &centre, &point_velocity, station);
  return fm.foot_model[i].Calc(centre, point_velocity, fm.inputs->anchors[i]);
}

struct RopeEval {
  RopeForce rope;
  SimTK::Vec3 torso_point, cart_point, cart_velocity;
  SimTK::Vec3 cart_friction;
};

RopeEval EvalRope(const ForceModel& fm, const SimTK::SimbodyMatterSubsystem& matter,
                  const SimTK::State& s) {
  RopeEval e;
  const SimTK::MobilizedBody& torso = matter.getMobilizedBody(fm.torso);
  const SimTK::MobilizedBody& cart = matter.getMobilizedBody(fm.cart);
  const SimTK::Vec3 station = ToVec3(fm.config.cart.torso_attachment);
  e.torso_point = torso.findStationLocationInGround(s, station);
  const SimTK::Vec3 torso_velocity = torso.findStationVelocityInGround(s, station);
  e.cart_point = cart.getBodyOriginLocation(s);
  e.cart_velocity = cart.getBodyOriginVelocity(s);
  e.rope = Rope(fm.config.cart).Calc(ToEigen(e.torso_point), ToEigen(torso_velocity),
                                     ToEigen(e.cart_point), ToEigen(e.cart_velocity));
  // The ground carries the cart's weight less the rope's lift: N = m g - (rope force on cart)_z.
  const double normal = fm.config.cart.mass * fm.gravity + e.rope.on_a.z();
  const Eigen::Vector3d slip(e.cart_velocity[0], e.cart_velocity[1], 0.0);
  e.cart_friction = ToVec3(FootContactModel::Friction(
      fm.config.cart.friction, normal, slip, fm.config.cart.transition_velocity));
  return e;
}

// Joint torques, the external wrench, foot contact, rope and cart friction.
class PlantForces : public SimTK::Force::Custom::Implementation {
 public:
  PlantForces(const SimTK::SimbodyMatterSubsystem& matter, const ForceModel* fm)
      : matter_(matter), fm_(*fm) {}

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility_forces) const override {
    const Inputs& in = *fm_.inputs;
    for (int i = 0; i < fm_.num_joints; ++i) mobility_forces[fm_.root_nu + i] += in.tau[i];
    const SimTK::MobilizedBody& torso = matter_.getMobilizedBody(fm_.torso);
    torso.applyForceToBodyPoint(s, ToVec3(fm_.torso_com), ToVec3(in.force), body_forces);
    torso.applyBodyTorque(s, ToVec3(in.torque), body_forces);
    if (fm_.config.contact.enabled) {
      for (size_t i = 0; i < fm_.foot_body.size(); ++i) {
        SimTK::Vec3 station;
        const FootContact c = EvalFoot(fm_, matter_, s, static_cast<int>(i), &station);
        if (!c.active) continue;
        matter_.getMobilizedBody(fm_.foot_body[i])
            .applyForceToBodyPoint(s, station, ToVec3(c.force), body_forces);
      }
    }
    if (fm_.cart.isValid()) {
      const RopeEval e = EvalRope(fm_, matter_, s);
      torso.applyForceToBodyPoint(s, ToVec3(fm_.config.cart.torso_attachment),
                                  ToVec3(e.rope.on_a), body_forces);
      const SimTK::MobilizedBody& cart = matter_.getMobilizedBody(fm_.cart);
      cart.applyForceToBodyPoint(s, SimTK::Vec3(0), -ToVec3(e.rope.on_a) + e.cart_friction,
                                 body_forces);
    }
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
    double energy = 0.0;
    if (fm_.config.contact.enabled) {
      for (size_t i = 0; i < fm_.foot_body.size(); ++i) {
        const SimTK::MobilizedBody& body = matter_.getMobilizedBody(fm_.foot_body[i]);
        const SimTK::Vec3 centre = body.findStationLocationInGround(s, ToVec3(fm_.foot_centre[i]));
        energy += fm_.foot_model[i].PotentialEnergy(ToEigen(centre), fm_.inputs->anchors[i]);
      }
    }
    if (fm_.cart.isValid()) {
      energy += Rope(fm_.config.cart).PotentialEnergy(EvalRope(fm_, matter_, s).rope.length);
    }
    return energy;
  }

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  const ForceModel& fm_;
};

// One Simbody system: the robot (optionally with the box merged into its torso) and the cart.
struct World {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  SimbodyRobotIndices robot;
  MobilizedBodyIndex cart;
  SimTK::State state;
  World() : matter(system), forces(system) {}
};

}  // namespace

struct SimbodyPlant::Impl {
  UrdfModel model;
  PlantConfig config;
  RobotModel kinematics;  // for standing configurations
  Inputs inputs;
  ForceModel fm;
  UrdfInertial box;  // torso frame
  std::unique_ptr<World> bare, boxed;
  World* active = nullptr;
  std::unique_ptr<SimTK::RungeKuttaMersonIntegrator> merson_bare, merson_boxed;
  PlantState out;
  long steps = 0;
  SimTK::Vector q0, u0, kq, ku, aq, au;  // integrator scratch

  Impl(const UrdfModel& m, const PlantConfig& c) : model(m), config(c), kinematics(m) {
    ValidatePlantConfig(config);
    const int n = model.num_joints();
    inputs.tau = Eigen::VectorXd::Zero(n);
    inputs.anchors.assign(model.feet().size(), Eigen::Vector2d::Zero());

    const Eigen::VectorXd joints = InitialJointPositions(model, config);
    Eigen::VectorXd q = Standing(joints, 0.0);
    if (config.initial_torso_height >= 0.0) q[2] = config.initial_torso_height;

    SimbodyBuildOptions options;
    options.gravity = config.gravity;
    options.gravity_magnitude = config.gravity_magnitude;
    options.gantry = config.gantry;
    options.root_pose = Eigen::Isometry3d::Identity();
    options.root_pose.translation() = q.head<3>();

    fm.config = config;
    fm.inputs = &inputs;
    fm.num_joints = n;
    fm.torso_com = model.bodies()[0].inertial.com;
    fm.gravity = config.gravity ? config.gravity_magnitude : 0.0;
    for (const FootSphere& f : model.feet()) {
      fm.foot_centre.push_back(f.center);
      fm.foot_model.emplace_back(config.contact, f.radius, Terrain(config.terrain));
    }
    if (config.box.enabled) box = BoxInertial(config.box);
    bare = MakeWorld(options);
    if (config.box.enabled) {
      options.extra_root_mass = box;
      boxed = MakeWorld(options);
    }
    fm.root_nu = bare->robot.root_nu;
    fm.torso = MobilizedBodyIndex(bare->robot.mobod[0]);
    for (const FootSphere& f : model.feet()) {
      fm.foot_body.push_back(MobilizedBodyIndex(bare->robot.mobod[f.body]));
    }
    fm.cart = bare->cart;
    const int nq = bare->state.getNQ(), nu = bare->state.getNU();
    q0.resize(nq);
    aq.resize(nq);
    kq.resize(nq);
    u0.resize(nu);
    au.resize(nu);
    ku.resize(nu);
    if (config.integrator.kind == PlantIntegrator::kRungeKuttaMerson) {
      merson_bare = MakeMerson(*bare);
      if (boxed) merson_boxed = MakeMerson(*boxed);
    }
    ResizeOutputs();
    SetState(0.0, q, Eigen::VectorXd::Zero(6 + n));
  }

  std::unique_ptr<SimTK::RungeKuttaMersonIntegrator> MakeMerson(World& w) {
    auto integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(w.system);
    integ->setAccuracy(config.integrator.accuracy);
    integ->setMaximumStepSize(config.integrator.max_step);
    return integ;
  }

  std::unique_ptr<World> MakeWorld(const SimbodyBuildOptions& options) {
    auto w = std::make_unique<World>();
    w->robot = SimbodyBuilder(model, options).Build(w->matter, w->forces);
    if (config.cart.enabled) {
      const double m = config.cart.mass;
      // A 0.4 x 0.3 x 0.2 m solid block (assumed); it cannot tip (planar mobilizer).
      const SimTK::Inertia inertia = SimTK::Inertia(m / 12.0 * (0.09 + 0.04),
                                                    m / 12.0 * (0.16 + 0.04),
                                                    m / 12.0 * (0.16 + 0.09));
      const SimTK::Body::Rigid body(SimTK::MassProperties(m, SimTK::Vec3(0), inertia));
      SimTK::MobilizedBody::Planar cart(
          w->matter.updGround(), SimTK::Transform(SimTK::Vec3(0, 0, config.cart.attachment_height)),
          body, SimTK::Transform());
      w->cart = cart.getMobilizedBodyIndex();
    }
    SimTK::Force::Custom(w->forces, new PlantForces(w->matter, &fm));
    w->state = w->system.realizeTopology();
    w->system.realizeModel(w->state);
    return w;
  }

  void ResizeOutputs() {
    const int n = model.num_joints();
    const size_t nf = model.feet().size();
    out.q = Eigen::VectorXd::Zero(7 + n);
    out.v = Eigen::VectorXd::Zero(6 + n);
    out.joint_positions = Eigen::VectorXd::Zero(n);
    out.joint_velocities = Eigen::VectorXd::Zero(n);
    out.joint_torques = Eigen::VectorXd::Zero(n);
    out.contact_forces.assign(nf, Eigen::Vector3d::Zero());
    out.contact_points.assign(nf, Eigen::Vector3d::Zero());
    out.in_contact.assign(nf, false);
    out.mass = model.total_mass();
  }

  // On a terrain the torso is lifted so that the feet clear it: each sphere centre must be
  // R / cos(s) above the surface at its x y (a sphere on a plane of slope s).
  Eigen::VectorXd Standing(const Eigen::VectorXd& joints, double clearance) {
    Eigen::VectorXd q = braver::StandingConfiguration(model, &kinematics, joints, clearance);
    const Terrain terrain(config.terrain);
    if (terrain.flat()) return q;
    kinematics.Update(q, Eigen::VectorXd::Zero(q.size() - 1));
    double lift = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < kinematics.num_feet(); ++i) {
      const Eigen::Vector3d c = kinematics.foot_position(i);
      const double r = model.feet()[i].radius;
      const double need = terrain.HeightAt(c.x(), c.y()) + r / terrain.normal().z() + clearance;
      lift = std::max(lift, need - c.z());
    }
    q[2] += lift;
    return q;
  }

  bool BoxAttachedAt(double t) const {
    return config.box.enabled && t >= config.box.start &&
           t < config.box.start + config.box.duration;
  }

  // Writes the robot's q, v into world w's state (and the cart at rest behind the torso).
  void WriteState(World& w, double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    SimTK::State& s = w.state;
    s.setTime(t);
    const int n = model.num_joints();
    const int rq = w.robot.root_nq, ru = w.robot.root_nu;
    if (config.gantry == Gantry::kNone) {
      Eigen::Quaterniond quat(q[3], q[4], q[5], q[6]);
      quat.normalize();
      s.updQ()[0] = quat.w();
      s.updQ()[1] = quat.x();
      s.updQ()[2] = quat.y();
      s.updQ()[3] = quat.z();
      for (int i = 0; i < 3; ++i) {
        s.updQ()[4 + i] = q[i];
        s.updU()[i] = v[i];
        s.updU()[3 + i] = v[3 + i];
      }
    } else if (config.gantry == Gantry::kVerticalOnly) {
      s.updQ()[0] = q[2];
      s.updU()[0] = v[5];
    }
    for (int i = 0; i < n; ++i) {
      s.updQ()[rq + i] = q[7 + i];
      s.updU()[ru + i] = v[6 + i];
    }
    if (w.cart.isValid()) {
      w.system.realize(s, Stage::Position);
      const SimTK::MobilizedBody& torso = w.matter.getMobilizedBody(fm.torso);
      const SimTK::Vec3 a =
          torso.findStationLocationInGround(s, ToVec3(config.cart.torso_attachment));
      const Eigen::Vector3d start = CartStartPosition(config.cart, ToEigen(a), ToEigen(torso.getBodyRotation(s).x().asVec3()));
      const SimTK::MobilizedBody& cart = w.matter.getMobilizedBody(w.cart);
      const int cq = cart.getFirstQIndex(s), cu = cart.getFirstUIndex(s);
      s.updQ()[cq] = 0.0;
      s.updQ()[cq + 1] = start.x();
      s.updQ()[cq + 2] = start.y();
      s.updU()[cu] = s.updU()[cu + 1] = s.updU()[cu + 2] = 0.0;
    }
  }

  void SetState(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    const int n = model.num_joints();
    if (q.size() != 7 + n || v.size() != 6 + n) {
      throw std::invalid_argument("SimbodyPlant::SetState: q must have " +
                                  std::to_string(7 + n) + " entries and v " +
                                  std::to_string(6 + n));
    }
    active = BoxAttachedAt(t) ? boxed.get() : bare.get();
    WriteState(*active, t, q, v);
    UpdateAnchors(*active, true);
    active->state.invalidateAllCacheAtOrAbove(Stage::Dynamics);  // the anchors moved
    active->system.realize(active->state, Stage::Acceleration);
    FillOutputs();
  }

  // Moves the state of `from` into `to` (same coordinates), e.g. when the box comes or goes.
  void Swap(World& from, World& to) {
    to.state.setTime(from.state.getTime());
    to.state.updQ() = from.state.getQ();
    to.state.updU() = from.state.getU();
    active = &to;
  }

  // Drags the friction anchors after a step (state realized to Velocity or beyond), or puts
  // them under the feet (reset = true).
  void UpdateAnchors(World& w, bool reset) {
    w.system.realize(w.state, Stage::Velocity);
    for (size_t i = 0; i < fm.foot_body.size(); ++i) {
      Eigen::Vector3d centre, point_velocity;
      SimTK::Vec3 station;
      FootKinematics(fm, w.matter, w.state, static_cast<int>(i), &centre, &point_velocity,
                     &station);
      inputs.anchors[i] = reset ? fm.foot_model[i].RestAnchor(centre)
                                : fm.foot_model[i].UpdateAnchor(centre, point_velocity,
                                                                inputs.anchors[i]);
    }
  }

  void NormalizeQuaternion(SimTK::State& s) {
    if (config.gantry != Gantry::kNone) return;
    SimTK::Vector& q = s.updQ();
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (int i = 0; i < 4; ++i) q[i] /= norm;
  }

  void StepSemiExplicitEuler(World& w, double h) {
    SimTK::State& s = w.state;
    w.system.realize(s, Stage::Acceleration);
    const int nq = s.getNQ(), nu = s.getNU();
    const SimTK::Vector& udot = s.getUDot();
    for (int i = 0; i < nu; ++i) ku[i] = udot[i];
    SimTK::Vector& u = s.updU();
    for (int i = 0; i < nu; ++i) u[i] += h * ku[i];
    w.matter.multiplyByN(s, false, u, kq);  // q_dot = N(q) u_new (Position stage still valid)
    SimTK::Vector& q = s.updQ();
    for (int i = 0; i < nq; ++i) q[i] += h * kq[i];
    s.setTime(s.getTime() + h);
    NormalizeQuaternion(s);
  }

  void StepRungeKutta4(World& w, double h) {
    SimTK::State& s = w.state;
    const int nq = s.getNQ(), nu = s.getNU();
    const double t0 = s.getTime();
    q0 = s.getQ();
    u0 = s.getU();
    static constexpr double kNode[3] = {0.5, 0.5, 1.0};
    static constexpr double kWeight[3] = {2.0, 2.0, 1.0};
    for (int stage = 0; stage < 4; ++stage) {
      w.system.realize(s, Stage::Acceleration);
      const SimTK::Vector& qdot = s.getQDot();
      const SimTK::Vector& udot = s.getUDot();
      for (int i = 0; i < nq; ++i) kq[i] = qdot[i];
      for (int i = 0; i < nu; ++i) ku[i] = udot[i];
      if (stage == 0) {
        aq = kq;
        au = ku;
      } else {
        for (int i = 0; i < nq; ++i) aq[i] += kWeight[stage - 1] * kq[i];
        for (int i = 0; i < nu; ++i) au[i] += kWeight[stage - 1] * ku[i];
      }
      if (stage == 3) break;
      const double c = kNode[stage] * h;
      SimTK::Vector& q = s.updQ();
      SimTK::Vector& u = s.updU();
      for (int i = 0; i < nq; ++i) q[i] = q0[i] + c * kq[i];
      for (int i = 0; i < nu; ++i) u[i] = u0[i] + c * ku[i];
      s.setTime(t0 + c);
    }
    SimTK::Vector& q = s.updQ();
    SimTK::Vector& u = s.updU();
    for (int i = 0; i < nq; ++i) q[i] = q0[i] + h / 6.0 * aq[i];
    for (int i = 0; i < nu; ++i) u[i] = u0[i] + h / 6.0 * au[i];
    s.setTime(t0 + h);
    NormalizeQuaternion(s);
  }

  // Integrates world w from its time to `to` (> its time).
  void Integrate(World& w, double to) {
    SimTK::State& s = w.state;
    if (config.integrator.kind == PlantIntegrator::kRungeKuttaMerson) {
      SimTK::RungeKuttaMersonIntegrator& integ =
          &w == bare.get() ? *merson_bare : *merson_boxed;
      integ.initialize(s);
      const int before = integ.getNumStepsTaken();
      while (integ.getTime() < to - 1e-12) integ.stepTo(to);
      steps += integ.getNumStepsTaken() - before;
      s = integ.getState();
      UpdateAnchors(w, false);
      return;
    }
    const double h = config.integrator.max_step;
    while (to - s.getTime() > 1e-12) {
      const double remaining = to - s.getTime();
      const double step = remaining < h * (1.0 + 1e-6) ? remaining : h;
      if (config.integrator.kind == PlantIntegrator::kRungeKutta4) {
        StepRungeKutta4(w, step);
      } else {
        StepSemiExplicitEuler(w, step);
      }
      UpdateAnchors(w, false);
      ++steps;
    }
    s.setTime(to);
  }

  void AdvanceTo(double t) {
    const double now = active->state.getTime();
    if (t < now - 1e-12) {
      throw std::invalid_argument("SimbodyPlant::AdvanceTo(" + std::to_string(t) +
                                  "): time runs forward only (now " + std::to_string(now) + ")");
    }
    active->state.invalidateAllCacheAtOrAbove(Stage::Dynamics);  // the inputs changed
    while (t - active->state.getTime() > 1e-12) {
      const double event = NextBoxEvent(config.box, active->state.getTime());
      const double target = std::min(t, event);
      Integrate(*active, target);
      if (std::abs(target - event) <= 1e-12) {
        World* next = BoxAttachedAt(target + 1e-12) ? boxed.get() : bare.get();
        if (next != active) Swap(*active, *next);
      }
    }
    active->system.realize(active->state, Stage::Acceleration);
    FillOutputs();
  }

  void FillOutputs() {
    World& w = *active;
    const SimTK::State& s = w.state;
    const int n = model.num_joints();
    const SimTK::MobilizedBody& torso = w.matter.getMobilizedBody(fm.torso);
    const SimTK::Transform& x = torso.getBodyTransform(s);
    const SimTK::SpatialVec& vel = torso.getBodyVelocity(s);
    const SimTK::SpatialVec& acc = torso.getBodyAcceleration(s);
    out.time = s.getTime();
    out.torso_position = ToEigen(x.p());
    out.torso_rotation = ToEigen(x.R());
    out.torso_angular_velocity = ToEigen(vel[0]);
    out.torso_linear_velocity = ToEigen(vel[1]);
    out.torso_angular_acceleration = ToEigen(acc[0]);
    out.torso_linear_acceleration = ToEigen(acc[1]);
    const Eigen::Quaterniond quat = config.gantry == Gantry::kNone
                                        ? Eigen::Quaterniond(s.getQ()[0], s.getQ()[1], s.getQ()[2], s.getQ()[3])
                                        : Eigen::Quaterniond(out.torso_rotation);
    for (int i = 0; i < n; ++i) {
      out.joint_positions[i] = s.getQ()[w.robot.root_nq + i];
      out.joint_velocities[i] = s.getU()[w.robot.root_nu + i];
    }
    AssembleCoordinates(quat, &out);
    out.joint_torques = inputs.tau;

    for (size_t i = 0; i < fm.foot_body.size(); ++i) {
      SimTK::Vec3 station;
      FootContact c = EvalFoot(fm, w.matter, s, static_cast<int>(i), &station);
      if (!config.contact.enabled) c = FootContact{Eigen::Vector3d::Zero(), c.point, 0.0, false, false};
      out.contact_forces[i] = c.force;
      out.contact_points[i] = c.point;
      out.in_contact[i] = c.active;
    }

    // Robot-only centre of mass.
    Eigen::Vector3d com = Eigen::Vector3d::Zero(), com_vel = Eigen::Vector3d::Zero();
    const std::vector<UrdfBody>& bodies = model.bodies();
    for (size_t b = 0; b < bodies.size(); ++b) {
      const SimTK::MobilizedBody& body =
          w.matter.getMobilizedBody(MobilizedBodyIndex(w.robot.mobod[b]));
      const SimTK::Vec3 station = ToVec3(bodies[b].inertial.com);
      com += bodies[b].inertial.mass * ToEigen(body.findStationLocationInGround(s, station));
      com_vel += bodies[b].inertial.mass * ToEigen(body.findStationVelocityInGround(s, station));
    }
    out.com_position = com / out.mass;
    out.com_velocity = com_vel / out.mass;

    // True external wrench about the robot CoM.
    const Eigen::Vector3d c = out.com_position;
    Eigen::Vector3d rope_force = Eigen::Vector3d::Zero(), rope_point = Eigen::Vector3d::Zero();
    out.rope_tension = 0.0;
    out.rope_length = 0.0;
    if (w.cart.isValid()) {
      const RopeEval e = EvalRope(fm, w.matter, s);
      rope_force = e.rope.on_a;
      rope_point = ToEigen(e.torso_point);
      out.rope_tension = e.rope.tension;
      out.rope_length = e.rope.length;
      out.cart_position = ToEigen(e.cart_point);
      out.cart_velocity = ToEigen(e.cart_velocity);
    }
    out.box_attached = &w == boxed.get();
    Eigen::Matrix<double, 6, 1> box_reaction = Eigen::Matrix<double, 6, 1>::Zero();
    if (out.box_attached) {
      const Eigen::Vector3d p = ToEigen(x * ToVec3(box.com));
      const Eigen::Vector3d a = ToEigen(torso.findStationAccelerationInGround(s, ToVec3(box.com)));
      box_reaction = BoxReaction(box, fm.gravity, out.torso_rotation, p, a, out.torso_angular_velocity,
                                 out.torso_angular_acceleration, c);
    }
    const Eigen::Vector3d torso_com = ToEigen(x * ToVec3(fm.torso_com));
    out.external_wrench =
        ExternalWrenchAboutCom(inputs.force, inputs.torque, torso_com, rope_force, rope_point, box_reaction, c);
  }
};

SimbodyPlant::SimbodyPlant(const PlantConfig& config)
    : SimbodyPlant(ApplyModelError(UrdfModel::FromFile(config.urdf_path.empty() ? UrdfModel::BraverUrdfPath()
                                                                                : config.urdf_path),
                                   config.model_error),
                   config) {}

SimbodyPlant::SimbodyPlant(const UrdfModel& model, const PlantConfig& config)
    : impl_(std::make_unique<Impl>(model, config)) {}

SimbodyPlant::~SimbodyPlant() = default;

const UrdfModel& SimbodyPlant::model() const { return impl_->model; }
const PlantConfig& SimbodyPlant::config() const { return impl_->config; }

void SimbodyPlant::SetJointTorques(const Eigen::VectorXd& tau) {
  ClampJointTorques(impl_->model, tau, "SimbodyPlant", &impl_->inputs.tau);
}

void SimbodyPlant::SetExternalWrench(const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
  impl_->inputs.force = force;
  impl_->inputs.torque = torque;
}

void SimbodyPlant::AdvanceTo(double t) { impl_->AdvanceTo(t); }

void SimbodyPlant::SetState(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  impl_->SetState(t, q, v);
}

Eigen::VectorXd SimbodyPlant::StandingConfiguration(const Eigen::VectorXd& joint_positions,
                                                    double clearance) const {
  return impl_->Standing(joint_positions, clearance);
}

const PlantState& SimbodyPlant::state() const { return impl_->out; }

double SimbodyPlant::KineticEnergy() const {
  const World& w = *impl_->active;
  return w.matter.calcKineticEnergy(w.state);
}

double SimbodyPlant::PotentialEnergy() const {
  const World& w = *impl_->active;
  return w.system.calcPotentialEnergy(w.state);
}

long SimbodyPlant::steps_taken() const { return impl_->steps; }

}  // namespace braver
