#include "python/port_values.h"

#include <cmath>
#include <string>

#include "systems/framework/input_error.h"

namespace braver::python {

PortValues& PortValues::Instance() {
  static PortValues values;
  return values;
}

py::object PortValues::ToPy(std::type_index type, const std::string& type_name, const void* value,
                            const std::string& what) const {
  auto it = table_.find(type);
  if (it == table_.end()) {
    throw InputError(what + " has type " + type_name +
                     ", which the Python module cannot read (not bound yet); read a port of a vector or "
                     "struct type instead");
  }
  return it->second.to(value);
}

void PortValues::FromPy(std::type_index type, const std::string& type_name, py::handle value, void* storage,
                        const std::string& what) const {
  auto it = table_.find(type);
  if (it == table_.end() || !it->second.from) {
    throw InputError(what + " has type " + type_name +
                     ", which cannot be set from Python (not bound yet); fix inputs of vector, double, bool "
                     "or RobotState type");
  }
  it->second.from(value, storage);
}

py::array_t<double> ToArray(const double* data, py::ssize_t n) {
  py::array_t<double> a(n);
  double* d = a.mutable_data();
  for (py::ssize_t i = 0; i < n; ++i) d[i] = data[i];
  return a;
}

py::array_t<double> ToArray(const Eigen::MatrixXd& m) {
  if (m.cols() == 1) return ToArray(m.data(), m.rows());
  py::array_t<double> a({m.rows(), m.cols()});
  auto r = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) r(i, j) = m(i, j);
  return a;
}

namespace {

py::array_t<double> AsDoubles(py::handle value, const std::string& what, const std::string& expected) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (a) return a;
  throw InputError(what + ": expected " + expected + ", got a Python " +
                   std::string(py::str(py::type::of(value).attr("__name__"))));
}

std::string Shape(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace

void FromArray(py::handle value, int n, double* out, const std::string& what) {
  const std::string expected = std::to_string(n) + " numbers";
  py::array_t<double> a = AsDoubles(value, what, expected);
  if (a.size() != n || a.ndim() > 1 || (a.ndim() == 0 && n != 1)) {
    throw InputError(what + ": expected " + expected + " (shape (" + std::to_string(n) + ",)), got shape " + Shape(a));
  }
  const double* d = a.data();
  for (int i = 0; i < n; ++i) out[i] = d[i];
}

void FromMatrix(py::handle value, Eigen::Ref<Eigen::MatrixXd> m, const std::string& what) {
  const std::string expected = "a " + std::to_string(m.rows()) + " x " + std::to_string(m.cols()) + " matrix";
  py::array_t<double> a = AsDoubles(value, what, expected);
  if (a.ndim() != 2 || a.shape(0) != m.rows() || a.shape(1) != m.cols()) {
    throw InputError(what + ": expected " + expected + ", got shape " + Shape(a));
  }
  auto r = a.unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) m(i, j) = r(i, j);
}

py::dict LogColumns(const LogSink& sink, const Context& c) {
  const long rows = sink.num_rows(c);
  py::dict d;
  for (size_t j = 0; j < sink.columns().size(); ++j) {
    py::array_t<double> a(rows);
    double* p = a.mutable_data();
    for (long r = 0; r < rows; ++r) p[r] = sink.value(c, r, static_cast<int>(j));
    d[py::str(sink.columns()[j])] = a;
  }
  return d;
}

// A Python value (bool, int, float, str, list/tuple/array, dict) as YAML, exactly: floats by
// their repr (which reads back bit for bit), NaN and infinities as .nan / .inf / -.inf.
YAML::Node ToYaml(py::handle v, const std::string& what) {
  if (py::isinstance<py::bool_>(v)) return YAML::Node(v.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(v)) return YAML::Node(std::string(py::str(v)));
  if (py::isinstance<py::float_>(v)) {
    const double x = v.cast<double>();
    if (std::isnan(x)) return YAML::Node(".nan");
    if (std::isinf(x)) return YAML::Node(x > 0 ? ".inf" : "-.inf");
    return YAML::Node(std::string(py::repr(v)));
  }
  if (py::isinstance<py::str>(v)) return YAML::Node(v.cast<std::string>());
  if (py::isinstance<py::dict>(v)) {
    YAML::Node n(YAML::NodeType::Map);
    for (auto [k, x] : v.cast<py::dict>()) n[std::string(py::str(k))] = ToYaml(x, what);
    return n;
  }
  if (py::isinstance<py::array>(v)) return ToYaml(v.attr("tolist")(), what);
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (py::handle x : v) n.push_back(ToYaml(x, what));
    return n;
  }
  if (py::hasattr(v, "__float__")) return ToYaml(py::float_(v.attr("__float__")()), what);  // numpy scalars
  throw InputError(what + ": a Python " + std::string(py::str(py::type::of(v).attr("__name__"))) +
                   " cannot be a block parameter; give a number, bool, string, list or dict");
}

}  // namespace braver::python
