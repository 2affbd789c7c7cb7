// Bindings of the block layers (systems/common, sensors, estimators, controllers): their port
// structs as dicts of their C++ fields (per-leg arrays: lists indexed 0 = left, 1 = right).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "python/bindings.h"
#include "python/port_values.h"
#include "systems/common/gait_state.h"
#include "systems/controllers/controller_types.h"
#include "systems/estimators/estimator_health.h"
#include "systems/sensors/imu_sample.h"
#include "systems/sensors/joint_sample.h"

namespace braver::python {
namespace {

template <class T>
py::list PerLeg(const T (&x)[kNumLegs]) {
  py::list l;
  for (const T& v : x) {
    if constexpr (std::is_arithmetic_v<T>) {
      l.append(v);
    } else {
      l.append(ToArray(v));
    }
  }
  return l;
}

// A field of a dict given from Python; InputError naming it when missing.
py::handle Field(py::handle d, const char* key, const std::string& what) {
  if (!py::isinstance<py::dict>(d) || !d.cast<py::dict>().contains(key)) {
    throw InputError(what + ": expected a dict with the field '" + key + "'");
  }
  return d.cast<py::dict>()[key];
}

}  // namespace

void BindBlocks(py::module_& m) {
  PortValues& pv = PortValues::Instance();
  pv.Add<GaitState>([](const GaitState& g) -> py::object {
    py::dict d;
    d["phase"] = PerLeg(g.phase);
    d["stance"] = PerLeg(g.stance);
    d["stance_progress"] = PerLeg(g.stance_progress);
    d["swing_progress"] = PerLeg(g.swing_progress);
    d["swing_duration"] = g.swing_duration;
    d["stance_duration"] = g.stance_duration;
    d["walking"] = g.walking;
    return d;
  });
  pv.Add<ImuSample>(
      [](const ImuSample& s) -> py::object {
        py::dict d;
        d["specific_force"] = ToArray(s.specific_force);
        d["angular_rate"] = ToArray(s.angular_rate);
        d["rotation"] = ToArray(s.rotation);
        return d;
      },
      [](py::handle h, ImuSample* s) {
        const std::string w = "an ImuSample";
        FromArray(Field(h, "specific_force", w), 3, s->specific_force.data(), w + " specific_force");
        FromArray(Field(h, "angular_rate", w), 3, s->angular_rate.data(), w + " angular_rate");
        FromMatrix(Field(h, "rotation", w), s->rotation, w + " rotation");
      });
  pv.Add<JointSample>(
      [](const JointSample& s) -> py::object {
        py::dict d;
        d["q"] = ToArray(s.q);
        d["qd"] = ToArray(s.qd);
        return d;
      },
      [](py::handle h, JointSample* s) {
        FromArray(Field(h, "q", "a JointSample"), 6, s->q.data(), "a JointSample q");
        FromArray(Field(h, "qd", "a JointSample"), 6, s->qd.data(), "a JointSample qd");
      });
  pv.Add<EstimatorHealth>([](const EstimatorHealth& e) -> py::object {
    py::dict d;
    d["valid"] = e.valid;
    d["bad_samples"] = e.bad_samples;
    d["singular"] = e.singular;
    return d;
  });
  pv.Add<FootTargets>([](const FootTargets& f) -> py::object {
    py::dict d;
    d["liftoff"] = PerLeg(f.liftoff);
    d["touchdown"] = PerLeg(f.touchdown);
    return d;
  });
  pv.Add<SwingReference>([](const SwingReference& s) -> py::object {
    py::dict d;
    d["p"] = PerLeg(s.p);
    d["v"] = PerLeg(s.v);
    d["a"] = PerLeg(s.a);
    return d;
  });
  pv.Add<BodyReference>([](const BodyReference& b) -> py::object {
    py::dict d;
    d["com"] = ToArray(b.com);
    d["com_vel"] = ToArray(b.com_vel);
    d["rotation"] = ToArray(b.rotation);
    d["omega"] = ToArray(b.omega);
    return d;
  });
  pv.Add<ContactPlan>([](const ContactPlan& c) -> py::object {
    py::dict d;
    d["forces"] = ToArray(c.forces);
    d["wrench"] = ToArray(c.wrench);
    d["wrench_desired"] = ToArray(c.wrench_desired);
    d["qp_failures"] = c.qp_failures;
    return d;
  });
  pv.Add<JointCommand>([](const JointCommand& c) -> py::object {
    py::dict d;
    d["tau"] = ToArray(c.tau);
    d["qp_failures"] = c.qp_failures;
    d["trunk_qp_failures"] = c.trunk_qp_failures;
    return d;
  });
  pv.Add<JointReference>([](const JointReference& r) -> py::object {
    py::dict d;
    d["q"] = ToArray(r.q);
    d["qd"] = ToArray(r.qd);
    return d;
  });
}

}  // namespace braver::python
