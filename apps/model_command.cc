#include "apps/model_command.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <numbers>
#include <random>
#include <sstream>

#include <Eigen/Core>

#include "apps/cli.h"
#include "systems/model/robot_model.h"
#include "systems/model/urdf_model.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

// Uniform in [0, 1) from 53 random bits (std::uniform_real_distribution differs across libraries).
double Uniform(std::mt19937_64& e) { return static_cast<double>(e() >> 11) / 9007199254740992.0; }

void RandomState(const RobotModel& model, std::uint64_t seed, Eigen::VectorXd* q, Eigen::VectorXd* v) {
  std::mt19937_64 e(seed);
  const int n = model.num_joints();
  q->resize(7 + n);
  v->resize(6 + n);
  (*q)[0] = -1.0 + 2.0 * Uniform(e);
  (*q)[1] = -1.0 + 2.0 * Uniform(e);
  (*q)[2] = Uniform(e);
  // Shoemake's uniform random unit quaternion.
  const double u1 = Uniform(e), u2 = 2 * std::numbers::pi * Uniform(e), u3 = 2 * std::numbers::pi * Uniform(e);
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  (*q)[3] = b * std::cos(u3);  // w
  (*q)[4] = a * std::sin(u2);
  (*q)[5] = a * std::cos(u2);
  (*q)[6] = b * std::sin(u3);
  for (int i = 0; i < n; ++i) {
    double lo = model.lower_limits()[i], hi = model.upper_limits()[i];
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
      lo = -std::numbers::pi;
      hi = std::numbers::pi;
    }
    (*q)[7 + i] = lo + (hi - lo) * Uniform(e);
  }
  for (int i = 0; i < 6 + n; ++i) (*v)[i] = -1.0 + 2.0 * Uniform(e);
}

Eigen::VectorXd ReadVector(const YAML::Node& root, const std::string& key, int size, const std::string& what,
                           const std::string& file) {
  const YAML::Node n = root[key];
  const std::string where = "state file '" + file + "': ";
  if (!n) throw InputError(where + "missing field \"" + key + "\" (a list of " + std::to_string(size) + " numbers: " + what + ")");
  if (!n.IsSequence()) throw InputError(where + "field \"" + key + "\" must be a list of " + std::to_string(size) + " numbers");
  if (static_cast<int>(n.size()) != size) {
    throw InputError(where + "field \"" + key + "\" has " + std::to_string(n.size()) + " entries; expected " +
                     std::to_string(size) + " (" + what + ")");
  }
  Eigen::VectorXd v(size);
  for (int i = 0; i < size; ++i) {
    try {
      v[i] = n[i].as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(where + "entry " + std::to_string(i) + " of \"" + key + "\" is not a number");
    }
    if (!std::isfinite(v[i])) throw InputError(where + "entry " + std::to_string(i) + " of \"" + key + "\" is not finite");
  }
  return v;
}

}  // namespace

void ReadModelState(const RobotModel& model, const std::string& text, const std::string& file, Eigen::VectorXd* q,
                    Eigen::VectorXd* v) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError("state file '" + file + "' is not valid JSON: line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw InputError("state file '" + file + "' must hold a JSON object {\"q\": [...], \"v\": [...]}");
  const int n = model.num_joints();
  const std::string nj = std::to_string(n);
  *q = ReadVector(root, "q", 7 + n, "base position x y z, base quaternion w x y z, " + nj + " joint angles", file);
  *v = ReadVector(root, "v", 6 + n,
                  "base angular velocity (world), base linear velocity of the torso origin (world), " + nj + " joint rates",
                  file);
  const double norm = q->segment<4>(3).norm();
  if (!(std::abs(norm - 1.0) <= 1e-9)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", norm);
    throw InputError("state file '" + file + "': the quaternion q[3:7] (w x y z) must have unit norm (within 1e-9), its norm is " + buf);
  }
}

void CheckModelFinite(const RobotModel& m, const std::string& file) {
  const bool finite = m.mass_matrix().allFinite() && m.bias_forces().allFinite() && m.com_position().allFinite() &&
                      m.com_jacobian().allFinite();
  bool feet = true;
  for (int i = 0; i < m.num_feet(); ++i) feet = feet && m.foot_jacobian(i).allFinite() && m.foot_jacobian_dot_v(i).allFinite();
  if (!finite || !feet) {
    throw InputError("state file '" + file + "': the model is not finite at this state (an entry of q or v too large; "
                     "positions of metres and velocities of a few m/s or rad/s are what it is for)");
  }
}

namespace {

void ReadState(const RobotModel& model, const std::string& file, Eigen::VectorXd* q, Eigen::VectorXd* v) {
  std::ifstream f(file);
  if (!f) throw InputError("cannot read the state file '" + file + "' (missing or unreadable); give a JSON file {\"q\": [...], \"v\": [...]}");
  std::stringstream s;
  s << f.rdbuf();
  ReadModelState(model, s.str(), file, q, v);
}

std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string Str(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      o += buf;
    } else {
      o += c;
    }
  }
  return o + "\"";
}

template <class V>
std::string List(const V& v) {
  std::string o = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) o += (i ? ", " : "") + Num(v[i]);
  return o + "]";
}

std::string Rows(const Eigen::MatrixXd& m) {
  std::string o = "[\n";
  for (Eigen::Index r = 0; r < m.rows(); ++r) o += "    " + List(Eigen::VectorXd(m.row(r).transpose())) + (r + 1 < m.rows() ? ",\n" : "\n");
  return o + "  ]";
}

bool Contains(std::string s, const std::string& word) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s.find(word) != std::string::npos;
}

std::string ModelJson(const RobotModel& m, const std::string& urdf) {
  // Left and right feet: by link name when the names say so, else the first foot in tree order.
  int left = 0, right = 1;
  const auto& feet = m.foot_names();
  if (Contains(feet[1], "left") && Contains(feet[0], "right")) std::swap(left, right);
  std::string names = "[";
  for (size_t i = 0; i < m.joint_names().size(); ++i) names += (i ? ", " : "") + Str(m.joint_names()[i]);
  names += "]";
  std::ostringstream o;
  o << "{\n"
    << "  \"urdf\": " << Str(urdf) << ",\n"
    << "  \"q\": " << List(m.q()) << ",\n"
    << "  \"v\": " << List(m.v()) << ",\n"
    << "  \"joint_names\": " << names << ",\n"
    << "  \"mass\": " << Num(m.total_mass()) << ",\n"
    << "  \"M\": " << Rows(m.mass_matrix()) << ",\n"
    << "  \"h\": " << List(m.bias_forces()) << ",\n"
    << "  \"com\": " << List(m.com_position()) << ",\n"
    << "  \"J_com\": " << Rows(m.com_jacobian()) << ",\n"
    << "  \"p_left_foot\": " << List(m.foot_position(left)) << ",\n"
    << "  \"p_right_foot\": " << List(m.foot_position(right)) << ",\n"
    << "  \"J_left_foot\": " << Rows(m.foot_jacobian(left)) << ",\n"
    << "  \"J_right_foot\": " << Rows(m.foot_jacobian(right)) << ",\n"
    << "  \"Jdotv_left_foot\": " << List(m.foot_jacobian_dot_v(left)) << ",\n"
    << "  \"Jdotv_right_foot\": " << List(m.foot_jacobian_dot_v(right)) << ",\n"
    << "  \"foot_links\": [" << Str(feet[left]) << ", " << Str(feet[right]) << "]\n"
    << "}\n";
  return o.str();
}

}  // namespace

int ModelCommand(const std::vector<std::string>& args) {
  CLI::App app("Prints the controller's robot model at one state as JSON: q, v, M, h, CoM and its Jacobian, foot "
               "positions, Jacobians and J-dot v (world frame; v = [angular velocity (world), torso origin velocity "
               "(world), joint rates]).",
               "model");
  std::uint64_t seed = 0;
  std::string state_file, urdf;
  bool json = false;
  auto* random = app.add_option("--random", seed, "evaluate at a random state from this seed");
  auto* state = app.add_option("--state", state_file, "evaluate at the state in this JSON file: {\"q\": [...], \"v\": [...]}");
  random->excludes(state);
  state->excludes(random);
  app.add_flag("--json", json, "print JSON (the output format; the flag is accepted for clarity)");
  app.add_option("--urdf", urdf, "robot model (default: plants/models/braver.urdf)");
  if (int rc = Parse(app, args); rc >= 0) return rc;
  if (random->count() == 0 && state->count() == 0) {
    throw InputError("give the state: --random SEED or --state FILE (see braver model --help)");
  }
  if (urdf.empty()) urdf = UrdfModel::BraverUrdfPath();
  RobotModel model(urdf);
  if (model.num_feet() != 2) {
    throw InputError("the model '" + urdf + "' has " + std::to_string(model.num_feet()) +
                     " foot spheres; braver model reports a left and a right foot (a biped with 2)");
  }
  Eigen::VectorXd q, v;
  if (random->count() > 0) {
    RandomState(model, seed, &q, &v);
  } else {
    ReadState(model, state_file, &q, &v);
  }
  model.Update(q, v);
  CheckModelFinite(model, random->count() > 0 ? "--random" : state_file);
  std::cout << ModelJson(model, urdf);
  return 0;
}

}  // namespace braver
