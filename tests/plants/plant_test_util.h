#pragma once
// Helpers of the plant physics tests (tests/plants/*_plant_test.cc), for any PlantSimulation.
#include <cmath>
#include <random>
#include <string>

#include <Eigen/Core>

#include "plants/plant_simulation.h"
#include "systems/framework/data_path.h"

namespace braver::testing {

constexpr double kG = 9.81;
constexpr double kTick = 0.002;  // the controller rate

inline std::string ModelPath(const std::string& file) { return DataPath("plants/models/" + file); }

inline Eigen::VectorXd Stance() {
  Eigen::VectorXd q(6);
  q << 0.0, -0.7, 1.3, 0.0, -0.7, 1.3;
  return q;
}

// Joint PD towards `target`, computed once per tick from the plant's state.
inline void HoldJoints(PlantSimulation* plant, const Eigen::VectorXd& target, double until) {
  while (plant->time() < until - 1e-9) {
    const PlantState& s = plant->state();
    plant->SetJointTorques(100.0 * (target - s.joint_positions) - 0.5 * s.joint_velocities);
    plant->AdvanceTo(plant->time() + kTick);
  }
}

inline double SumFz(const PlantState& s) {
  double fz = 0.0;
  for (const Eigen::Vector3d& f : s.contact_forces) fz += f.z();
  return fz;
}

// Holds the joints until `until` and returns the mean of the summed contact force and of the
// external force over the last `window` seconds (the vertical mode rings lightly damped).
struct Means {
  double fz = 0.0;
  Eigen::Vector3d external_force = Eigen::Vector3d::Zero();
};
inline Means HoldAndAverage(PlantSimulation* plant, const Eigen::VectorXd& target, double until, double window) {
  HoldJoints(plant, target, until - window);
  Means m;
  int n = 0;
  while (plant->time() < until - 1e-9) {
    HoldJoints(plant, target, plant->time() + kTick);
    m.fz += SumFz(plant->state());
    m.external_force += plant->state().external_wrench.head<3>();
    ++n;
  }
  m.fz /= n;
  m.external_force /= n;
  return m;
}

// A flying state: torso at 1 m, spinning, joints moving.
inline void FlyingState(const PlantSimulation& plant, int seed, Eigen::VectorXd* q, Eigen::VectorXd* v) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  const int nj = plant.num_joints();
  *q = Eigen::VectorXd::Zero(7 + nj);
  *v = Eigen::VectorXd::Zero(6 + nj);
  (*q)[2] = 1.0;
  Eigen::Vector4d quat(1.0, 0.1 * n(gen), 0.1 * n(gen), 0.1 * n(gen));
  q->segment<4>(3) = quat.normalized();
  for (int i = 0; i < nj; ++i) {
    const UrdfJoint& j = plant.model().joint(i);
    const double middle = std::isfinite(j.lower + j.upper) ? 0.5 * (j.lower + j.upper) : 0.0;
    (*q)[7 + i] = middle + 0.2 * n(gen);
    (*v)[6 + i] = n(gen);
  }
  for (int i = 0; i < 6; ++i) (*v)[i] = 0.5 * n(gen);
}

}  // namespace braver::testing
