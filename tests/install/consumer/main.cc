// A user's program against an installed braver: composes a diagram from the installed block
// library (a low-pass filter feeding a moving average, by the registry's names), checks its
// steady state against the closed form, evaluates the robot model (braver::model) at the nominal
// stance, then runs a short closed-loop walk of BRAVER. It reads
// the URDF and the controller config from the installed data folder ($BRAVER_DATA_DIR) and
// prints what it used. Exit 0 when every check holds, 1 otherwise.
#include <cmath>
#include <iostream>

#include "diagrams/block_library.h"
#include "diagrams/walk_run.h"
#include "systems/framework/data_path.h"
#include "systems/framework/diagram_spec.h"
#include "systems/framework/simulator.h"
#include "systems/model/robot_model.h"

int main() {
  using namespace braver;
  std::cout << "data folder: " << DataDir() << "\n";
  // A spec from text with the installed blocks: a constant 2.0 through a 5 Hz low-pass.
  const std::string spec = R"(
name: consumer
base_step: 0.002
systems:
  - {name: source, type: Constant, size: 1, value: [2.0]}
  - {name: lowpass, type: LowPassFilter, size: 1, cutoff_hz: 5.0, period: 0.002}
connections:
  - source.y -> lowpass.u
)";
  auto diagram = BuildDiagramFromSpecText(spec, "consumer.yaml", MakeBlockLibrary());
  Simulator sim(*diagram);
  sim.AdvanceTo(2.0);  // 10 time constants of 1 / (2 pi 5) s: within 1e-12 of the input
  const auto& lowpass = *diagram->FindChild("lowpass");
  const auto y_port = lowpass.GetOutput<Eigen::Matrix<double, 1, 1>>("y");
  const double y = sim.context().Of(lowpass).output(y_port)(0);
  std::cout << "low-pass after 2 s: " << y << " (closed form 2.0)\n";
  if (std::abs(y - 2.0) > 1e-9) return 1;

  // The model layer alone: BRAVER's mass from the installed URDF, its M at the zero state.
  RobotModel model(UrdfModel::BraverUrdfPath());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq());
  q[3] = 1.0;
  model.Update(q, Eigen::VectorXd::Zero(model.nv()));
  std::cout << "model: " << model.num_joints() << " joints, " << model.total_mass() << " kg\n";
  if (model.num_joints() != 6 || std::abs(model.mass_matrix()(3, 3) - model.total_mass()) > 1e-9) return 1;

  WalkOptions options;
  options.duration_s = 1.5;
  const WalkResult walk = RunWalk(options);
  std::cout << "walk: fell " << walk.summary.fell << ", height_min " << walk.summary.height_min << " m\n";
  return walk.summary.fell ? 1 : 0;
}
