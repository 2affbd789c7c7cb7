#include "systems/estimators/observer_registry.h"

#include <Eigen/Core>
#include <cctype>
#include <sstream>

#include "systems/common/gait_state.h"
#include "systems/common/model_view.h"
#include "systems/estimators/builtin_observers.h"
#include "systems/estimators/estimator_health.h"
#include "systems/framework/input_error.h"
#include "systems/sensors/imu_sample.h"

namespace braver {

std::string ObserverEntry::BlockType() const {
  if (!block_type.empty()) return block_type;
  std::string t = name;
  t[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(t[0])));
  return t + "Observer";
}

std::string ObserverChoice::SystemName() const {
  std::string s = log_name;
  for (char& c : s)
    if (c == '.') c = '_';
  return s;
}

const ObserverEntry& ObserverRegistry::Add(ObserverEntry entry) {
  if (!entry.build) throw InputError("observer '" + entry.name + "' has no builder");
  for (const auto& p : entry.params) p.Check(p.default_value, "observer '" + entry.name + "' (its default)");
  return Register(std::move(entry));
}

ObserverChoice ObserverRegistry::Parse(const std::string& spec) const {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= spec.size(); ++i) {
    if (i == spec.size() || spec[i] == ':') {
      parts.push_back(spec.substr(start, i - start));
      start = i + 1;
    }
  }
  const ObserverEntry* e = Find(parts[0]);
  if (!e) throw InputError("unknown observer '" + spec + "'; use " + Forms(", ") + " (e.g. gm:10)");
  if (parts.size() - 1 > e->params.size()) {
    throw InputError("observer '" + spec + "': " + e->name + " takes " + std::to_string(e->params.size()) +
                     " parameter(s), got " + std::to_string(parts.size() - 1) + "; its form: " + Forms(", "));
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < e->params.size(); ++i) {
    const ParamSpec& p = e->params[i];
    values.push_back(i + 1 < parts.size() ? p.Parse(parts[i + 1], "observer '" + spec + "'") : p.default_value);
  }
  return Choose(*e, std::move(values), spec);
}

ObserverChoice ObserverRegistry::Choose(const ObserverEntry& entry, std::vector<double> values, std::string spec) {
  ObserverChoice c;
  c.entry = &entry;
  c.values = std::move(values);
  c.spec = std::move(spec);
  c.log_name = entry.name;
  for (std::size_t i = 0; i < c.values.size(); ++i) {
    std::ostringstream s;
    s << c.values[i];
    c.log_name += (i == 0 ? "" : "_") + s.str();
  }
  return c;
}

namespace {

template <class T>
void Require(const System& d, const std::string& observer, const std::string& port, bool input) {
  try {
    if (input) {
      d.GetInput<T>(port);
    } else {
      d.GetOutput<T>(port);
    }
  } catch (const InputError& e) {
    throw InputError("observer '" + observer + "' breaks the observer port contract (observer_registry.h): " + e.what());
  }
}

}  // namespace

std::unique_ptr<Diagram> ObserverRegistry::Build(const ObserverChoice& c, const ObserverSetup& setup, const std::string& system_name) const {
  std::unique_ptr<Diagram> d = c.entry->build(setup, c.values, system_name.empty() ? c.SystemName() : system_name);
  if (!d) throw InputError("observer '" + c.spec + "': its builder returned no diagram");
  using V3 = Eigen::Vector3d;
  using V6 = Eigen::Matrix<double, 6, 1>;
  Require<ModelView>(*d, c.spec, "model", true);
  Require<V6>(*d, c.spec, "tau", true);
  Require<GaitState>(*d, c.spec, "gait", true);
  if (c.entry->reads_imu) Require<ImuSample>(*d, c.spec, "imu", true);
  if (!c.entry->reads_imu && d->FindInput("imu") >= 0) {
    throw InputError("observer '" + c.spec + "' has an imu input but its entry says reads_imu = false");
  }
  Require<V3>(*d, c.spec, "f_ext", false);
  Require<V3>(*d, c.spec, "tau_ext", false);
  Require<V6>(*d, c.spec, "wrench", false);
  Require<EstimatorHealth>(*d, c.spec, c.entry->health_port, false);
  if (d->FindOutput("forces") >= 0) Require<V6>(*d, c.spec, "forces", false);
  return d;
}

std::string ObserverRegistry::Forms(const std::string& separator) const {
  std::string s;
  for (const auto& e : entries()) {
    std::string f = e.name;
    for (const auto& p : e.params) f += "[:" + p.name + "]";
    s += (s.empty() ? "" : separator) + f;
  }
  return s;
}

std::string ObserverRegistry::Describe() const {
  std::string s;
  for (const auto& e : entries()) {
    s += "  " + e.name + (e.reads_imu ? " (reads the IMU)" : "") + ": " + e.summary + "\n";
    s += DescribeParams(e.params, "      ");
  }
  return s;
}

ObserverRegistry& Observers() { return ProcessRegistry<ObserverRegistry>(RegisterBuiltinObservers); }

}  // namespace braver
