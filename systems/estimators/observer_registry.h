#pragma once
// The observer registry: the one place that knows the disturbance observers a walk can run
// (`run walk --observers/--estimator`, `run observers`, sweeps, Python's `walk(...)`, the spec
// block types of `braver blocks`, the report's lists). Adding an estimator is one entry:
//
//   Observers().Add({.name = "toy", .summary = "...", .params = {...}, .reads_imu = false,
//                         .build = [](const ObserverSetup& s, const std::vector<double>& v,
//                                     const std::string& name) { return MyDiagram(...); }});
//
// An observer is named in a list by a spec "name[:p1[:p2...]]", its parameters positional in the
// entry's order, e.g. "gm:10" (the GM observer at 10 Hz); a parameter not written takes its
// default. Its log name is the entry's name followed by every parameter's value ("gm10",
// "gm0.1", "proposed"), so "gm" and "gm:10" are the same observer.
//
// The port contract every builder's diagram keeps (checked when it is built, an InputError
// naming the observer and the port otherwise):
//   inputs  model   ModelView       the robot model at this sample (M, h, J, CoM, momentum)
//           tau     Vector<6>       joint torques commanded at this sample, N m
//           gait    GaitState       planned stance per leg
//           imu     ImuSample       only when reads_imu (f m/s^2, omega_b rad/s, R; IMU frame)
//   outputs f_ext   Vector<3>       N, world: external force at the CoM
//           tau_ext Vector<3>       N m, world: external torque about the CoM
//           wrench  Vector<6>       [f_ext; tau_ext], W_ext of eq. 21 (what compensation feeds)
//           <health_port> EstimatorHealth   valid, bad samples, singular (logged)
//   optional forces Vector<6>       ground reaction estimates [F_left; F_right], N, world
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "systems/framework/diagram.h"
#include "systems/framework/named_registry.h"
#include "systems/framework/param_spec.h"

namespace braver {

// What the walk gives every observer it builds.
struct ObserverSetup {
  double period_s = 2e-3;          // T, s: the controller's sample period
  double gait_cycle_s = 0.4;       // s: the gait scheduler's cycle (eq. 18's window follows it)
  double gyro_noise_stddev = 0.0;  // rad/s: the IMU's largest gyro noise (Kalman filters' R follows it when larger)
  bool moving_average = true;      // eq. 18 on or off, for observers that have it (`--maf`)
};

struct ObserverEntry {
  using Builder = std::function<std::unique_ptr<Diagram>(const ObserverSetup& setup, const std::vector<double>& values,
                                                         const std::string& system_name)>;
  std::string name{};     // "gm"
  std::string summary{};  // one line
  std::vector<ParamSpec> params{};  // positional in a spec: name:p1:p2
  bool reads_imu = false;         // connects the IMU (the proprioceptive front end) or not
  std::string health_port = "health";
  Builder build{};
  // The spec block type of `braver blocks` (e.g. "ProposedObserver"); empty: the name with its
  // first letter upper-cased followed by "Observer".
  std::string block_type{};
  bool paper = false;  // one of the paper's own observers (Table I: proposed, GM)
  std::string BlockType() const;
};

// One observer of a list, parsed and checked.
struct ObserverChoice {
  const ObserverEntry* entry = nullptr;
  std::vector<double> values;  // one per entry->params
  std::string spec;            // as written, e.g. "gm:10"
  std::string log_name;        // "gm10": columns f_ext_<log_name>_x, ...
  // The system name in the diagram ('.' is not allowed there: "gm0.1" -> "gm0_1").
  std::string SystemName() const;
};

class ObserverRegistry : public NamedRegistry<ObserverEntry> {
 public:
  ObserverRegistry() : NamedRegistry<ObserverEntry>("observer") {}
  // Checks the entry (a builder, parameter defaults inside their ranges) and adds it.
  const ObserverEntry& Add(ObserverEntry entry);
  // "gm:10" -> the gm entry with values {10}; an InputError naming the spec and listing the
  // forms when the name is unknown, a value malformed or out of range, or too many are given.
  ObserverChoice Parse(const std::string& spec) const;
  // The choice of `entry` with `values` (one per parameter, already checked); `spec` as written.
  static ObserverChoice Choose(const ObserverEntry& entry, std::vector<double> values, std::string spec);
  // Builds the choice's diagram named `system_name` (empty: choice.SystemName()) and checks the
  // port contract above.
  std::unique_ptr<Diagram> Build(const ObserverChoice& choice, const ObserverSetup& setup, const std::string& system_name = "") const;
  // "proposed | lowlag | gm[:cutoff_hz]": the forms, for help texts and errors.
  std::string Forms(const std::string& separator = " | ") const;
  // Every entry with its summary and parameters, for --help and `braver observers`.
  std::string Describe() const;
};

// The process's registry: the built-in observers (builtin_observers.h) registered on first use;
// a program or test adds its own with Observers().Add(...) before it builds a walk.
ObserverRegistry& Observers();

}  // namespace braver
