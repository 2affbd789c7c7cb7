#pragma once
// PySimulator: braver.Simulator, a Simulator plus the Python-facing ways to reach its values:
// outputs of any block by path ("controller/torque_qp", "command"), inputs fixed to values set
// from Python (an open-loop run of one block), the diagram's own inputs, and log sinks as numpy
// columns. Values cross through PortValues (python/port_values.h).
#include <pybind11/pybind11.h>

#include <map>
#include <memory>
#include <string>
#include <utility>

#include "systems/framework/log_sink.h"
#include "systems/framework/simulator.h"

namespace braver::python {

namespace py = pybind11;

class PySimulator {
 public:
  explicit PySimulator(const Diagram& diagram);
  Simulator& sim() { return *sim_; }
  const Diagram& diagram() const { return sim_->diagram(); }

  void Initialize() { sim_->Initialize(); }
  // {"time", "ticks", "stopped", "reason"}
  py::dict AdvanceTo(double t);
  // The result of the last AdvanceTo, and the wall time spent in AdvanceTo so far (s).
  const SimResult& last_result() const { return last_; }
  double wall_time() const { return wall_s_; }
  double time() const { return sim_->time(); }
  // Output `port` of the block at `path` ("sub/block"; a nested diagram's exported outputs too;
  // "" is the diagram itself).
  py::object Output(const std::string& path, const std::string& port) const;
  // Feeds input `port` of leaf `path` from `value` from now on (again: a new value).
  void FixInput(const std::string& path, const std::string& port, py::handle value);
  // Sets the diagram's own input `name` (exported input) to `value`.
  void SetInput(const std::string& name, py::handle value);
  // The LogSink at `path`: {column name: numpy array over the rows}, "t" first (dict order).
  py::dict Log(const std::string& path) const;
  void WriteLog(const std::string& path, const std::string& csv) const;
  const LogSink& Sink(const std::string& path) const;
  // The system at `path` or an InputError listing the systems of the diagram.
  const System& Find(const std::string& path) const;

 private:
  std::unique_ptr<Simulator> sim_;
  SimResult last_;
  double wall_s_ = 0.0;
  std::map<std::pair<int, int>, AbstractValue*> fixed_;  // (leaf, input) or (-1, exported input)
};

}  // namespace braver::python
