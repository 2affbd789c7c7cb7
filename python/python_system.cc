#include "python/python_system.h"

#include <pybind11/numpy.h>

#include <optional>
#include <utility>

#include "python/port_values.h"
#include "systems/framework/input_error.h"

namespace braver::python {
namespace {

std::string Str(py::handle h) { return py::str(h); }

// Calls f(std::integral_constant<int, N>) for the N in 1..kMax equal to n.
template <class F, int... Ns>
bool ForSize(int n, F&& f, std::integer_sequence<int, Ns...>) {
  return ((n == Ns + 1 ? (f(std::integral_constant<int, Ns + 1>{}), true) : false) || ...);
}

}  // namespace

// ---- PythonContext ----

const Context& PythonContext::ctx() const {
  if (ctx_ == nullptr) {
    throw InputError(system_->Describe() + ": a context is valid only during the calc or update it was passed to; "
                     "do not keep it");
  }
  return *ctx_;
}

double PythonContext::time() const { return ctx().time(); }

int PythonContext::Index(py::handle key, int count, const std::function<int(const std::string&)>& find,
                         const char* what, const std::string& names) const {
  int i = -1;
  if (py::isinstance<py::int_>(key)) {
    i = key.cast<int>();
    if (i < 0 || i >= count) i = -1;
  } else if (py::isinstance<py::str>(key)) {
    i = find(key.cast<std::string>());
  }
  if (i < 0) {
    throw InputError(system_->Describe() + " has no " + what + " " + Str(py::repr(key)) + "; its " + what + "s are: " +
                     names);
  }
  return i;
}

py::object PythonContext::input(py::handle port) const {
  const Context& c = ctx();
  const int i = Index(port, system_->num_inputs(), [&](const std::string& n) { return system_->FindInput(n); },
                      "input", system_->InputNames());
  const int n = system_->input_size(i);
  const void* v = c.input_raw(i);
  if (n == 0) return py::float_(*static_cast<const double*>(v));
  return ToArray(static_cast<const double*>(v), n);
}

int PythonContext::FindStateIndex(py::handle name) const {
  return Index(name, system_->num_states(), [&](const std::string& n) { return system_->FindState(n); }, "state",
               system_->StateNames());
}

py::object PythonContext::state(py::handle name) const {
  const int i = FindStateIndex(name);
  const Eigen::VectorXd& x = ctx().state(braver::StateIndex<Eigen::VectorXd>{i});
  return ToArray(x.data(), x.size());
}

void PythonContext::set_state(py::handle name, py::handle value) {
  ctx();
  if (mutable_ctx_ == nullptr) {
    throw InputError(system_->Describe() + ": set_state is only allowed in update(ctx); an output's calc "
                     "must not change the state");
  }
  const int i = FindStateIndex(name);
  Eigen::VectorXd& x = mutable_ctx_->mutable_state(braver::StateIndex<Eigen::VectorXd>{i});
  FromArray(value, system_->state_size(i), x.data(),
            system_->Describe() + " state '" + system_->state_info(i).name + "'");
}

// ---- PythonSystem ----

PythonSystem::PythonSystem(py::object block) : System(block.attr("name").cast<std::string>()), block_(block) {
  kind_ = "Python:" + block.attr("kind_name").cast<std::string>();
  const double period = block.attr("period").cast<double>();
  DeclarePeriod(period);
  constexpr auto kSizes = std::make_integer_sequence<int, kMaxPortSize>{};
  auto size_of = [&](py::handle h, const std::string& what) {
    const int n = h.cast<int>();
    if (n < 0 || n > kMaxPortSize) {
      throw InputError(Describe() + " " + what + ": size " + std::to_string(n) + " is not supported; give 0 (a double) "
                       "or 1 to " + std::to_string(kMaxPortSize) + " (a Vector<N>)");
    }
    return n;
  };
  for (py::handle in : block.attr("_inputs")) {
    const auto t = in.cast<py::tuple>();
    const std::string name = t[0].cast<std::string>(), unit = t[2].cast<std::string>();
    const int n = size_of(t[1], "input '" + name + "'");
    input_sizes_.push_back(n);
    if (n == 0) {
      std::optional<double> def;
      if (!t[3].is_none()) def = t[3].cast<double>();
      DeclareInput<double>(name, unit, def);
    } else {
      ForSize(n, [&](auto c) { DeclareVectorInput<decltype(c)::value>(name, unit, t[3]); }, kSizes);
    }
  }
  for (py::handle out : block.attr("_outputs")) {
    const auto t = out.cast<py::tuple>();
    const std::string name = t[0].cast<std::string>(), unit = t[2].cast<std::string>();
    const int n = size_of(t[1], "output '" + name + "'");
    std::vector<int> feedthrough;
    for (py::handle f : t[4]) {
      const int i = FindInput(f.cast<std::string>());
      if (i < 0) {
        throw InputError(Describe() + " output '" + name + "': feedthrough names input '" + f.cast<std::string>() +
                         "', which is not declared (before the output); its inputs are: " + InputNames());
      }
      feedthrough.push_back(i);
    }
    const int index = num_outputs();
    output_sizes_.push_back(n);
    calcs_.push_back(t[3].cast<py::object>());
    if (n == 0) {
      DeclareOutput<double>(name, unit, [this, index](const Context& c, double* y) { CalcOutput(index, c, y); },
                            feedthrough);
    } else {
      ForSize(n, [&](auto c) { DeclareVectorOutput<decltype(c)::value>(index, name, unit, feedthrough); }, kSizes);
    }
  }
  for (py::handle s : block.attr("_states")) {
    const auto t = s.cast<py::tuple>();
    const std::string name = t[0].cast<std::string>();
    Eigen::VectorXd x(py::len(t[1]));
    FromArray(t[1], static_cast<int>(x.size()), x.data(), Describe() + " state '" + name + "'");
    state_sizes_.push_back(static_cast<int>(x.size()));
    DeclareState<Eigen::VectorXd>(name, x);
  }
  if (block.attr("_has_update").cast<bool>()) {
    update_ = block.attr("update");
    DeclareUpdate();
  }
}

PythonSystem::~PythonSystem() = default;

std::string PythonSystem::Describe() const { return "Python block '" + name() + "'"; }

int PythonSystem::FindState(const std::string& name) const {
  for (int i = 0; i < num_states(); ++i)
    if (state_info(i).name == name) return i;
  return -1;
}

std::string PythonSystem::StateNames() const {
  std::string s;
  for (int i = 0; i < num_states(); ++i) s += (i ? ", " : "") + state_info(i).name;
  return s.empty() ? "(none)" : s;
}

template <int N>
void PythonSystem::DeclareVectorInput(const std::string& name, const std::string& unit, py::handle default_value) {
  using Vec = Eigen::Matrix<double, N, 1>;
  std::optional<Vec> def;
  if (!default_value.is_none()) {
    Vec v;
    FromArray(default_value, N, v.data(), Describe() + " input '" + name + "' default");
    def = v;
  }
  DeclareInput<Vec>(name, unit, def);
}

template <int N>
void PythonSystem::DeclareVectorOutput(int index, const std::string& name, const std::string& unit,
                                       std::vector<int> feedthrough) {
  using Vec = Eigen::Matrix<double, N, 1>;
  DeclareOutput<Vec>(name, unit, [this, index](const Context& c, Vec* y) { CalcOutput(index, c, y->data()); },
                     std::move(feedthrough));
}

void PythonSystem::CalcOutput(int output, const Context& ctx, void* out) const {
  py::object view = py::cast(PythonContext(this, &ctx, nullptr));
  py::object r;
  try {
    r = calcs_[output](view);
  } catch (...) {
    view.cast<PythonContext&>().Invalidate();
    throw;
  }
  view.cast<PythonContext&>().Invalidate();
  const std::string what = Describe() + " output '" + output_info(output).name + "' (calc returned)";
  const int n = output_sizes_[output];
  FromArray(r, n == 0 ? 1 : n, static_cast<double*>(out), what);  // a double is one number
}

void PythonSystem::Update(Context& ctx) const {
  if (!update_) return;
  py::object view = py::cast(PythonContext(this, &ctx, &ctx));
  try {
    update_(view);
  } catch (...) {
    view.cast<PythonContext&>().Invalidate();
    throw;
  }
  view.cast<PythonContext&>().Invalidate();
}

}  // namespace braver::python
