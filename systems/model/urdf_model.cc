#include "systems/model/urdf_model.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "systems/framework/input_error.h"
#include "systems/framework/data_path.h"

namespace braver {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Collects urdfdom's console messages so that a parse failure can quote them.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages_ += text + "\n";
  }
  const std::string& messages() const { return messages_; }

 private:
  std::string messages_;
};

urdf::ModelInterfaceSharedPtr ParseWithUrdfdom(const std::string& xml, std::string* messages) {
  static std::mutex mutex;  // console_bridge's handler is process-wide
  std::lock_guard<std::mutex> lock(mutex);
  CapturingOutputHandler handler;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    *messages += std::string(e.what()) + "\n";
  }
  console_bridge::useOutputHandler(previous);
  *messages += handler.messages();
  return model;
}

// TinyXML 2.6 (Debian's, under urdfdom) trusts a UTF-8 lead byte's length: a multi-byte sequence cut
// short by the end of the text makes it read past the terminator (ASan: heap-buffer-overflow in
// TiXmlBase::GetEntity, found by fuzz_urdf), and a NUL byte ends its document silently. So the
// text must be well-formed UTF-8 without NUL bytes before TinyXML sees it (RFC 3629: no overlong
// forms, no surrogates, nothing above U+10FFFF).
void CheckUtf8(const std::string& xml, const std::string& src) {
  const auto fail = [&](std::size_t at, const std::string& what) {
    const long line = 1 + std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(at), '\n');
    throw InputError(src + ": " + what + " at byte " + std::to_string(at) + " (line " + std::to_string(line) +
                     "); a URDF is UTF-8 (or ASCII) text: re-save it as UTF-8.");
  };
  const auto* b = reinterpret_cast<const unsigned char*>(xml.data());
  const std::size_t n = xml.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned c = b[i];
    if (c == 0) fail(i, "a NUL byte");
    if (c < 0x80) {
      ++i;
      continue;
    }
    int len = 0;
    unsigned lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) {
      len = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      len = 3;
      if (c == 0xE0) lo = 0xA0;
      if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;
    } else {
      fail(i, "an invalid UTF-8 byte");
    }
    if (i + static_cast<std::size_t>(len) > n) fail(i, "a UTF-8 sequence cut short by the end of the text");
    for (int k = 1; k < len; ++k) {
      const unsigned ck = b[i + static_cast<std::size_t>(k)];
      if (ck < (k == 1 ? lo : 0x80u) || ck > (k == 1 ? hi : 0xBFu)) fail(i, "a malformed UTF-8 sequence");
    }
    i += static_cast<std::size_t>(len);
  }
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  Eigen::Quaterniond quat(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  x.linear() = quat.normalized().toRotationMatrix();
  return x;
}

std::string Fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// Checks that `inertia` (about the CoM) is positive definite and obeys the triangle
// inequality of its principal moments.
void CheckInertia(const std::string& where, const Eigen::Matrix3d& inertia) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
  const Eigen::Vector3d p = solver.eigenvalues();  // ascending
  const std::string moments = Fmt(p[0]) + ", " + Fmt(p[1]) + ", " + Fmt(p[2]);
  if (!(p[0] > 0.0)) {
    throw InputError(where + ": the inertia is not positive definite (principal moments " +
                     moments + " kg m^2). Every principal moment must be > 0: check ixx, iyy, " +
                     "izz and the products ixy, ixz, iyz.");
  }
  if (p[2] > (p[0] + p[1]) * (1.0 + 1e-9)) {
    throw InputError(where + ": the inertia violates the triangle inequality (principal " +
                     "moments " + moments + " kg m^2; the largest may not exceed the sum of " +
                     "the other two). No rigid body has this inertia: check ixx, iyy, izz.");
  }
}

Eigen::Matrix3d SkewSquaredShift(const Eigen::Vector3d& r) {
  // Parallel-axis term m (|r|^2 I - r r') without the mass.
  return r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose();
}

struct XmlJoint {
  std::string name, type, parent, child;
  int order = 0;
};

// The tree as the XML writes it (document order; urdfdom keeps alphabetical maps).
struct XmlTree {
  std::vector<std::string> link_names;
  std::set<std::string> link_set;
  std::vector<XmlJoint> joints;
  std::map<std::string, int> parent_joint_of;  // child link -> index into joints
  // Children of each link in document order of their joints.
  std::map<std::string, std::vector<int>> child_joints;
};

void ReadXmlLinks(const TiXmlElement& robot, const std::string& src, XmlTree* tree) {
  for (const TiXmlElement* e = robot.FirstChildElement("link"); e;
       e = e->NextSiblingElement("link")) {
    const char* n = e->Attribute("name");
    if (n == nullptr || std::string(n).empty()) {
      throw InputError(src + ": a <link> at line " + std::to_string(e->Row()) +
                       " has no name attribute: add name=\"...\".");
    }
    if (!tree->link_set.insert(n).second) {
      throw InputError(src + ": two links are named '" + std::string(n) +
                       "': link names must be unique.");
    }
    tree->link_names.push_back(n);
  }
  if (tree->link_names.empty()) throw InputError(src + ": the robot has no <link>.");
}

// One <joint> element, checked against the links read so far and the joints before it.
void ReadXmlJoint(const TiXmlElement& e, const std::string& src, std::set<std::string>* joint_set,
                  XmlTree* tree) {
  XmlJoint j;
  j.order = static_cast<int>(tree->joints.size());
  const char* n = e.Attribute("name");
  const std::string at = " (line " + std::to_string(e.Row()) + ")";
  if (n == nullptr || std::string(n).empty()) {
    throw InputError(src + ": a <joint>" + at + " has no name attribute: add name=\"...\".");
  }
  j.name = n;
  if (!joint_set->insert(j.name).second) {
    throw InputError(src + ": two joints are named '" + j.name + "': joint names must be unique.");
  }
  const char* t = e.Attribute("type");
  j.type = t ? t : "";
  const TiXmlElement* p = e.FirstChildElement("parent");
  const TiXmlElement* c = e.FirstChildElement("child");
  const char* pl = p ? p->Attribute("link") : nullptr;
  const char* cl = c ? c->Attribute("link") : nullptr;
  if (pl == nullptr || cl == nullptr) {
    throw InputError(src + ": joint '" + j.name + "'" + at +
                     " needs <parent link=\"...\"/> and <child link=\"...\"/>.");
  }
  j.parent = pl;
  j.child = cl;
  for (const std::string* l : {&j.parent, &j.child}) {
    if (!tree->link_set.count(*l)) {
      throw InputError(src + ": joint '" + j.name + "' names link '" + *l +
                       "', which is not defined: add <link name=\"" + *l +
                       "\"> or fix the name.");
    }
  }
  if (j.parent == j.child) {
    throw InputError(src + ": joint '" + j.name + "' joins link '" + j.child + "' to itself.");
  }
  auto [it, fresh] = tree->parent_joint_of.emplace(j.child, j.order);
  if (!fresh) {
    throw InputError(src + ": link '" + j.child + "' has two parents (joints '" +
                     tree->joints[it->second].name + "' and '" + j.name +
                     "'): a URDF is a tree; remove one of the joints (closed loops are not " +
                     "supported).");
  }
  tree->joints.push_back(j);
}

// Structure from the XML itself (document order, clear messages).
XmlTree ReadXmlTree(const std::string& xml, const std::string& src) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    throw InputError(src + ": XML error at line " + std::to_string(doc.ErrorRow()) +
                     ", column " + std::to_string(doc.ErrorCol()) + ": " + doc.ErrorDesc() +
                     ". Fix the XML (an unclosed tag or a missing quote is the usual cause).");
  }
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || std::string(robot->Value()) != "robot") {
    throw InputError(src + ": the root element must be <robot name=\"...\">.");
  }
  XmlTree tree;
  ReadXmlLinks(*robot, src, &tree);
  std::set<std::string> joint_set;
  for (const TiXmlElement* e = robot->FirstChildElement("joint"); e;
       e = e->NextSiblingElement("joint")) {
    ReadXmlJoint(*e, src, &joint_set, &tree);
  }
  for (const XmlJoint& j : tree.joints) tree.child_joints[j.parent].push_back(j.order);
  return tree;
}

// The links reachable from `root` (itself included).
std::set<std::string> Subtree(XmlTree* tree, const std::string& root) {
  std::set<std::string> seen;
  std::vector<std::string> stack{root};
  while (!stack.empty()) {
    std::string l = stack.back();
    stack.pop_back();
    if (!seen.insert(l).second) continue;
    for (int ji : tree->child_joints[l]) stack.push_back(tree->joints[ji].child);
  }
  return seen;
}

// The root: the link that is nobody's child with the largest subtree; every link must be in it.
std::string FindRoot(XmlTree* tree, const std::string& src) {
  std::string root;
  int root_size = 0;
  for (const std::string& l : tree->link_names) {
    if (tree->parent_joint_of.count(l)) continue;
    const int size = static_cast<int>(Subtree(tree, l).size());
    if (size > root_size) {
      root = l;
      root_size = size;
    }
  }
  if (root.empty()) {
    throw InputError(src + ": every link is the child of a joint, so there is no root link " +
                     "(the joints form a cycle). A URDF must be a tree.");
  }
  if (root_size != static_cast<int>(tree->link_names.size())) {
    const std::set<std::string> reachable = Subtree(tree, root);
    for (const std::string& l : tree->link_names) {
      if (!reachable.count(l)) {
        throw InputError(src + ": link '" + l + "' is not connected to the tree rooted at '" +
                         root + "': add a joint with <child link=\"" + l +
                         "\"/> to attach it, or remove it.");
      }
    }
  }
  return root;
}

// A massless "world" root with a single floating joint: its child floats instead.
std::string FloatingRoot(const urdf::ModelInterface& urdf, XmlTree* tree, const std::string& root,
                         const std::string& src) {
  urdf::LinkConstSharedPtr r = urdf.getLink(root);
  const std::vector<int>& kids = tree->child_joints[root];
  bool floating_child = kids.size() == 1 && tree->joints[kids[0]].type == "floating";
  if (!r->inertial && floating_child) return tree->joints[kids[0]].child;
  if (root == "world" && !r->inertial) {
    throw InputError(src + ": the root link is 'world' without a floating joint: fixed-base " +
                     "robots are not supported (the root floats). Remove the 'world' link " +
                     "and its joint, or make that joint type=\"floating\".");
  }
  return root;
}

// The joint's limits: none for a fixed joint, open for a continuous one (a <limit> there may
// give effort and velocity), checked for revolute and prismatic ones.
void ReadJointLimits(const urdf::Joint& uj, const XmlJoint& xj, const std::string& jwhere,
                     UrdfJoint* j) {
  if (j->type == UrdfJointType::kContinuous) {
    j->lower = -kInf;
    j->upper = kInf;
    j->effort = (uj.limits && uj.limits->effort > 0) ? uj.limits->effort : kInf;
    j->velocity = (uj.limits && uj.limits->velocity > 0) ? uj.limits->velocity : kInf;
  } else if (j->type != UrdfJointType::kFixed) {
    if (!uj.limits) {
      throw InputError(jwhere + ": a " + xj.type + " joint needs <limit lower=... " +
                       "upper=... effort=... velocity=.../>.");
    }
    j->lower = uj.limits->lower;
    j->upper = uj.limits->upper;
    j->effort = uj.limits->effort;
    j->velocity = uj.limits->velocity;
    if (!(j->lower <= j->upper)) {
      throw InputError(jwhere + ": <limit> lower (" + Fmt(j->lower) + ") is above upper (" +
                       Fmt(j->upper) + ").");
    }
    if (!(j->effort > 0) || !(j->velocity > 0)) {
      throw InputError(jwhere + ": <limit> effort and velocity must be > 0 (the plant " +
                       "clamps torques to the effort limit); got effort " + Fmt(j->effort) +
                       ", velocity " + Fmt(j->velocity) + ".");
    }
  }
}

// The joint from the parent link: type, origin, axis and limits.
UrdfJoint ReadJoint(const urdf::Joint& uj, const XmlJoint& xj, const std::string& src) {
  const std::string jwhere = src + ", joint '" + xj.name + "'";
  UrdfJoint j;
  j.name = xj.name;
  j.parent_to_child = ToIsometry(uj.parent_to_joint_origin_transform);
  switch (uj.type) {
    case urdf::Joint::REVOLUTE: j.type = UrdfJointType::kRevolute; break;
    case urdf::Joint::CONTINUOUS: j.type = UrdfJointType::kContinuous; break;
    case urdf::Joint::PRISMATIC: j.type = UrdfJointType::kPrismatic; break;
    case urdf::Joint::FIXED: j.type = UrdfJointType::kFixed; break;
    default:
      throw InputError(jwhere + ": joint type '" + xj.type + "' is not supported here. " +
                       "Supported: revolute, continuous, prismatic, fixed; only the root " +
                       "link floats (do not use floating or planar joints inside the tree).");
  }
  if (j.type != UrdfJointType::kFixed) {
    Eigen::Vector3d axis(uj.axis.x, uj.axis.y, uj.axis.z);
    if (!(axis.norm() > 1e-12)) {
      throw InputError(jwhere + ": the <axis xyz> is zero; give a nonzero direction.");
    }
    j.axis = axis.normalized();
  }
  ReadJointLimits(uj, xj, jwhere, &j);
  return j;
}

// The link's <inertial> (required on a link that moves) and its collision spheres.
void ReadInertialAndSpheres(const urdf::Link& ul, const std::string& where, UrdfLink* link) {
  if (ul.inertial) {
    link->has_inertial = true;
    const urdf::Inertial& in = *ul.inertial;
    if (!(in.mass > 0.0)) {
      throw InputError(where + ": the mass is " + Fmt(in.mass) + " kg; it must be > 0 (or " +
                       "remove the <inertial> of a massless link on a fixed joint).");
    }
    Eigen::Matrix3d i_local;
    i_local << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Isometry3d x = ToIsometry(in.origin);
    link->inertial.mass = in.mass;
    link->inertial.com = x.translation();
    link->inertial.inertia = x.linear() * i_local * x.linear().transpose();
    CheckInertia(where, link->inertial.inertia);
  } else if (link->parent >= 0 && link->joint.type != UrdfJointType::kFixed) {
    throw InputError(where + " has no <inertial>, but it moves on joint '" +
                     link->joint.name + "': give it <inertial> with <mass> and <inertia> " +
                     "(only links on fixed joints may be massless).");
  }
  for (const urdf::CollisionSharedPtr& c : ul.collision_array) {
    if (!c || !c->geometry || c->geometry->type != urdf::Geometry::SPHERE) continue;
    const auto& sphere = static_cast<const urdf::Sphere&>(*c->geometry);
    if (!(sphere.radius > 0.0)) {
      throw InputError(where + ": a collision sphere has radius " + Fmt(sphere.radius) +
                       "; it must be > 0.");
    }
    UrdfSphere s;
    s.center = ToIsometry(c->origin).translation();
    s.radius = sphere.radius;
    link->spheres.push_back(s);
  }
}

// The links in a depth-first pre-order walk from `root`, children in document order.
std::vector<UrdfLink> ReadLinks(const urdf::ModelInterface& urdf, XmlTree* tree,
                                const std::string& root, const std::string& src) {
  std::vector<UrdfLink> links;
  std::vector<std::pair<std::string, int>> stack{{root, -1}};
  while (!stack.empty()) {
    auto [lname, parent] = stack.back();
    stack.pop_back();
    urdf::LinkConstSharedPtr ul = urdf.getLink(lname);
    UrdfLink link;
    link.name = lname;
    link.parent = parent;
    if (parent >= 0) {
      const XmlJoint& xj = tree->joints[tree->parent_joint_of[lname]];
      link.joint = ReadJoint(*urdf.getJoint(xj.name), xj, src);
    }
    ReadInertialAndSpheres(*ul, src + ", link '" + lname + "'", &link);
    const int index = static_cast<int>(links.size());
    if (parent >= 0) links[parent].children.push_back(index);
    links.push_back(std::move(link));
    const std::vector<int>& kids = tree->child_joints[lname];
    for (auto k = kids.rbegin(); k != kids.rend(); ++k) {
      stack.push_back({tree->joints[*k].child, index});  // reversed: first child popped first
    }
  }
  return links;
}

}  // namespace

std::string UrdfModel::BraverUrdfPath() {
  return DataPath("plants/models/braver.urdf");
}

UrdfModel UrdfModel::FromFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw InputError("URDF file '" + path + "' cannot be opened: check the path (relative " +
                     "paths are relative to the working directory). BRAVER's model is " +
                     BraverUrdfPath() + ".");
  }
  std::stringstream text;
  text << in.rdbuf();
  UrdfModel model;
  model.source_ = path;
  model.Build(text.str());
  return model;
}

UrdfModel UrdfModel::FromString(const std::string& xml, const std::string& source) {
  UrdfModel model;
  model.source_ = source;
  model.Build(xml);
  return model;
}

int UrdfModel::JointIndex(const std::string& name) const {
  for (int i = 0; i < num_joints(); ++i) {
    if (joint(i).name == name) return i;
  }
  return -1;
}

int UrdfModel::BodyIndexOfLink(const std::string& link) const {
  for (size_t b = 0; b < bodies_.size(); ++b) {
    for (int l : bodies_[b].links) {
      if (links_[l].name == link) return static_cast<int>(b);
    }
  }
  return -1;
}

void UrdfModel::Build(const std::string& xml) {
  const std::string src = "URDF '" + source_ + "'";

  CheckUtf8(xml, src);
  XmlTree tree = ReadXmlTree(xml, src);
  std::string root = FindRoot(&tree, src);

  // ---- Values from urdfdom. ----
  std::string messages;
  urdf::ModelInterfaceSharedPtr urdf = ParseWithUrdfdom(xml, &messages);
  if (!urdf) {
    throw InputError(src + ": urdfdom could not read the model" +
                     (messages.empty() ? std::string(".") : ": " + messages) +
                     "Check the numbers in <origin>, <inertia>, <limit> and <axis>, and that " +
                     "every revolute and prismatic joint has <limit effort=... velocity=...>.");
  }
  name_ = urdf->getName();
  root = FloatingRoot(*urdf, &tree, root, src);
  links_ = ReadLinks(*urdf, &tree, root, src);

  MergeFixedJoints();
  FindFeet();
}

void UrdfModel::MergeFixedJoints() {
  bodies_.clear();
  joint_names_.clear();
  // For each link: its body and its pose in the body frame.
  std::vector<int> body_of(links_.size(), -1);
  std::vector<Eigen::Isometry3d> in_body(links_.size(), Eigen::Isometry3d::Identity());
  // Mass sums per body: total mass, first moment (kg m), inertia about the body origin.
  std::vector<double> mass;
  std::vector<Eigen::Vector3d> moment;
  std::vector<Eigen::Matrix3d> inertia_origin;
  for (size_t i = 0; i < links_.size(); ++i) {
    const UrdfLink& link = links_[i];
    if (link.parent < 0 || link.joint.type != UrdfJointType::kFixed) {
      UrdfBody body;
      body.name = link.name;
      if (link.parent >= 0) {
        body.parent = body_of[link.parent];
        body.joint = link.joint;
        body.joint.parent_to_child = in_body[link.parent] * link.joint.parent_to_child;
        joint_names_.push_back(link.joint.name);
      }
      body_of[i] = static_cast<int>(bodies_.size());
      bodies_.push_back(body);
      mass.push_back(0.0);
      moment.push_back(Eigen::Vector3d::Zero());
      inertia_origin.push_back(Eigen::Matrix3d::Zero());
    } else {
      body_of[i] = body_of[link.parent];
      in_body[i] = in_body[link.parent] * link.joint.parent_to_child;
    }
    const int b = body_of[i];
    bodies_[b].links.push_back(static_cast<int>(i));
    if (link.has_inertial) {
      const double m = link.inertial.mass;
      const Eigen::Vector3d c = in_body[i] * link.inertial.com;
      const Eigen::Matrix3d r = in_body[i].linear();
      mass[b] += m;
      moment[b] += m * c;
      inertia_origin[b] += r * link.inertial.inertia * r.transpose() + m * SkewSquaredShift(c);
    }
  }
  total_mass_ = 0.0;
  for (size_t b = 0; b < bodies_.size(); ++b) {
    if (!(mass[b] > 0.0)) {
      throw InputError("URDF '" + source_ + "', link '" + bodies_[b].name + "' has no " +
                       "<inertial> and nothing with mass is fixed to it, but it floats (it is " +
                       "the root): give it <inertial> with <mass> and <inertia>.");
    }
    UrdfInertial& in = bodies_[b].inertial;
    in.mass = mass[b];
    in.com = moment[b] / mass[b];
    in.inertia = inertia_origin[b] - mass[b] * SkewSquaredShift(in.com);
    in.inertia = 0.5 * (in.inertia + in.inertia.transpose()).eval();
    total_mass_ += mass[b];
  }
  link_in_body_ = in_body;
  body_of_link_ = body_of;
}

UrdfModel UrdfModel::WithLinkInertial(int i, const UrdfInertial& inertial) const {
  if (i < 0 || i >= static_cast<int>(links_.size())) {
    throw InputError("URDF '" + source_ + "': no link " + std::to_string(i) + " (it has " + std::to_string(links_.size()) + ")");
  }
  if (!(inertial.mass > 0.0) || !inertial.com.allFinite() || !inertial.inertia.allFinite()) {
    throw InputError("URDF '" + source_ + "', link '" + links_[i].name + "': a changed mass must be > 0 kg and finite");
  }
  UrdfModel m = *this;
  m.links_[i].inertial = inertial;
  m.links_[i].has_inertial = true;
  m.MergeFixedJoints();
  m.FindFeet();
  return m;
}

void UrdfModel::FindFeet() {
  feet_.clear();
  for (size_t i = 0; i < links_.size(); ++i) {
    const UrdfLink& link = links_[i];
    if (!link.children.empty()) continue;
    for (const UrdfSphere& s : link.spheres) {
      FootSphere foot;
      foot.link = link.name;
      foot.body = body_of_link_[i];
      foot.center = link_in_body_[i] * s.center;
      foot.radius = s.radius;
      feet_.push_back(foot);
    }
  }
  if (feet_.empty()) {
    throw InputError("URDF '" + source_ + "': no foot sphere found. A foot is a " +
                     "<collision><geometry><sphere radius=\"...\"/></geometry></collision> on " +
                     "a leaf link (a link without children); add one to each foot link.");
  }
}

}  // namespace braver
