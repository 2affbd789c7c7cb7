#include "systems/framework/system.h"

#include <sstream>

#include "systems/framework/type_name.h"

namespace braver {

System::System(std::string name) : name_(std::move(name)) {
  if (name_.empty()) throw InputError("a system needs a non-empty name");
  for (char c : name_) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) {
      throw InputError("system name '" + name_ +
                       "' may contain only letters, digits, '_' and '-' (no '.' or spaces)");
    }
  }
}

System::~System() = default;

std::string System::kind() const { return Demangle(typeid(*this).name()); }

void System::DeclarePeriod(double period_s) {
  if (!(period_s >= 0.0) || !std::isfinite(period_s)) {
    throw InputError("system '" + name_ + "': period must be a finite number >= 0 s, got " +
                     std::to_string(period_s));
  }
  period_ = period_s;
}

void System::CheckPortName(const std::string& name) const {
  if (name.empty() || name.find('.') != std::string::npos || name.find(' ') != std::string::npos) {
    throw InputError("system '" + name_ + "': port name '" + name +
                     "' must be non-empty and contain no '.' or spaces");
  }
  if (FindInput(name) >= 0 || FindOutput(name) >= 0) {
    throw InputError("system '" + name_ + "': port name '" + name + "' declared twice");
  }
}

void System::CheckInputIndex(int i) const {
  if (i < 0 || i >= num_inputs()) {
    throw std::logic_error("system '" + name_ + "': feedthrough names input #" +
                           std::to_string(i) + " which is not declared (yet)");
  }
}

int System::FindInput(const std::string& name) const {
  for (int i = 0; i < num_inputs(); ++i)
    if (inputs_[i].name == name) return i;
  return -1;
}

int System::FindOutput(const std::string& name) const {
  for (int i = 0; i < num_outputs(); ++i)
    if (outputs_[i].name == name) return i;
  return -1;
}

static std::string JoinNames(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "(none)" : s;
}

std::string System::InputNames() const {
  std::vector<std::string> n;
  for (const auto& p : inputs_) n.push_back(p.name);
  return JoinNames(n);
}

std::string System::OutputNames() const {
  std::vector<std::string> n;
  for (const auto& p : outputs_) n.push_back(p.name);
  return JoinNames(n);
}

int System::CheckedPort(const std::string& port, bool input, std::type_index type,
                        const std::string& type_name) const {
  const int i = input ? FindInput(port) : FindOutput(port);
  if (i < 0) {
    throw InputError("system '" + name_ + "' has no " + (input ? "input" : "output") + " named '" +
                     port + "'; its " + (input ? "inputs" : "outputs") + " are: " +
                     (input ? InputNames() : OutputNames()));
  }
  const PortInfo& info = input ? static_cast<const PortInfo&>(inputs_[i]) : outputs_[i];
  if (info.type != type) {
    throw InputError("port '" + name_ + "." + port + "' has type " + info.type_name + ", not " +
                     type_name);
  }
  return i;
}

std::vector<int> AllInputs(const System& s) {
  std::vector<int> v(s.num_inputs());
  for (int i = 0; i < s.num_inputs(); ++i) v[i] = i;
  return v;
}

}  // namespace braver
