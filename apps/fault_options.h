#pragma once
// The fault-injection flags of `braver run walk` (and `demo`): model error, ground, sensor and
// actuator faults, and the attitude source (README "Faults and the robustness matrix").
//   --plant-urdf FILE          the plant simulates FILE, the controller keeps --urdf
//   --plant-scale K=V,...      plants/model_error.h (torso_mass, leg_mass, leg_inertia scales;
//                              torso_com_x|y|z offsets, m, torso frame)
//   --friction MU              ground friction coefficient (default 0.8)
//   --ground-stiffness S       contact stiffness E x S (default 1)
//   --slope DIR:DEG            tilted ground, DIR up | down | left | right (plants/terrain.h)
//   --step X:H                 a terrain step at ground x = X m rising H m (repeatable)
//   --gyro-bias B|BX,BY,BZ     rad/s, IMU frame; --accel-bias likewise (m/s^2)
//   --encoder-noise SIGMA      rad, white on every joint angle
//   --encoder-stuck J:T0:DT    joint J (URDF name or index 0-5) stuck for [T0, T0 + DT) s
//   --imu-dropout T0:DT        IMU samples NaN for [T0, T0 + DT) s
//   --attitude exact|mahony    the IMU's orientation: the truth or the MahonyFilter
//   --torque-limit F           the actuators deliver at most F x the URDF effort limit
//   --actuator-delay N         controller samples (2 ms each) between controller and plant
//   --torque-noise SIGMA       N m, white per joint and sample (seeded by --seed)
// Every bad value is an InputError naming the flag and the expected form.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "diagrams/walk_loop.h"

namespace braver {

struct FaultFlags {
  std::string plant_urdf, plant_scale = "none", slope, gyro_bias, accel_bias, encoder_stuck, imu_dropout;
  std::vector<std::string> steps;
  double friction = ContactConfig{}.friction;
  double ground_stiffness = 1.0;
  double encoder_noise = 0.0;
  std::string attitude = "exact";
  double torque_limit = 1.0, torque_noise = 0.0;
  int actuator_delay = 0;
};

void AddFaultOptions(CLI::App& app, FaultFlags* flags);
// Writes the flags into `o` (after --urdf set o->plant.urdf_path); `seed` seeds the encoder and
// torque noise streams (each its own, derived from it).
void ApplyFaultFlags(const FaultFlags& flags, unsigned long seed, WalkOptions* o);

// "0.05" -> (0.05, 0.05, 0.05); "0.1,0,-0.2" -> that vector. InputError naming `flag` otherwise.
Eigen::Vector3d ParseAxes(const std::string& text, const std::string& flag);

}  // namespace braver
