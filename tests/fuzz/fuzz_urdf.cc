// libFuzzer harness: URDF text through our urdfdom-based loader and its checks
// (systems/model/urdf_model.h) and the controller's robot model built from it (systems/model/robot_model.h).
// A model that loads must evaluate to finite dynamics at its zero state.
#include <Eigen/Core>

#include "systems/model/robot_model.h"
#include "systems/model/urdf_model.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace braver;
  const std::string text = fuzz::Text(data, size);
  fuzz::ExpectParsesOrInputError([&] {
    const UrdfModel urdf = UrdfModel::FromString(text, "fuzz.urdf");
    RobotModel model(urdf);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq()), v = Eigen::VectorXd::Zero(model.nv());
    q[3] = 1.0;  // identity quaternion
    model.Update(q, v);
    fuzz::Check(model.mass_matrix().allFinite(), "the mass matrix of a loaded model is not finite");
  });
  return 0;
}
