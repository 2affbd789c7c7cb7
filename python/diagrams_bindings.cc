// Bindings of diagrams/: the paper's closed loop (walk_loop, run_walk).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "diagrams/controller_config_file.h"
#include "diagrams/fault_summary.h"
#include "diagrams/walk_run.h"
#include "plants/disturbance_spec.h"
#include "python/bindings.h"
#include "python/port_values.h"
#include "python/py_simulator.h"
#include "systems/estimators/observer_registry.h"
#include "systems/framework/input_error.h"

namespace braver::python {
namespace {

// The keyword arguments of walk_loop / run_walk, the flags of `braver run walk`.
const char* kWalkArgs = R"(Keyword arguments (the flags of `braver run walk`, same defaults):
    speed=0.05            commanded forward speed, m/s (world x)
    lateral_speed=0.0     commanded lateral speed, m/s
    duration=30.0         simulated time, s (the log holds this long a run)
    disturbances=[]       'KIND:AXIS:SHAPE[:key=value...]' strings, e.g. 'force:y:sine:amp=10:period=2',
                          'torque:x:sine:amp=2.5:period=2', 'force:x:pulse:amp=60:start=5:duration=0.1'
                          (world axes, at the torso CoM; N or N m, s)
    loads=[]              props: 'cart[:mass=7]', 'box[:mass=2][:start=5][:duration=10]'
    observers=['proposed']  observers run side by side and logged: observer specs of the observer
                          registry, 'proposed', 'lowlag', 'gm:<cut-off Hz>' (braver.observers() lists them)
    estimator='proposed'  the one feeding W_ext to the trunk planner: an observer spec, e.g. 'gm:10'
    gm_cutoff=10.0        with estimator='gm': its cut-off, Hz (the same as estimator='gm:HZ')
    maf=True              the moving-average filter (eq. 18) of the proposed estimator
    compensation=False    feed the estimate to the trunk planner (eq. 21) and the foot placement
    state='truth'         what the controller reads: 'truth' | 'estimated' (IMU + leg odometry)
    observer_state='estimated'  where the observers' model is evaluated: 'estimated' | 'controller'
    gyro_noise=0.0        white gyro noise, rad/s, all axes (the paper's eq. 32 test: 1)
    config=None           controller configuration over diagrams/config/controller.yaml: a dict of
                          its keys (e.g. {'foot_placement': {'k_ext': 0}}) or a YAML file path
    seed=1                seed of every random source (sensor noise)
    urdf=''               robot model (default plants/models/braver.urdf)
    qp_solver='dense'     torque QP backend: 'dense' | 'ipopt'
    engine='simbody'      physics engine of the plant: 'simbody' (Hunt-Crossley contact) | 'mujoco'
                          (MuJoCo's soft contact); the summary records it as 'engine'
    extend=None           extend(builder): called with the loop's DiagramBuilder before it is built,
                          to add your own blocks beside the paper's (a braver.LeafSystem observer,
                          a LogSink of your own), e.g. b.add_system(obs); b.connect("proposed.wrench", "obs.u")
                          (the builder is valid during the call only)
An unknown keyword or a bad value raises braver.InputError naming it.)";

class Kwargs {
 public:
  explicit Kwargs(const py::kwargs& kw, std::set<std::string> extra = {}) : kw_(kw), extra_(std::move(extra)) {}
  bool Has(const char* key) {
    used_.insert(key);
    return kw_.contains(key) && !kw_[key].is_none();
  }
  template <class T>
  T Get(const char* key, T fallback, const char* expected) {
    if (!Has(key)) return fallback;
    try {
      return kw_[key].cast<T>();
    } catch (const py::cast_error&) {
      throw InputError(std::string("walk option '") + key + "' must be " + expected + ", got " +
                       std::string(py::repr(kw_[key])));
    }
  }
  std::string Choice(const char* key, const std::string& fallback, std::initializer_list<const char*> allowed) {
    const std::string v = Get<std::string>(key, fallback, "a string");
    std::string list;
    for (const char* a : allowed) {
      if (v == a) return v;
      list += (list.empty() ? "" : " | ") + std::string(a);
    }
    throw InputError(std::string("walk option '") + key + "' is '" + v + "'; valid: " + list);
  }
  std::vector<std::string> List(const char* key, std::vector<std::string> fallback) {
    if (!Has(key)) return fallback;
    py::handle v = kw_[key];
    if (py::isinstance<py::str>(v)) return {v.cast<std::string>()};
    return Get<std::vector<std::string>>(key, fallback, "a list of strings");
  }
  py::handle Raw(const char* key) { return kw_[key]; }
  void CheckAllUsed() const {
    for (auto [k, v] : kw_) {
      const std::string key = py::str(k);
      if (!used_.count(key) && !extra_.count(key)) {
        throw InputError("unknown walk option '" + key + "'; valid options: speed, lateral_speed, duration, "
                         "disturbances, loads, observers, estimator, gm_cutoff, maf, compensation, state, "
                         "observer_state, gyro_noise, config, seed, urdf, qp_solver, engine, extend");
      }
    }
  }

 private:
  const py::kwargs& kw_;
  std::set<std::string> extra_, used_;
};

WalkOptions ToWalkOptions(const py::kwargs& kw, std::set<std::string> extra = {}) {
  Kwargs k(kw, std::move(extra));
  WalkOptions o;
  o.speed = k.Get<double>("speed", o.speed, "a number (m/s)");
  o.lateral_speed = k.Get<double>("lateral_speed", o.lateral_speed, "a number (m/s)");
  o.duration_s = k.Get<double>("duration", o.duration_s, "a number (s)");
  if (!(o.duration_s > 0.0 && o.duration_s <= 3600.0)) {
    throw InputError("walk option 'duration' must be in (0, 3600] s, got " + std::to_string(o.duration_s));
  }
  o.disturbances = DisturbanceSpec::ParseAll(k.List("disturbances", {}));
  for (const auto& l : k.List("loads", {})) ApplyLoadSpec(l, &o.plant);
  o.observers = k.List("observers", o.observers);
  for (const auto& obs : o.observers) Observers().Parse(obs);  // InputError on a bad name
  o.estimator = k.Get<std::string>("estimator", o.estimator, "an observer spec (a string, e.g. 'gm:10')");
  const double gm_cutoff = k.Get<double>("gm_cutoff", 10.0, "a number (Hz)");
  if (!(gm_cutoff > 0.0) || !std::isfinite(gm_cutoff)) throw InputError("walk option 'gm_cutoff' must be > 0 Hz");
  o.estimator = EstimatorSpec(o.estimator, gm_cutoff);  // estimator='gm', gm_cutoff=HZ: gm:HZ
  Observers().Parse(o.estimator);
  o.moving_average = k.Get<bool>("maf", o.moving_average, "True or False");
  o.compensation = k.Get<bool>("compensation", o.compensation, "True or False");
  o.estimated_state = k.Choice("state", "truth", {"truth", "estimated"}) == "estimated";
  o.observers_on_controller_state = k.Choice("observer_state", "estimated", {"estimated", "controller"}) == "controller";
  const double gyro = k.Get<double>("gyro_noise", o.imu.gyro_noise_stddev[0], "a number (rad/s)");
  if (!(gyro >= 0.0) || !std::isfinite(gyro)) throw InputError("walk option 'gyro_noise' must be >= 0 rad/s");
  o.imu.gyro_noise_stddev.setConstant(gyro);
  o.imu.seed = k.Get<unsigned long>("seed", 1, "a non-negative integer");
  o.plant.urdf_path = k.Get<std::string>("urdf", "", "a file path");
  o.qp_solver = k.Choice("qp_solver", o.qp_solver, {"dense", "ipopt"});
  o.plant.engine = ParsePlantEngine(k.Choice("engine", PlantEngineName(o.plant.engine), {"simbody", "mujoco"}));
  if (k.Has("config")) {
    py::handle c = k.Raw("config");
    if (py::isinstance<py::str>(c)) {
      LoadControllerConfig(c.cast<std::string>(), &o.controller);
    } else if (py::isinstance<py::dict>(c)) {
      YAML::Emitter e;
      e << ToYaml(c, "walk option 'config'");
      LoadControllerConfigText(e.c_str(), "config={...}", &o.controller);
    } else {
      throw InputError("walk option 'config' must be a dict of controller.yaml keys or a YAML file path");
    }
  }
  if (k.Has("extend")) {
    py::object f = py::reinterpret_borrow<py::object>(k.Raw("extend"));
    if (!PyCallable_Check(f.ptr())) throw InputError("walk option 'extend' must be a function extend(builder)");
    o.extend = [f](DiagramBuilder& b) { f(py::cast(&b, py::return_value_policy::reference)); };
  }
  k.CheckAllUsed();
  return o;
}

py::object SummaryDict(const std::string& json) { return py::module_::import("json").attr("loads")(json); }

// A walking loop built from Python: the diagram, its simulator (with the fall detector) and what
// the summary needs.
struct PyWalkLoop {
  WalkLoop loop;
  std::unique_ptr<PySimulator> sim;
  WalkOptions options;  // what it was built from (the summary's speed, engine, terrain, actuators)
};

void WriteRun(const std::string& out, const LogSink& log, const Context& ctx, const std::string& summary_json) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw InputError("cannot create the output folder '" + out + "': " + ec.message());
  log.WriteCsv(ctx, out + "/log.csv");
  std::ofstream f(out + "/summary.json");
  if (!(f << summary_json)) throw InputError("cannot write '" + out + "/summary.json'");
}

}  // namespace

void BindDiagrams(py::module_& m) {
  py::class_<PyWalkLoop>(m, "WalkLoop",
                         "The paper's closed loop (Fig. 2) built by braver.walk_loop: unpack it as `diagram, sim`.")
      .def_property_readonly("diagram", [](PyWalkLoop& w) -> const Diagram& { return *w.loop.diagram; },
                             py::return_value_policy::reference_internal, "the loop's diagram (named 'walk')")
      .def_property_readonly("simulator", [](PyWalkLoop& w) -> PySimulator& { return *w.sim; },
                             py::return_value_policy::reference_internal,
                             "its simulator; a stop condition 'fell' ends a run when the torso is below 0.20 m or tilted over 0.8 rad")
      .def_property_readonly("observer_names", [](const PyWalkLoop& w) { return w.loop.observer_names; },
                             "log names of the observers: proposed, gm10, ...")
      .def("summary", [](PyWalkLoop& w) {
             WalkSummary s = SummarizeWalkRun(w.loop, w.sim->sim(), w.sim->last_result(), w.options.speed, w.sim->wall_time());
             s.engine = PlantEngineName(w.options.plant.engine);
             return SummaryDict(WalkRunSummaryJson(w.options, w.loop, w.sim->sim().context().Of(*w.loop.log), s));
           }, "the run so far summarized as summary.json (fell, mean_speed_x, max_abs_roll, ...)")
      .def("__iter__", [](py::object self) {
        return py::iter(py::make_tuple(self.attr("diagram"), self.attr("simulator")));
      }, "(diagram, simulator), for `diagram, sim = braver.walk_loop(...)`");

  const std::string loop_doc = std::string(R"(walk_loop(**options) -> WalkLoop (unpack: diagram, sim = braver.walk_loop(...))

The closed loop of the paper's Fig. 2 with the IMU, joint encoders, base state estimator and
the disturbance observers, as `braver run walk` wires it, ready to step:

    diagram, sim = braver.walk_loop(speed=0.1, disturbances=["force:y:sine:amp=10:period=2"])
    sim.advance_to(4.0)
    sim.output("plant", "state")            # {'q': (13,), 'v': (12,)}
    sim.log("log")["f_ext_proposed_y"]

)") + kWalkArgs;
  m.def("observers", [] {
    py::list out;
    for (const auto& e : Observers().entries()) {
      py::list params;
      for (const auto& p : e.params) {
        py::dict d;
        d["name"] = p.name, d["unit"] = p.unit, d["default"] = p.default_value, d["min"] = p.min, d["max"] = p.max, d["doc"] = p.doc;
        params.append(d);
      }
      py::dict d;
      d["name"] = e.name, d["summary"] = e.summary, d["reads_imu"] = e.reads_imu, d["params"] = params;
      out.append(d);
    }
    return out;
  }, "The observers a walk can run (the observer registry): a list of dicts with name, summary, reads_imu and params "
     "(name, unit, default, min, max, doc); an observer spec is 'name[:param...]', e.g. 'gm:10'.");
  m.def("walk_loop", [](py::kwargs kw) {
    auto w = std::make_unique<PyWalkLoop>();
    w->options = ToWalkOptions(kw);
    w->loop = BuildWalkLoop(w->options);
    w->sim = std::make_unique<PySimulator>(*w->loop.diagram);
    AddFallDetector(w->sim->sim(), *w->loop.plant);
    return w;
  }, loop_doc.c_str());

  const std::string run_doc = std::string(R"(run_walk(out=None, **options) -> (summary, log)

Runs the closed loop for `duration` seconds (or until it falls) exactly as `braver run walk`
with the same flags: `summary` is the dict of summary.json (fell, fall_time_s, reason,
duration_s, mean_speed_x, lateral_drift_m, drift_x_m, yaw_drift_rad, max_abs_roll,
max_abs_pitch, height_min, height_max, height_initial, qp_failures, wall_time_s,
realtime_factor, engine, and the robustness fields torques_finite, max_torque_ratio,
max_applied_torque_ratio, base_est_bad_samples, attitude_bad_samples, observer_bad_samples,
base_est_vel_rms, height_above_ground_min; not the push_recovery_s and push_peak_dv the CLI
adds for pushes), `log` the columns of log.csv as {name: float64 array} (names without the
units: 't', 'base_x', ..., 'f_ext_proposed_y'). Nothing is written unless out='DIR' (then
DIR/log.csv and DIR/summary.json, byte for byte as the command-line program writes them).

)") + kWalkArgs;
  m.def("run_walk", [](py::kwargs kw) {
    const WalkOptions o = ToWalkOptions(kw, {"out"});
    std::string out;
    if (kw.contains("out") && !kw["out"].is_none()) out = kw["out"].cast<std::string>();
    WalkResult r = RunWalk(o);
    const std::string json = WalkRunSummaryJson(o, r.loop, r.log_context(), r.summary);
    if (!out.empty()) WriteRun(out, *r.loop.log, r.log_context(), json);
    return py::make_tuple(SummaryDict(json), LogColumns(*r.loop.log, r.log_context()));
  }, run_doc.c_str());

}

}  // namespace braver::python
