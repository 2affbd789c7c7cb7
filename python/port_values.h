#pragma once
// PortValues: how the value of a port (or a state) of each C++ type crosses into Python and back.
// Port values are type-erased in the framework (PortInfo::type, a void* to the storage); each
// binding file registers the types of its layer:
//   double, bool            -> float, bool
//   Vector<N>, Matrix<R,C>  -> numpy float64 arrays of shape (N,) and (R, C) (copies)
//   plain structs           -> a dict of their fields (numpy arrays, floats, ints, bools), with
//                              the C++ field names; arrays of per-leg values become a list
// From Python (fixing inputs): the same forms; a vector takes any array-like of N numbers.
// A type nobody registered is an InputError naming it (e.g. ModelView, which holds a pointer).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <functional>
#include <string>
#include <typeindex>
#include <unordered_map>

#include "systems/framework/log_sink.h"
#include "systems/framework/port.h"

namespace braver::python {

namespace py = pybind11;

class PortValues {
 public:
  using ToPython = std::function<py::object(const void*)>;
  using FromPython = std::function<void(py::handle, void*)>;

  // The one table of the module, filled by the Bind* functions at import.
  static PortValues& Instance();

  template <class T>
  void Add(std::function<py::object(const T&)> to, std::function<void(py::handle, T*)> from = nullptr) {
    Entry e;
    e.to = [to](const void* p) { return to(*static_cast<const T*>(p)); };
    if (from) e.from = [from](py::handle h, void* p) { from(h, static_cast<T*>(p)); };
    table_[typeid(T)] = std::move(e);
  }
  // `what` names the port in errors ("block 'lpf' output 'y'").
  py::object ToPy(std::type_index type, const std::string& type_name, const void* value, const std::string& what) const;
  void FromPy(std::type_index type, const std::string& type_name, py::handle value, void* storage,
              const std::string& what) const;

 private:
  struct Entry {
    ToPython to;
    FromPython from;
  };
  std::unordered_map<std::type_index, Entry> table_;
};

// numpy copies of Eigen values (float64, C order).
py::array_t<double> ToArray(const double* data, py::ssize_t n);
py::array_t<double> ToArray(const Eigen::MatrixXd& m);
template <class Derived>
py::array_t<double> ToArray(const Eigen::MatrixBase<Derived>& m) {
  return ToArray(Eigen::MatrixXd(m));
}
// A 1-D array-like of exactly `n` finite-or-not numbers into `out`; InputError naming `what`
// with the shape it got otherwise.
void FromArray(py::handle value, int n, double* out, const std::string& what);
// A 2-D array-like of shape (rows, cols) into the column-major `m`.
void FromMatrix(py::handle value, Eigen::Ref<Eigen::MatrixXd> m, const std::string& what);

// The rows of a LogSink as {column name: float64 array}, "t" first (dict order).
py::dict LogColumns(const LogSink& sink, const Context& ctx);

// A Python value (bool, int, float, str, list/tuple/array, dict) as YAML, exactly: floats by
// their repr (which reads back bit for bit), NaN and infinities as .nan / .inf / -.inf, for block
// parameters and configuration overrides. InputError naming `what` for anything else.
YAML::Node ToYaml(py::handle value, const std::string& what);

}  // namespace braver::python
