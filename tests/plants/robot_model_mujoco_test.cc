// RobotModel (systems/model) against MuJoCo's dynamics (the engine as the reference).
#include "systems/model/robot_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>

#include "tests/plants/mujoco_reference.h"
#include "systems/framework/data_path.h"
#include "tests/model/random_state.h"

namespace braver {
namespace {

using testing::MujocoReference;

std::string ModelPath(const std::string& file) {
  return DataPath("plants/models/" + file);
}

using test::RandomState;

double RelativeError(const Eigen::MatrixXd& ours, const Eigen::MatrixXd& reference) {
  const double scale = std::max(reference.cwiseAbs().maxCoeff(), 1e-12);
  return (ours - reference).cwiseAbs().maxCoeff() / scale;
}

class RobotModelVsMujoco : public ::testing::TestWithParam<std::string> {};

TEST_P(RobotModelVsMujoco, AgreesAtRandomStates) {
  const std::string path = ModelPath(GetParam());
  const UrdfModel urdf = UrdfModel::FromFile(path);
  RobotModel model(urdf);
  MujocoReference mj(path, urdf, model.foot_names());
  std::printf("[ %s ] MuJoCo's own link inertias differ from the URDF's by %.2e (relative)\n",
              GetParam().c_str(), mj.inertia_discrepancy());
  EXPECT_NEAR(mj.TotalMass(), model.total_mass(), 1e-12);
  std::map<std::string, double> worst;
  std::mt19937 gen(20240517);
  const int kStates = 25;
  for (int s = 0; s < kStates; ++s) {
    Eigen::VectorXd q, v;
    RandomState(model, &gen, &q, &v);
    model.Update(q, v);
    mj.Set(q, v);
    const Eigen::MatrixXd& t = mj.T();
    auto note = [&](const std::string& what, double e) { worst[what] = std::max(worst[what], e); };
    note("M", RelativeError(t.transpose() * model.mass_matrix() * t, mj.MassMatrix()));
    note("h", RelativeError(t.transpose() * model.bias_forces(), mj.Bias()));
    for (int f = 0; f < model.num_feet(); ++f) {
      note("foot position", RelativeError(model.foot_position(f), mj.FootPosition(f)));
      note("foot J", RelativeError(model.foot_jacobian(f) * t, mj.FootJacobian(f)));
      note("foot Jdot v", RelativeError(model.foot_jacobian_dot_v(f), mj.FootJacobianDotV(f)));
    }
    note("CoM", RelativeError(model.com_position(), mj.Com()));
    note("CoM J", RelativeError(model.com_jacobian() * t, mj.ComJacobian()));
    note("centroidal inertia", RelativeError(model.centroidal_inertia(), mj.CentroidalInertia()));
    note("angular momentum", RelativeError(model.centroidal_momentum().head<3>(),
                                           mj.AngularMomentumAboutCom()));
    note("linear momentum",
         RelativeError(model.centroidal_momentum().tail<3>(), mj.LinearMomentum()));
    note("CoM velocity", RelativeError(model.com_velocity(), model.com_jacobian() * v));
  }
  for (const auto& [what, e] : worst) {
    std::printf("[ %s ] max relative error vs MuJoCo over %d states, %-20s %.2e\n",
                GetParam().c_str(), kStates, what.c_str(), e);
    RecordProperty(what, std::to_string(e));
    EXPECT_LT(e, 1e-9) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(Models, RobotModelVsMujoco,
                         ::testing::Values("braver.urdf", "test_biped.urdf", "test_hopper.urdf"));

}  // namespace
}  // namespace braver
