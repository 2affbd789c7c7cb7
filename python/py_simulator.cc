#include "python/py_simulator.h"

#include <chrono>
#include <cmath>

#include "python/port_values.h"
#include "systems/framework/input_error.h"

namespace braver::python {
namespace {

std::string Paths(const Diagram& d) {
  std::string s;
  for (const auto& l : d.schedule().leaves) s += (s.empty() ? "" : ", ") + l.path;
  return s;
}

}  // namespace

PySimulator::PySimulator(const Diagram& diagram) : sim_(std::make_unique<Simulator>(diagram)) {}

py::dict PySimulator::AdvanceTo(double t) {
  if (!std::isfinite(t)) throw InputError("advance_to: the time must be finite (s), got " + std::to_string(t));
  const auto start = std::chrono::steady_clock::now();
  const SimResult r = sim_->AdvanceTo(t);
  wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  last_ = r;
  py::dict d;
  d["time"] = r.time;
  d["ticks"] = r.ticks;
  d["stopped"] = r.stopped;
  d["reason"] = r.reason;
  return d;
}

const System& PySimulator::Find(const std::string& path) const {
  const System* s = &diagram();
  size_t start = 0;
  while (!path.empty() && start <= path.size()) {
    const size_t slash = path.find('/', start);
    const std::string part = path.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    const System* child = s->is_diagram() ? static_cast<const Diagram*>(s)->FindChild(part) : nullptr;
    if (child == nullptr) {
      throw InputError("no system '" + path + "' in diagram '" + diagram().name() + "' (paths are 'block' or "
                       "'sub/block'); its blocks are: " + Paths(diagram()));
    }
    s = child;
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return *s;
}

py::object PySimulator::Output(const std::string& path, const std::string& port) const {
  const System& s = Find(path);
  const int i = s.FindOutput(port);
  const std::string what = "'" + (path.empty() ? s.name() : path) + "'";
  if (i < 0) {
    throw InputError("system " + what + " (" + s.kind() + ") has no output '" + port + "'; its outputs are: " +
                     s.OutputNames());
  }
  const OutputPortInfo& info = s.output_info(i);
  return PortValues::Instance().ToPy(info.type, info.type_name, sim_->context().OutputStorage(&s, i),
                                     "output '" + port + "' of " + what);
}

void PySimulator::FixInput(const std::string& path, const std::string& port, py::handle value) {
  const System& s = Find(path);
  if (s.is_diagram()) {
    throw InputError("fix_input: '" + path + "' is a diagram; fix an input of one of its blocks (" +
                     Paths(diagram()) + "), or set the top diagram's own inputs with set_input");
  }
  const int i = s.FindInput(port);
  if (i < 0) {
    throw InputError("system '" + path + "' (" + s.kind() + ") has no input '" + port + "'; its inputs are: " +
                     s.InputNames());
  }
  const int leaf = diagram().FindLeaf(path);
  const InputPortInfo& info = s.input_info(i);
  AbstractValue*& v = fixed_[{leaf, i}];
  if (v == nullptr) v = &sim_->context().FixInput(leaf, i);
  PortValues::Instance().FromPy(info.type, info.type_name, value, v->raw(), "input '" + port + "' of '" + path + "'");
}

void PySimulator::SetInput(const std::string& name, py::handle value) {
  const int i = diagram().FindInput(name);
  if (i < 0) {
    throw InputError("diagram '" + diagram().name() + "' has no input '" + name + "'; its inputs are: " +
                     (diagram().num_inputs() ? diagram().InputNames() : std::string("(none)")));
  }
  const InputPortInfo& info = diagram().input_info(i);
  AbstractValue*& v = fixed_[{-1, i}];
  if (v == nullptr) v = &sim_->context().FixExportedInput(i);
  PortValues::Instance().FromPy(info.type, info.type_name, value, v->raw(), "input '" + name + "' of the diagram");
}

const LogSink& PySimulator::Sink(const std::string& path) const {
  const auto* sink = dynamic_cast<const LogSink*>(&Find(path));
  if (sink == nullptr) throw InputError("'" + path + "' is not a LogSink; give the path of the diagram's log block");
  return *sink;
}

py::dict PySimulator::Log(const std::string& path) const {
  const LogSink& sink = Sink(path);
  return LogColumns(sink, sim_->context().Of(sink));
}

void PySimulator::WriteLog(const std::string& path, const std::string& csv) const {
  const LogSink& sink = Sink(path);
  sink.WriteCsv(sim_->context().Of(sink), csv);
}

}  // namespace braver::python
