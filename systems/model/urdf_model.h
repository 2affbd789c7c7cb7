#pragma once
// UrdfModel: a validated, engine-independent description of a floating-base robot read from a
// URDF file (parsed with urdfdom; the document order and the structural checks come from the
// XML itself, because urdfdom keeps links and joints in alphabetical maps).
//
// What it models
//   A tree of rigid links joined by revolute, continuous, prismatic or fixed joints, whose root
//   link floats freely (6 DoF). Fixed joints are merged: links joined by fixed joints form one
//   rigid UrdfBody whose frame is that of its first (moving or root) link. Each body but the
//   root has exactly one 1-DoF joint to its parent body, so the moving joints and the non-root
//   bodies correspond one to one.
//
// Order (the joint order of q and v everywhere in the project)
//   Depth-first, pre-order walk from the root; the children of a link are visited in the order
//   their <joint> elements appear in the file. For braver.urdf this gives left abad, left hip,
//   left knee, right abad, right hip, right knee.
//
// Root
//   The root is the one link that is nobody's child. A massless root named "world" whose only
//   child joint is of type "floating" is dropped and that child becomes the root. Any other
//   floating or planar joint is rejected (the root floats already).
//
// Feet
//   A foot is a sphere <collision> on a leaf link (a link with no child links). Its centre is
//   given in the frame of the body that carries it. Other collision geometry is ignored. Feet
//   are listed in tree order.
//
// Units and frames: SI (m, kg, kg m^2, rad, N m or N, rad/s or m/s); poses and axes are in the
// URDF conventions (joint frame = child link frame; axis in the joint frame).
//
// Errors: every problem a person can fix throws braver::InputError naming the file, the link
// or joint and the fix: missing file, XML error, no/duplicate names, a joint naming an unknown
// link, a link with two parents, a link not connected to the root, a moving link without
// <inertial>, a non-positive mass, an inertia that is not positive definite or violates the
// triangle inequality, an unsupported joint type, a missing <limit>, a zero axis, no foot.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace braver {

enum class UrdfJointType { kRevolute, kContinuous, kPrismatic, kFixed };

// Mass properties of a link or body: mass (kg), centre of mass in the link frame (m), inertia
// about the centre of mass in link-frame axes (kg m^2).
struct UrdfInertial {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

struct UrdfJoint {
  std::string name;
  UrdfJointType type = UrdfJointType::kFixed;
  // Pose of the child frame in the parent frame at zero joint position (URDF <origin>).
  Eigen::Isometry3d parent_to_child = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit vector in the child (joint) frame
  double lower = 0.0;     // rad or m; -infinity for continuous joints
  double upper = 0.0;     // rad or m; +infinity for continuous joints
  double effort = 0.0;    // N m or N; +infinity for a continuous joint without <limit>
  double velocity = 0.0;  // rad/s or m/s; +infinity for a continuous joint without <limit>
};

struct UrdfSphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // m, in the link frame
  double radius = 0.0;                               // m
};

// A URDF link as written in the file (before fixed joints are merged).
struct UrdfLink {
  std::string name;
  int parent = -1;        // index into UrdfModel::links(); -1 for the root
  UrdfJoint joint;        // the joint from the parent link (unused for the root)
  bool has_inertial = false;
  UrdfInertial inertial;  // zero mass when the link has no <inertial>
  std::vector<UrdfSphere> spheres;  // sphere collision geometry
  std::vector<int> children;        // indices into links(), in document order
};

// A rigid body after merging fixed joints.
struct UrdfBody {
  std::string name;       // name of its first link
  int parent = -1;        // index into UrdfModel::bodies(); -1 for the root
  UrdfJoint joint;        // moving joint from the parent body; parent_to_child composed
                          // through any fixed joints above it (unused for the root)
  UrdfInertial inertial;  // of all merged links, in the body frame
  std::vector<int> links;  // indices into links() of the merged links (first = the body frame)
};

struct FootSphere {
  std::string link;  // URDF link that carries the sphere
  int body = 0;      // index into UrdfModel::bodies()
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // m, in the body frame
  double radius = 0.0;                               // m
};

class UrdfModel {
 public:
  // Reads and validates a URDF file. Throws InputError.
  static UrdfModel FromFile(const std::string& path);
  // Parses URDF text; `source` names it in error messages. Throws InputError.
  static UrdfModel FromString(const std::string& xml, const std::string& source = "URDF text");
  // plants/models/braver.urdf in this source tree.
  static std::string BraverUrdfPath();

  const std::string& name() const { return name_; }      // <robot name>
  const std::string& source() const { return source_; }  // file path or `source`
  const std::vector<UrdfLink>& links() const { return links_; }
  const std::vector<UrdfBody>& bodies() const { return bodies_; }
  const std::vector<FootSphere>& feet() const { return feet_; }

  int num_joints() const { return static_cast<int>(bodies_.size()) - 1; }  // moving joints
  // Moving joint i (0-based, in q order) is the joint of bodies()[i + 1].
  const UrdfJoint& joint(int i) const { return bodies_[i + 1].joint; }
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  // Index of a moving joint by name, or -1.
  int JointIndex(const std::string& name) const;
  // Index of a body by the name of any of its links, or -1.
  int BodyIndexOfLink(const std::string& link) const;
  double total_mass() const { return total_mass_; }  // kg
  // Body that carries link i of links(), and the pose of that link's frame in the body frame.
  int body_of_link(int i) const { return body_of_link_[i]; }
  const Eigen::Isometry3d& link_in_body(int i) const { return link_in_body_[i]; }
  // A copy whose link i (index into links()) has these mass properties (mass > 0 kg, inertia
  // about the CoM in link axes, kg m^2); the merged bodies and the total mass are recomputed.
  // For model-error studies (plants/model_error.h). Throws InputError on a bad index or mass.
  UrdfModel WithLinkInertial(int i, const UrdfInertial& inertial) const;

 private:
  UrdfModel() = default;
  void Build(const std::string& xml);
  void MergeFixedJoints();
  void FindFeet();

  std::string name_;
  std::string source_;
  std::vector<UrdfLink> links_;
  std::vector<UrdfBody> bodies_;
  std::vector<FootSphere> feet_;
  std::vector<std::string> joint_names_;
  std::vector<int> body_of_link_;
  std::vector<Eigen::Isometry3d> link_in_body_;
  double total_mass_ = 0.0;
};

}  // namespace braver
