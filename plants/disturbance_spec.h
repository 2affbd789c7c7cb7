#pragma once
// DisturbanceSpec: one external disturbance on the torso, written on the command line as
//
//   KIND:AXIS:SHAPE[:key=value...]
//     KIND   force | torque
//     AXIS   x | y | z   (world axes; for a torque x = roll, y = pitch, z = yaw)
//     SHAPE  sine | step | pulse | square
//     keys   amp      amplitude, N (force) or N m (torque); required
//            period   s; required for sine and square, not allowed for step and pulse
//            start    s, default 0
//            duration s, default: to the end of the run
//   e.g. force:y:sine:amp=10:period=2   torque:x:sine:amp=2.5:period=2
//        force:x:pulse:amp=60:start=5:duration=0.1
//
// Value at time t (s). The window is half-open, W = [start, start + duration); outside W the
// value is 0 (edges are compared with a 1 ns tolerance, so that the samples k dt of a 2 ms
// controller meant to land on them do: a 0.1 s pulse covers exactly 50 samples). Inside W,
// with tau = t - start:
//   sine    amp sin(2 pi tau / period)
//   step    amp
//   pulse   amp                        (a step with an end: give duration)
//   square  +amp for frac(tau / period) < 1/2, -amp otherwise (starts at +amp)
// Wrench(t) is the 6-vector [force (N); torque (N m)], world frame, applied at the torso CoM.
//
// The load grammar sets the props of PlantConfig:
//   cart[:mass=7][:friction=0.1][:rope=0.5]     mass kg, friction coefficient, rope rest length m
//   box[:mass=2][:start=5][:duration=10]        mass kg, window s
// A malformed spec throws InputError quoting the bad part and showing the grammar.
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "plants/plant_config.h"

namespace braver {

class DisturbanceSpec {
 public:
  enum class Kind { kForce, kTorque };
  enum class Shape { kSine, kStep, kPulse, kSquare };
  using Vector6 = Eigen::Matrix<double, 6, 1>;

  // Throws InputError.
  static DisturbanceSpec Parse(const std::string& text);
  static std::vector<DisturbanceSpec> ParseAll(const std::vector<std::string>& texts);
  // The grammar, for messages and --help.
  static const char* Grammar();

  double Value(double t) const;    // N or N m along axis()
  Vector6 Wrench(double t) const;  // [force; torque], world
  // Sum of the wrenches of `specs` at t.
  static Vector6 Wrench(const std::vector<DisturbanceSpec>& specs, double t);

  std::string ToString() const;  // canonical text, parseable again

  Kind kind() const { return kind_; }
  int axis() const { return axis_; }  // 0 = x, 1 = y, 2 = z
  Shape shape() const { return shape_; }
  double amplitude() const { return amplitude_; }
  double period() const { return period_; }
  double start() const { return start_; }
  double duration() const { return duration_; }  // +infinity: to the end

 private:
  Kind kind_ = Kind::kForce;
  int axis_ = 0;
  Shape shape_ = Shape::kStep;
  double amplitude_ = 0.0;
  double period_ = 0.0;
  double start_ = 0.0;
  double duration_ = std::numeric_limits<double>::infinity();
};

// Applies one load spec (cart... or box...) to `config` (enables the prop). Throws InputError.
void ApplyLoadSpec(const std::string& text, PlantConfig* config);
// The load grammar, for messages and --help.
const char* LoadGrammar();

}  // namespace braver
