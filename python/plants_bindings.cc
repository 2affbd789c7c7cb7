// Bindings of plants/: the controller's robot model and the plant's port structs.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "systems/model/plant_ports.h"
#include "systems/model/robot_model.h"
#include "systems/model/urdf_model.h"
#include "python/bindings.h"
#include "python/port_values.h"
#include "systems/framework/input_error.h"

namespace braver::python {
namespace {

int Foot(const RobotModel& m, py::handle foot) {
  if (py::isinstance<py::int_>(foot)) {
    const int i = foot.cast<int>();
    if (i >= 0 && i < m.num_feet()) return i;
  } else if (py::isinstance<py::str>(foot)) {
    for (int i = 0; i < m.num_feet(); ++i)
      if (m.foot_names()[i] == foot.cast<std::string>()) return i;
  }
  std::string names;
  for (const auto& n : m.foot_names()) names += (names.empty() ? "" : ", ") + n;
  throw InputError("no foot " + std::string(py::repr(foot)) + "; give an index 0.." + std::to_string(m.num_feet() - 1) +
                   " or a foot link name: " + names);
}

const char* kRobotModelDoc = R"(The controller's contact-free rigid-body model (systems/model/robot_model.h), from a URDF.

    m = braver.RobotModel()          # plants/models/braver.urdf; or RobotModel("my.urdf")
    m.update(q, v)
    m.M, m.h, m.com, m.J_com         # numpy, world frame, SI

q (nq = 7 + n): torso position (m, world), torso quaternion w x y z (torso to world), n joint
angles (joint_names order). v (nv = 6 + n): torso angular velocity (world), linear velocity of
the torso origin (world), n joint rates. M v_dot + h = S' tau + sum J' f with h = C v + g.
Feet by index (foot_names order) or link name. The same figures as `braver model --json`.)";

}  // namespace

void BindPlants(py::module_& m) {
  PortValues& pv = PortValues::Instance();
  pv.Add<RobotState>(
      [](const RobotState& s) -> py::object {
        py::dict d;
        d["q"] = ToArray(s.q);
        d["v"] = ToArray(s.v);
        return d;
      },
      [](py::handle h, RobotState* s) {
        if (!py::isinstance<py::dict>(h) || !h.cast<py::dict>().contains("q") || !h.cast<py::dict>().contains("v")) {
          throw InputError("a RobotState is a dict {'q': 13 numbers, 'v': 12 numbers}");
        }
        FromArray(h.cast<py::dict>()["q"], 13, s->q.data(), "a RobotState q");
        FromArray(h.cast<py::dict>()["v"], 12, s->v.data(), "a RobotState v");
      });
  pv.Add<TorsoMotion>([](const TorsoMotion& t) -> py::object {
    py::dict d;
    d["rotation"] = ToArray(t.rotation);
    d["position"] = ToArray(t.position);
    d["angular_velocity"] = ToArray(t.angular_velocity);
    d["linear_acceleration"] = ToArray(t.linear_acceleration);
    d["angular_acceleration"] = ToArray(t.angular_acceleration);
    return d;
  });
  pv.Add<ContactTruth>([](const ContactTruth& c) -> py::object {
    py::dict d;
    d["forces"] = ToArray(c.forces);
    d["in_contact"] = py::make_tuple(c.in_contact[0], c.in_contact[1]);
    return d;
  });

  py::class_<RobotModel>(m, "RobotModel", kRobotModelDoc)
      .def(py::init([](const std::string& urdf, double gravity) {
             return RobotModel(urdf.empty() ? UrdfModel::BraverUrdfPath() : urdf, gravity);
           }),
           py::arg("urdf") = "", py::arg("gravity") = 9.81, "loads the URDF ('' : BRAVER's); gravity m/s^2 along -z")
      .def("update", [](RobotModel& r, py::handle q, py::handle v) {
             Eigen::VectorXd qq(r.nq()), vv(r.nv());
             FromArray(q, r.nq(), qq.data(), "RobotModel.update: q");
             FromArray(v, r.nv(), vv.data(), "RobotModel.update: v");
             if (!qq.allFinite() || !vv.allFinite()) throw InputError("RobotModel.update: q and v must be finite");
             if (qq.segment<4>(3).norm() < 1e-9) throw InputError("RobotModel.update: the quaternion q[3:7] is zero");
             r.Update(qq, vv);
           }, py::arg("q"), py::arg("v"), "recomputes everything at state (q, v) (the quaternion is normalized)")
      .def_property_readonly("nq", &RobotModel::nq, "7 + number of joints")
      .def_property_readonly("nv", &RobotModel::nv, "6 + number of joints")
      .def_property_readonly("num_joints", &RobotModel::num_joints, "number of actuated joints")
      .def_property_readonly("mass", &RobotModel::total_mass, "total mass, kg")
      .def_property_readonly("gravity", &RobotModel::gravity, "m/s^2 along world -z")
      .def_property_readonly("joint_names", &RobotModel::joint_names, "URDF joint names in q order")
      .def_property_readonly("foot_names", &RobotModel::foot_names, "links carrying the foot spheres")
      .def_property_readonly("effort_limits", [](const RobotModel& r) { return ToArray(r.effort_limits()); }, "N m")
      .def_property_readonly("lower_limits", [](const RobotModel& r) { return ToArray(r.lower_limits()); }, "rad")
      .def_property_readonly("upper_limits", [](const RobotModel& r) { return ToArray(r.upper_limits()); }, "rad")
      .def_property_readonly("q", [](const RobotModel& r) { return ToArray(r.q()); }, "the state of the last update")
      .def_property_readonly("v", [](const RobotModel& r) { return ToArray(r.v()); }, "the velocity of the last update")
      .def_property_readonly("M", [](const RobotModel& r) { return ToArray(r.mass_matrix()); }, "mass matrix (nv x nv)")
      .def_property_readonly("h", [](const RobotModel& r) { return ToArray(r.bias_forces()); }, "h = C(q, v) v + g(q) (nv)")
      .def_property_readonly("com", [](const RobotModel& r) { return ToArray(r.com_position()); }, "CoM, m, world")
      .def_property_readonly("com_velocity", [](const RobotModel& r) { return ToArray(r.com_velocity()); }, "m/s, world")
      .def_property_readonly("J_com", [](const RobotModel& r) { return ToArray(r.com_jacobian()); }, "3 x nv: c_dot = J_com v")
      .def_property_readonly("centroidal_inertia", [](const RobotModel& r) { return ToArray(r.centroidal_inertia()); },
                             "locked inertia about the CoM, kg m^2, world")
      .def_property_readonly("centroidal_momentum", [](const RobotModel& r) { return ToArray(r.centroidal_momentum()); },
                             "[angular momentum about the CoM (N m s); linear momentum (N s)]")
      .def_property_readonly("torso_position", [](const RobotModel& r) { return ToArray(r.torso_position()); }, "m, world")
      .def_property_readonly("torso_rotation", [](const RobotModel& r) { return ToArray(r.torso_rotation()); }, "torso to world")
      .def("foot_position", [](const RobotModel& r, py::handle f) { return ToArray(r.foot_position(Foot(r, f))); },
           py::arg("foot"), "centre of the foot sphere, m, world")
      .def("foot_jacobian", [](const RobotModel& r, py::handle f) { return ToArray(r.foot_jacobian(Foot(r, f))); },
           py::arg("foot"), "3 x nv: foot-centre velocity = J v")
      .def("foot_jacobian_dot_v", [](const RobotModel& r, py::handle f) { return ToArray(r.foot_jacobian_dot_v(Foot(r, f))); },
           py::arg("foot"), "J_dot v (3): foot-centre acceleration = J v_dot + J_dot v");
}

}  // namespace braver::python
