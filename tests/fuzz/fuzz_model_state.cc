// libFuzzer harness: the state file of `braver model --state FILE` ({"q": [...], "v": [...]},
// apps/model_command.h), then the model evaluated at it. A state that reads back must give a
// finite model (what braver model prints as JSON).
#include <Eigen/Core>

#include "apps/model_command.h"
#include "systems/model/robot_model.h"
#include "systems/model/urdf_model.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace braver;
  static RobotModel model(UrdfModel::BraverUrdfPath());
  const std::string text = fuzz::Text(data, size);
  fuzz::ExpectParsesOrInputError([&] {
    Eigen::VectorXd q, v;
    ReadModelState(model, text, "fuzz.json", &q, &v);
    fuzz::Check(q.size() == model.nq() && v.size() == model.nv(), "a state read back with the wrong sizes");
    model.Update(q, v);
    CheckModelFinite(model, "fuzz.json");
  });
  return 0;
}
