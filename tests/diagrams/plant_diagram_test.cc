// The plant with its sensors, and the drop scenario's closed loop: BRAVER on the vertical gantry
// dropped 2 cm onto the ground with the legs held by the joint PD.
#include "diagrams/plant_diagram.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "diagrams/block_library.h"
#include "diagrams/diagram_catalog.h"
#include "systems/framework/graphviz.h"
#include "systems/framework/simulator.h"

namespace braver {
namespace {

TEST(PlantDiagram, WiresThePlantToItsSensorsAndLogsTheStandardColumns) {
  PlantDiagram d = BuildPlantDiagram();
  EXPECT_EQ(d.hold, nullptr);
  const auto& cols = d.log->columns();
  ASSERT_GE(cols.size(), 1u + 9 + 12 + 6 + 10 + 12);
  EXPECT_EQ(cols[0], "t");
  EXPECT_EQ(cols[1], "base_x");
  EXPECT_EQ(cols[4], "roll");
  EXPECT_EQ(cols[9], "base_vz");
  EXPECT_EQ(cols[10], "q_left_abad_joint");
  EXPECT_EQ(cols[16], "qd_left_abad_joint");
  EXPECT_EQ(cols[22], "grf_left_x");
  EXPECT_EQ(cols[27], "grf_right_z");
  EXPECT_EQ(cols[28], "imu_fx");
  EXPECT_EQ(cols[37], "imu_qz");
  EXPECT_EQ(cols[38], "enc_q_left_abad_joint");
  EXPECT_EQ(cols.back(), "enc_qd_right_knee_joint");
  EXPECT_EQ(d.log->units()[28], "m/s^2");
  const std::string dot = ToDot(*d.diagram);
  const DotStats stats = ParseDot(dot);
  EXPECT_EQ(stats.nodes, 5);  // plant, imu, encoders, telemetry, log
  EXPECT_NE(dot.find("ImuSample"), std::string::npos);
  EXPECT_NE(dot.find("JointSample"), std::string::npos);
  ASSERT_NE(FindDiagram("plant"), nullptr);
  ASSERT_NE(FindDiagram("drop"), nullptr);
  EXPECT_EQ(ParseDot(ToDot(*FindDiagram("drop")->build())).nodes, 6);
  EXPECT_TRUE(MakeBlockLibrary().Has("ImuModel"));
  EXPECT_TRUE(MakeBlockLibrary().Has("JointEncoders"));
}

// Noiseless sensors read the plant's truth: encoders exactly, the IMU by its formula.
TEST(PlantDiagram, NoiselessSensorsReadTheTruth) {
  PlantDiagram d = BuildPlantDiagram();
  Simulator sim(*d.diagram);
  for (int k = 1; k <= 50; ++k) {
    sim.AdvanceTo(k * 2e-3);
    const auto& c = sim.context();
    const RobotState& s = c.Get(d.plant->state());
    const TorsoMotion& m = c.Get(d.plant->torso());
    const JointSample& j = c.Get(d.encoders->sample());
    const ImuSample& imu = c.Get(d.imu->sample());
    ASSERT_EQ(j.q, (Eigen::Matrix<double, 6, 1>(s.q.tail<6>())));
    ASSERT_EQ(j.qd, (Eigen::Matrix<double, 6, 1>(s.v.tail<6>())));
    const Eigen::Vector3d f = m.rotation.transpose() * (m.linear_acceleration + Eigen::Vector3d(0, 0, 9.81));
    ASSERT_LT((imu.specific_force - f).norm(), 1e-12);
    ASSERT_LT((imu.angular_rate - m.rotation.transpose() * m.angular_velocity).norm(), 1e-12);
  }
}

TEST(Drop, BadOptionsAreInputErrors) {
  DropOptions o;
  o.clearance_m = -0.1;
  EXPECT_THROW(DropPlantOptions(o), InputError);
  o = DropOptions();
  o.duration_s = 0.0;
  EXPECT_THROW(DropPlantOptions(o), InputError);
  o = DropOptions();
  o.urdf_path = "/nonexistent/robot.urdf";
  EXPECT_THROW(DropPlantOptions(o), InputError);
}

// The closed loop: 3 s from 2 cm above standing. Once settled the true contact forces carry the
// robot's weight: sum f_z = m g within 1 % (the vertical gantry exerts no vertical force).
TEST(Drop, SettlesAndTheContactForcesCarryTheWeight) {
  const DropOptions o;
  PlantDiagram d = BuildPlantDiagram(DropPlantOptions(o));
  ASSERT_NE(d.hold, nullptr);
  Simulator sim(*d.diagram);
  const SimResult r = sim.AdvanceTo(o.duration_s);
  ASSERT_FALSE(r.stopped);
  const auto& c = sim.context();
  const double m = d.plant->initial_state().mass, g = 9.81;
  const ContactTruth& contact = c.Get(d.plant->contact());
  const double fz = contact.forces[2] + contact.forces[5];
  const double err_now = std::abs(fz - m * g) / (m * g);
  const DropSummary s = SummarizeDrop(*d.log, c.Of(*d.log), m, g);
  std::printf("[ measured ] mass %.4f kg, m g %.4f N, sum f_z now %.4f N (rel. error %.2e), "
              "mean over the last 0.5 s %.4f N (rel. error %.2e); height %.5f -> %.5f m, range %.2e m, "
              "max |vz| %.2e m/s\n",
              m, m * g, fz, err_now, s.contact_force_sum_n.z(), s.relative_error, s.initial_torso_height_m,
              s.final_torso_height_m, s.height_range_m, s.max_abs_vz);
  EXPECT_NEAR(m, 8.6, 0.01);  // braver.urdf's links sum to 8.599 kg
  EXPECT_TRUE(contact.in_contact[0] && contact.in_contact[1]);
  EXPECT_LT(err_now, 0.01);
  EXPECT_LT(s.relative_error, 0.01);
  EXPECT_TRUE(s.settled);
  EXPECT_NEAR(s.duration_s, 3.0, 1e-9);
  EXPECT_LT(s.final_torso_height_m, s.initial_torso_height_m - 0.01);  // it fell 2 cm and sagged
  std::printf("[ measured ] contact forces left (%.3f, %.3f, %.3f) right (%.3f, %.3f, %.3f) N\n", contact.forces[0],
              contact.forces[1], contact.forces[2], contact.forces[3], contact.forces[4], contact.forces[5]);
  EXPECT_NEAR(contact.forces[2], contact.forces[5], 0.01 * m * g);  // symmetric stance
  EXPECT_NEAR(contact.forces[1], -contact.forces[4], 0.01 * m * g);
  // The noiseless IMU at rest, the encoders near the stance (PD sag under the weight).
  const ImuSample& imu = c.Get(d.imu->sample());
  EXPECT_LT((imu.specific_force - Eigen::Vector3d(0, 0, 9.81)).norm(), 1e-3);
  const JointSample& j = c.Get(d.encoders->sample());
  EXPECT_LT((j.q - o.hold.q_ref).cwiseAbs().maxCoeff(), 0.15);
  // The summary's JSON carries the figures.
  const std::string json = ToJson(s);
  for (const char* key : {"\"engine\": \"simbody\"", "\"duration_s\"", "\"final_torso_height_m\"", "\"contact_force_sum_n\"",
                          "\"weight_n\"", "\"contact_force_relative_error\"", "\"settled\": true", "\"wall_time_s\"", "\"realtime_factor\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
}

// A second Context of the same diagram repeats the run exactly.
TEST(Drop, RunsRepeatExactly) {
  DropOptions o;
  o.duration_s = 0.4;
  PlantDiagram d = BuildPlantDiagram(DropPlantOptions(o));
  Simulator a(*d.diagram), b(*d.diagram);
  a.AdvanceTo(0.4);
  b.AdvanceTo(0.4);
  EXPECT_EQ(a.context().Get(d.plant->state()).q, b.context().Get(d.plant->state()).q);
  EXPECT_EQ(a.context().Get(d.imu->sample()).specific_force, b.context().Get(d.imu->sample()).specific_force);
}

}  // namespace
}  // namespace braver
