#include "plants/disturbance_spec.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<std::string> Split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!text.empty() && text.back() == sep) parts.push_back("");
  return parts;
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// key=value pairs from parts[first...]; `fail` reports the bad part.
template <typename Fail>
std::map<std::string, double> ParseKeys(const std::vector<std::string>& parts, size_t first,
                                        const std::vector<std::string>& allowed, Fail fail) {
  std::map<std::string, double> keys;
  for (size_t i = first; i < parts.size(); ++i) {
    const std::string& p = parts[i];
    const size_t eq = p.find('=');
    if (eq == std::string::npos || eq == 0) {
      fail("'" + p + "' is not key=value");
    }
    const std::string key = Lower(p.substr(0, eq));
    const std::string value = p.substr(eq + 1);
    bool known = false;
    for (const std::string& a : allowed) known = known || a == key;
    if (!known) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail("unknown key '" + key + "' (allowed here: " + list + ")");
    }
    if (keys.count(key)) fail("key '" + key + "' is given twice");
    errno = 0;
    char* end = nullptr;
    const double x = std::strtod(value.c_str(), &end);
    if (value.empty() || end != value.c_str() + value.size() || errno == ERANGE ||
        !std::isfinite(x)) {
      fail("'" + p + "': '" + value + "' is not a finite number");
    }
    keys[key] = x;
  }
  return keys;
}

}  // namespace

const char* DisturbanceSpec::Grammar() {
  return "KIND:AXIS:SHAPE[:key=value...] with KIND force|torque, AXIS x|y|z (world; for a "
         "torque x=roll, y=pitch, z=yaw), SHAPE sine|step|pulse|square, keys amp (N or N m, "
         "required), period (s, sine and square only, required there), start (s, default 0), "
         "duration (s, default: to the end). Examples: force:y:sine:amp=10:period=2, "
         "torque:x:sine:amp=2.5:period=2, force:x:pulse:amp=60:start=5:duration=0.1";
}

const char* LoadGrammar() {
  return "cart[:mass=KG][:friction=MU][:rope=M] or box[:mass=KG][:start=S][:duration=S]; "
         "defaults cart mass 7 kg, friction 0.1, rope 0.5 m; box mass 2 kg, start 5 s, "
         "duration 10 s. Examples: cart, cart:mass=7, box:mass=2:start=5:duration=10";
}

DisturbanceSpec DisturbanceSpec::Parse(const std::string& text) {
  auto fail = [&](const std::string& why) {
    throw InputError("bad disturbance '" + text + "': " + why + ". Grammar: " + Grammar());
  };
  const std::vector<std::string> parts = Split(text, ':');
  if (parts.size() < 3) fail("it needs at least KIND:AXIS:SHAPE");
  DisturbanceSpec d;
  const std::string kind = Lower(parts[0]);
  if (kind == "force") {
    d.kind_ = Kind::kForce;
  } else if (kind == "torque") {
    d.kind_ = Kind::kTorque;
  } else {
    fail("kind '" + parts[0] + "' is not force or torque");
  }
  const std::string axis = Lower(parts[1]);
  if (axis == "x") {
    d.axis_ = 0;
  } else if (axis == "y") {
    d.axis_ = 1;
  } else if (axis == "z") {
    d.axis_ = 2;
  } else {
    fail("axis '" + parts[1] + "' is not x, y or z");
  }
  const std::string shape = Lower(parts[2]);
  bool periodic = false;
  if (shape == "sine") {
    d.shape_ = Shape::kSine;
    periodic = true;
  } else if (shape == "square") {
    d.shape_ = Shape::kSquare;
    periodic = true;
  } else if (shape == "step") {
    d.shape_ = Shape::kStep;
  } else if (shape == "pulse") {
    d.shape_ = Shape::kPulse;
  } else {
    fail("shape '" + parts[2] + "' is not sine, step, pulse or square");
  }
  std::vector<std::string> allowed{"amp", "start", "duration"};
  if (periodic) allowed.push_back("period");
  const std::map<std::string, double> keys = ParseKeys(parts, 3, allowed, fail);
  if (!keys.count("amp")) fail("amp=... is required");
  d.amplitude_ = keys.at("amp");
  if (periodic) {
    if (!keys.count("period")) fail("period=... (s) is required for " + shape);
    d.period_ = keys.at("period");
    if (!(d.period_ > 0.0)) fail("period must be > 0 s");
  }
  if (keys.count("start")) d.start_ = keys.at("start");
  if (d.start_ < 0.0) fail("start must be >= 0 s");
  if (keys.count("duration")) {
    d.duration_ = keys.at("duration");
    if (!(d.duration_ > 0.0)) fail("duration must be > 0 s");
  }
  return d;
}

std::vector<DisturbanceSpec> DisturbanceSpec::ParseAll(const std::vector<std::string>& texts) {
  std::vector<DisturbanceSpec> specs;
  for (const std::string& t : texts) specs.push_back(Parse(t));
  return specs;
}

double DisturbanceSpec::Value(double t) const {
  constexpr double kEdge = 1e-9;  // s: sample times meant to hit a window edge do
  const double tau = t - start_;
  if (tau < -kEdge || tau >= duration_ - kEdge) return 0.0;
  switch (shape_) {
    case Shape::kSine:
      return amplitude_ * std::sin(2.0 * kPi * tau / period_);
    case Shape::kSquare: {
      const double cycles = (tau + kEdge) / period_;
      return cycles - std::floor(cycles) < 0.5 ? amplitude_ : -amplitude_;
    }
    case Shape::kStep:
    case Shape::kPulse:
      return amplitude_;
  }
  return 0.0;
}

DisturbanceSpec::Vector6 DisturbanceSpec::Wrench(double t) const {
  Vector6 w = Vector6::Zero();
  w[(kind_ == Kind::kForce ? 0 : 3) + axis_] = Value(t);
  return w;
}

DisturbanceSpec::Vector6 DisturbanceSpec::Wrench(const std::vector<DisturbanceSpec>& specs,
                                                 double t) {
  Vector6 w = Vector6::Zero();
  for (const DisturbanceSpec& s : specs) w += s.Wrench(t);
  return w;
}

std::string DisturbanceSpec::ToString() const {
  static const char* kShapes[] = {"sine", "step", "pulse", "square"};
  std::ostringstream s;
  s.precision(17);
  s << (kind_ == Kind::kForce ? "force" : "torque") << ':' << "xyz"[axis_] << ':'
    << kShapes[static_cast<int>(shape_)] << ":amp=" << amplitude_;
  if (shape_ == Shape::kSine || shape_ == Shape::kSquare) s << ":period=" << period_;
  if (start_ != 0.0) s << ":start=" << start_;
  if (std::isfinite(duration_)) s << ":duration=" << duration_;
  return s.str();
}

void ApplyLoadSpec(const std::string& text, PlantConfig* config) {
  auto fail = [&](const std::string& why) {
    throw InputError("bad load '" + text + "': " + why + ". Grammar: " + LoadGrammar());
  };
  const std::vector<std::string> parts = Split(text, ':');
  if (parts.empty() || parts[0].empty()) fail("it is empty");
  const std::string kind = Lower(parts[0]);
  if (kind == "cart") {
    const auto keys = ParseKeys(parts, 1, {"mass", "friction", "rope"}, fail);
    CartConfig& cart = config->cart;
    cart.enabled = true;
    if (keys.count("mass")) cart.mass = keys.at("mass");
    if (keys.count("friction")) cart.friction = keys.at("friction");
    if (keys.count("rope")) cart.rope_rest_length = keys.at("rope");
    if (!(cart.mass > 0.0)) fail("mass must be > 0 kg");
    if (!(cart.friction >= 0.0)) fail("friction must be >= 0");
    if (!(cart.rope_rest_length > 0.0)) fail("rope must be > 0 m");
  } else if (kind == "box") {
    const auto keys = ParseKeys(parts, 1, {"mass", "start", "duration"}, fail);
    BoxConfig& box = config->box;
    box.enabled = true;
    if (keys.count("mass")) box.mass = keys.at("mass");
    if (keys.count("start")) box.start = keys.at("start");
    if (keys.count("duration")) box.duration = keys.at("duration");
    if (!(box.mass > 0.0)) fail("mass must be > 0 kg");
    if (!(box.start >= 0.0)) fail("start must be >= 0 s");
    if (!(box.duration > 0.0)) fail("duration must be > 0 s");
  } else {
    fail("'" + parts[0] + "' is not cart or box");
  }
}

}  // namespace braver
