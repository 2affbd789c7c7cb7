// Bindings of systems/framework: diagrams, builders, simulators, graphs, specs, the Python block.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>

#include "python/bindings.h"
#include "python/port_values.h"
#include "python/py_simulator.h"
#include "python/python_system.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/diagram_spec.h"
#include "systems/framework/graphviz.h"
#include "systems/framework/input_error.h"

namespace braver::python {
namespace {

py::list PortList(const System& s, bool inputs) {
  py::list l;
  const int n = inputs ? s.num_inputs() : s.num_outputs();
  for (int i = 0; i < n; ++i) {
    const PortInfo& p = inputs ? static_cast<const PortInfo&>(s.input_info(i)) : s.output_info(i);
    py::dict d;
    d["name"] = p.name;
    d["type"] = p.type_name;
    d["unit"] = p.unit;
    l.append(d);
  }
  return l;
}

template <int... Ns>
void AddVectors(PortValues& pv, std::integer_sequence<int, Ns...>) {
  (pv.Add<Eigen::Matrix<double, Ns + 1, 1>>(
       [](const Eigen::Matrix<double, Ns + 1, 1>& v) -> py::object { return ToArray(v.data(), Ns + 1); },
       [](py::handle h, Eigen::Matrix<double, Ns + 1, 1>* v) { FromArray(h, Ns + 1, v->data(), "a Vector<" + std::to_string(Ns + 1) + ">"); }),
   ...);
}

void AddFrameworkValues(PortValues& pv) {
  pv.Add<double>([](const double& x) -> py::object { return py::float_(x); },
                 [](py::handle h, double* x) { FromArray(h, 1, x, "a double"); });
  pv.Add<bool>([](const bool& x) -> py::object { return py::bool_(x); },
               [](py::handle h, bool* x) { *x = PyObject_IsTrue(h.ptr()) == 1; });
  AddVectors(pv, std::make_integer_sequence<int, PythonSystem::kMaxPortSize>{});
  pv.Add<Eigen::Matrix3d>([](const Eigen::Matrix3d& m) -> py::object { return ToArray(m); },
                          [](py::handle h, Eigen::Matrix3d* m) { FromMatrix(h, *m, "a Matrix<3,3>"); });
}

const char* kBuilderDoc = R"(Wires blocks into a diagram, like C++'s DiagramBuilder.

    b = braver.DiagramBuilder("filter_demo")
    b.add("LowPassFilter", "lowpass", size=1, cutoff_hz=5.0, period=0.002)
    b.add("MovingAverage", "moving_average", size=1, window=25, period=0.002)
    b.connect("lowpass.y", "moving_average.u")
    b.export_input("lowpass.u", "u")
    diagram = b.build()

Blocks are the types of braver.blocks() (the same factories and parameters as a YAML spec), a
braver.LeafSystem written in Python (add_system) or another builder's diagram (add_diagram). build()
checks everything at once and raises braver.InputError listing every problem with the systems
and ports it concerns (unconnected input, duplicate name, input connected twice, type mismatch,
algebraic loop, period not a multiple of the base step).)";

const char* kSimulatorDoc = R"(Steps a diagram at its base step (default 0.5 ms); each block at its period.

    sim = braver.Simulator(diagram)
    sim.initialize()                     # t = 0 (advance_to does it if needed)
    sim.advance_to(2.0)                  # {'time', 'ticks', 'stopped', 'reason'}
    sim.output("controller/torque_qp", "command")   # any output of any block, as numpy
    sim.fix_input("lowpass", "u", [1.0]) # feed an input from Python (open loop)
    sim.set_input("u", [1.0])            # the diagram's own (exported) input
    sim.log("log")                       # a LogSink's columns as numpy arrays

Vectors are float64 numpy arrays (copies), structs are dicts of their fields.)";

// braver.Context: what a Python block sees during calc and update.
void BindContext(py::module_& m) {
  py::class_<PythonContext>(m, "Context",
                            "What a Python block's calc or update sees: time, inputs and state (valid during the call only).")
      .def_property_readonly("time", &PythonContext::time, "simulation time, s")
      .def("input", &PythonContext::input, py::arg("port"),
           "the value of an input (name or index): a float64 array of the port's size, a float for a size-0 port")
      .def("state", &PythonContext::state, py::arg("name"), "a state (name or index) as a float64 array (a copy)")
      .def("set_state", &PythonContext::set_state, py::arg("name"), py::arg("value"),
           "in update only: the state for the next sample (same size as declared)");
}

// braver.Diagram: a built diagram, its blocks and graph.
void BindDiagram(py::module_& m) {
  py::class_<Diagram, std::unique_ptr<Diagram>>(m, "Diagram",
                                                "A built diagram: blocks, connections, one evaluation order. Run it with braver.Simulator.")
      .def_property_readonly("name", &Diagram::name, "the diagram's name")
      .def_property_readonly("base_step", &Diagram::base_step, "the simulator's base step, s")
      .def("to_dot", [](const Diagram& d) { return ToDot(d); }, "Graphviz DOT text: one node per block with its typed ports, a cluster per nested diagram")
      .def("render", [](const Diagram& d, const std::string& path) { WriteGraph(d, path); }, py::arg("path"),
           "writes the graph to path; the format from the extension: .svg, .png or .dot (libgvc)")
      .def("_repr_svg_", [](const Diagram& d) { return RenderDotToString(ToDot(d), "svg"); }, "SVG for notebooks")
      .def("leaves", [](const Diagram& d) {
             std::vector<std::string> p;
             for (const auto& l : d.schedule().leaves) p.push_back(l.path);
             return p;
           }, "paths of the leaf blocks ('block' or 'sub/block') in the diagram's fixed order")
      .def("systems", [](const Diagram& d) {
             py::list l;
             for (const auto& leaf : d.schedule().leaves) {
               py::dict e;
               e["path"] = leaf.path;
               e["kind"] = leaf.system->kind();
               e["period"] = leaf.system->period();
               e["inputs"] = PortList(*leaf.system, true);
               e["outputs"] = PortList(*leaf.system, false);
               l.append(e);
             }
             return l;
           }, "each leaf block: {'path', 'kind', 'period' (s), 'inputs', 'outputs' ([{'name', 'type', 'unit'}])}")
      .def_property_readonly("inputs", [](const Diagram& d) { return PortList(d, true); }, "the diagram's own (exported) inputs")
      .def_property_readonly("outputs", [](const Diagram& d) { return PortList(d, false); }, "the diagram's own (exported) outputs")
      .def("__repr__", [](const Diagram& d) {
        return "<braver.Diagram '" + d.name() + "': " + std::to_string(d.schedule().leaves.size()) + " blocks>";
      }, "name and number of leaf blocks");
}

// braver.DiagramBuilder: blocks of the registry, Python blocks and nested diagrams, wired by name.
void BindBuilder(py::module_& m, const BlockRegistry& registry) {
  py::class_<DiagramBuilder>(m, "DiagramBuilder", kBuilderDoc)
      .def(py::init<std::string>(), py::arg("name") = "diagram")
      .def("add", [&registry](DiagramBuilder& b, const std::string& kind, const std::string& name, py::kwargs params) {
             const std::string where = "block '" + name + "' (" + kind + ")";
             YAML::Node node(YAML::NodeType::Map);
             for (auto [k, v] : params) node[std::string(py::str(k))] = ToYaml(v, where + " parameter '" + std::string(py::str(k)) + "'");
             b.Add(registry.Make(kind, name, Params(node, where)));
             return name;
           }, py::arg("kind"), py::arg("name"),
           "adds a block of type `kind` (see braver.blocks()) named `name`; keyword arguments are its parameters, "
           "as in a YAML spec (e.g. size=1, cutoff_hz=5.0, period=0.002). Returns the name.")
      .def("add_system", [](DiagramBuilder& b, py::object block) {
             b.Add(std::make_unique<PythonSystem>(block));
             return block.attr("name");
           }, py::arg("block"), "adds a braver.LeafSystem written in Python. Returns its name.")
      .def("add_diagram", [](DiagramBuilder& b, DiagramBuilder& inner) {
             std::unique_ptr<Diagram> d = inner.Build();
             const std::string name = d->name();
             b.Add(std::move(d));
             return name;
           }, py::arg("inner"),
           "builds the DiagramBuilder `inner` and nests the diagram here under its name (connect its exported "
           "ports as 'name.port'). Returns the name.")
      .def("connect", [](DiagramBuilder& b, const std::string& from, const std::string& to) { b.Connect(from, to); },
           py::arg("output"), py::arg("input"), "connects 'system.output' to 'system.input' (checked at build())")
      .def("export_input", [](DiagramBuilder& b, const std::string& inner, const std::string& name) { b.ExportInput(inner, name); },
           py::arg("inner"), py::arg("name"), "makes the inner input 'system.port' the diagram's input `name` (one name can feed several)")
      .def("export_output", [](DiagramBuilder& b, const std::string& inner, const std::string& name) { b.ExportOutput(inner, name); },
           py::arg("inner"), py::arg("name"), "makes the inner output 'system.port' the diagram's output `name`")
      .def("set_base_step", &DiagramBuilder::SetBaseStep, py::arg("seconds"), "the simulator's base step (default 0.0005 s)")
      .def("build", &DiagramBuilder::Build, "validates and returns the Diagram; raises braver.InputError listing every problem");
}

// braver.Simulator: steps a diagram; outputs, inputs and logs as numpy.
void BindSimulator(py::module_& m) {
  py::class_<PySimulator>(m, "Simulator", kSimulatorDoc)
      .def(py::init<const Diagram&>(), py::arg("diagram"), py::keep_alive<1, 2>())
      .def("initialize", &PySimulator::Initialize, "time 0, every block's initial state, outputs at t = 0")
      .def("advance_to", &PySimulator::AdvanceTo, py::arg("t"),
           "steps to time t (s) or until a stop condition fires; returns {'time', 'ticks', 'stopped', 'reason'}")
      .def_property_readonly("time", &PySimulator::time, "the time reached, s")
      .def("output", &PySimulator::Output, py::arg("path"), py::arg("port"),
           "the current value of output `port` of the block at `path` ('block', 'sub/block'; a nested diagram's "
           "exported outputs; '' for the diagram's own): numpy arrays, floats, or a dict for a struct")
      .def("fix_input", &PySimulator::FixInput, py::arg("path"), py::arg("port"), py::arg("value"),
           "feeds input `port` of the leaf block at `path` from `value` from now on, instead of its connection or default")
      .def("set_input", &PySimulator::SetInput, py::arg("name"), py::arg("value"),
           "sets the diagram's own input `name` (an exported input); needed before running when it has no default")
      .def("log", &PySimulator::Log, py::arg("path") = "log",
           "the LogSink at `path` as {column: numpy array}, 't' (s) first; column names as in log.csv")
      .def("write_log", &PySimulator::WriteLog, py::arg("path"), py::arg("csv"),
           "writes the LogSink at `path` as CSV (the same bytes as the command-line program's log.csv)")
      .def_property_readonly("diagram", &PySimulator::diagram, py::return_value_policy::reference_internal,
                             "the diagram it steps");
}

// braver.blocks, load_spec and load_spec_text: the block registry and YAML specs.
void BindSpecs(py::module_& m, const BlockRegistry& registry) {
  m.def("blocks", [&registry]() {
          py::dict d;
          for (const auto& [type, entry] : registry.entries()) d[py::str(type)] = entry.first;
          return d;
        }, "the block types braver.DiagramBuilder.add and YAML specs can name: {type: one-line summary}");
  m.def("load_spec", [&registry](const std::string& path) { return BuildDiagramFromSpecFile(path, registry); },
        py::arg("path"), "builds the diagram of a YAML spec file (diagrams/specs/*.yaml); errors name the file and line");
  m.def("load_spec_text", [&registry](const std::string& text, const std::string& source) {
          return BuildDiagramFromSpecText(text, source, registry);
        }, py::arg("text"), py::arg("source") = "<text>", "builds the diagram of YAML spec text");
}

}  // namespace

void BindFramework(py::module_& m, const BlockRegistry& registry) {
  auto& input_error = py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  input_error.attr("__doc__") = "Bad input (a parameter, a port name, a spec, a value): the C++ library's InputError, whose "
                                "message names what is wrong and how to fix it. A ValueError.";
  AddFrameworkValues(PortValues::Instance());

  BindContext(m);
  BindDiagram(m);
  BindBuilder(m, registry);
  BindSimulator(m);
  BindSpecs(m, registry);
}

}  // namespace braver::python
