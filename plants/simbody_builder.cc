#include "plants/simbody_builder.h"

#include <Simbody.h>

namespace braver {
namespace {

SimTK::Vec3 ToVec3(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }

SimTK::Rotation ToRotation(const Eigen::Matrix3d& r) {
  SimTK::Mat33 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = r(i, j);
  }
  return SimTK::Rotation(m, true);  // already orthonormal
}

SimTK::Transform ToTransform(const Eigen::Isometry3d& x) {
  return SimTK::Transform(ToRotation(x.linear()), ToVec3(x.translation()));
}

// Mass properties in Simbody's form: inertia about the body origin.
SimTK::MassProperties ToMassProperties(const UrdfInertial& in) {
  const Eigen::Vector3d c = in.com;
  const Eigen::Matrix3d i_o =
      in.inertia + in.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  const SimTK::Inertia inertia(i_o(0, 0), i_o(1, 1), i_o(2, 2), i_o(0, 1), i_o(0, 2), i_o(1, 2));
  return SimTK::MassProperties(in.mass, ToVec3(c), inertia);
}

UrdfInertial Combine(const UrdfInertial& a, const UrdfInertial& b) {
  if (b.mass <= 0.0) return a;
  UrdfInertial out;
  out.mass = a.mass + b.mass;
  out.com = (a.mass * a.com + b.mass * b.com) / out.mass;
  auto shift = [&](const UrdfInertial& x) {
    const Eigen::Vector3d r = x.com - out.com;
    return Eigen::Matrix3d(x.inertia + x.mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() -
                                                 r * r.transpose()));
  };
  out.inertia = shift(a) + shift(b);
  return out;
}

// A rotation whose column `column` (0 = x, 2 = z) is the unit vector `axis`.
SimTK::Rotation AxisFrame(const Eigen::Vector3d& axis, int column) {
  const SimTK::UnitVec3 a(ToVec3(axis));
  return column == 2 ? SimTK::Rotation(a, SimTK::ZAxis) : SimTK::Rotation(a, SimTK::XAxis);
}

}  // namespace

SimbodyBuilder::SimbodyBuilder(const UrdfModel& model, const SimbodyBuildOptions& options)
    : model_(model), options_(options) {}

SimbodyRobotIndices SimbodyBuilder::Build(SimTK::SimbodyMatterSubsystem& matter,
                                          SimTK::GeneralForceSubsystem& forces) const {
  using SimTK::MobilizedBody;
  SimbodyRobotIndices out;
  std::vector<MobilizedBody> mobods;
  mobods.reserve(model_.bodies().size());
  const std::vector<UrdfBody>& bodies = model_.bodies();
  for (size_t b = 0; b < bodies.size(); ++b) {
    const UrdfBody& body = bodies[b];
    UrdfInertial inertial = body.inertial;
    if (b == 0) inertial = Combine(inertial, options_.extra_root_mass);
    const SimTK::Body::Rigid rigid(ToMassProperties(inertial));
    if (b == 0) {
      const SimTK::Transform pose = ToTransform(options_.root_pose);
      switch (options_.gantry) {
        case Gantry::kNone:
          mobods.push_back(MobilizedBody::Free(matter.updGround(), SimTK::Transform(), rigid,
                                               SimTK::Transform()));
          out.root_nq = 7;
          out.root_nu = 6;
          break;
        case Gantry::kFixedTorso:
          mobods.push_back(MobilizedBody::Weld(matter.updGround(), pose, rigid, SimTK::Transform()));
          break;
        case Gantry::kVerticalOnly: {
          // F: at (x, y, 0) with its x axis along ground z. M in the body: chosen so that the
          // body has the orientation of `root_pose` when the slider sits anywhere.
          const SimTK::Rotation r_gf(SimTK::UnitVec3(0, 0, 1), SimTK::XAxis);
          const SimTK::Vec3 p(pose.p()[0], pose.p()[1], 0.0);
          const SimTK::Rotation r_bm = ~pose.R() * r_gf;
          mobods.push_back(MobilizedBody::Slider(matter.updGround(), SimTK::Transform(r_gf, p),
                                                 rigid, SimTK::Transform(r_bm)));
          out.root_nq = 1;
          out.root_nu = 1;
          break;
        }
      }
      continue;
    }
    const UrdfJoint& j = body.joint;
    const SimTK::Transform x_pj = ToTransform(j.parent_to_child);
    MobilizedBody& parent = mobods[body.parent];
    if (j.type == UrdfJointType::kPrismatic) {
      const SimTK::Rotation r = AxisFrame(j.axis, 0);
      mobods.push_back(MobilizedBody::Slider(parent, x_pj * SimTK::Transform(r), rigid,
                                             SimTK::Transform(r)));
    } else {  // revolute or continuous (fixed joints are merged in UrdfModel)
      const SimTK::Rotation r = AxisFrame(j.axis, 2);
      mobods.push_back(MobilizedBody::Pin(parent, x_pj * SimTK::Transform(r), rigid,
                                          SimTK::Transform(r)));
    }
  }
  for (const MobilizedBody& m : mobods) out.mobod.push_back(m.getMobilizedBodyIndex());
  if (options_.gravity) {
    SimTK::Force::Gravity(forces, matter, -SimTK::ZAxis, options_.gravity_magnitude);
  }
  return out;
}

}  // namespace braver
