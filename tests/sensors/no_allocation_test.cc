// Ticking the sensor blocks (with noise and quantization) and logging their samples allocates
// nothing on the heap: malloc and its relatives (so operator new and Eigen too) are counted
// around AdvanceTo (tests/allocation_counter.h).
#include <gtest/gtest.h>

#include "tests/allocation_counter.h"

#include <cmath>
#include <cstdlib>
#include <new>

#include <Eigen/Geometry>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/log_sink.h"
#include "systems/framework/simulator.h"
#include "systems/sensors/imu_model.h"
#include "systems/sensors/joint_encoders.h"


namespace braver {
namespace {

// A tumbling, accelerating torso and a moving joint state, as functions of time.
class MotionSource final : public System {
 public:
  MotionSource() : System("motion") {
    torso_ = DeclareOutput<TorsoMotion>("torso", "", &MotionSource::CalcTorso, {});
    state_ = DeclareOutput<RobotState>("state", "", &MotionSource::CalcState, {});
  }
  OutputPort<TorsoMotion> torso() const { return torso_; }
  OutputPort<RobotState> state() const { return state_; }

 private:
  void CalcTorso(const Context& c, TorsoMotion* m) const {
    const double t = c.time();
    m->rotation = Eigen::AngleAxisd(t, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    m->angular_velocity = Eigen::Vector3d(1, 2, 3).normalized();
    m->linear_acceleration = Eigen::Vector3d(std::sin(t), std::cos(t), 0.0);
  }
  void CalcState(const Context& c, RobotState* s) const {
    for (int i = 0; i < 6; ++i) {
      s->q[7 + i] = std::sin(c.time() + i);
      s->v[6 + i] = std::cos(c.time() + i);
    }
  }
  OutputPort<TorsoMotion> torso_;
  OutputPort<RobotState> state_;
};

TEST(Sensors, TicksAllocateNothing) {
  test::ExpectCounterSeesEveryAllocator();  // the counter sees malloc & co., new and Eigen
  ImuConfig ic;
  ic.gyro_noise_stddev.setConstant(0.1);
  ic.accel_noise_stddev.setConstant(0.2);
  ic.gyro_bias.setConstant(0.01);
  ic.seed = 1;
  JointEncodersConfig ec;
  ec.position_noise_stddev.setConstant(1e-3);
  ec.velocity_noise_stddev.setConstant(0.05);
  ec.counts_per_revolution = 4096;
  ec.seed = 2;
  DiagramBuilder b("sensors");
  auto& src = b.Add<MotionSource>();
  auto& imu = b.Add<ImuModel>("imu", ic);
  auto& enc = b.Add<JointEncoders>("encoders", ec);
  auto& log = b.Add<LogSink>("log", 0.002, 2.0);
  std::vector<std::string> imu_cols, enc_cols;
  for (int i = 0; i < 10; ++i) imu_cols.push_back("imu" + std::to_string(i));
  for (int i = 0; i < 12; ++i) enc_cols.push_back("enc" + std::to_string(i));
  b.Connect(src.torso(), imu.torso());
  b.Connect(src.state(), enc.state());
  b.Connect(imu.sample(), log.AddChannel<ImuSample>("imu", imu_cols));
  b.Connect(enc.sample(), log.AddChannel<JointSample>("encoders", enc_cols));
  auto diagram = b.Build();
  Simulator sim(*diagram);
  sim.AdvanceTo(0.01);  // Initialize and a first few ticks
  const long before = test::AllocationCount();
  sim.AdvanceTo(1.0);
  EXPECT_EQ(test::AllocationCount() - before, 0);
  EXPECT_GT(log.num_rows(sim.context().Of(log)), 490);
}

}  // namespace
}  // namespace braver
