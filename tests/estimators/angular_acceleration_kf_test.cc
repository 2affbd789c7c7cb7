// AngularAccelerationKf (eqs. 11-16): the angular acceleration of a known rotation about three
// non-commuting axes, measured by a noisy gyro and a noisy attitude; the paper's eq. 32 gyro
// noise N(0, 1); the matrices of eqs. 13-14; NaN readings.
#include "systems/estimators/angular_acceleration_kf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "systems/framework/diagram_builder.h"
#include "systems/framework/simulator.h"
#include "tests/estimators/estimator_test_util.h"

namespace braver {
namespace {

using namespace test;
using Eigen::AngleAxisd;

// The true rotation: yaw 0.2 sin(2 pi 0.5 t), pitch 0.08 sin(2 pi 1.7 t + 0.3),
// roll 0.1 sin(2 pi 2.5 t) (walking-like: ~25 rad/s^2 peaks), R = Rz Ry Rx.
Eigen::Matrix3d TrueRotation(double t) {
  const double w = 2.0 * M_PI;
  return (AngleAxisd(0.2 * std::sin(w * 0.5 * t), V3::UnitZ()) *
          AngleAxisd(0.08 * std::sin(w * 1.7 * t + 0.3), V3::UnitY()) *
          AngleAxisd(0.1 * std::sin(w * 2.5 * t), V3::UnitX()))
      .toRotationMatrix();
}

// omega (world) = vee(R_dot R'), by a central difference of the analytic rotation.
V3 TrueOmega(double t) {
  const double h = 1e-5;
  const Eigen::Matrix3d w = (TrueRotation(t + h) - TrueRotation(t - h)) / (2.0 * h) * TrueRotation(t).transpose();
  return V3(w(2, 1) - w(1, 2), w(0, 2) - w(2, 0), w(1, 0) - w(0, 1)) / 2.0;
}

V3 TrueOmegaDot(double t) {
  const double h = 1e-4;
  return (TrueOmega(t + h) - TrueOmega(t - h)) / (2.0 * h);
}

// Noisy IMU readings, precomputed per sample (the source stays a pure function of time).
struct Readings {
  std::vector<ImuReading> samples;
  const ImuReading& At(double t) const {
    const long k = std::lround(t / kDt);
    return samples[std::min<long>(k, static_cast<long>(samples.size()) - 1)];
  }
};

std::shared_ptr<Readings> MakeReadings(double duration, double gyro_sigma, double attitude_sigma, unsigned seed) {
  auto r = std::make_shared<Readings>();
  std::mt19937 gen(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  const long count = std::lround(duration / kDt) + 1;
  for (long k = 0; k < count; ++k) {
    const double t = k * kDt;
    ImuReading s;
    const V3 att_noise(n(gen), n(gen), n(gen));
    const V3 gyro_noise(n(gen), n(gen), n(gen));
    const Eigen::Matrix3d rot = TrueRotation(t);
    const V3 e = attitude_sigma * att_noise;
    s.rotation = (e.norm() > 0 ? AngleAxisd(e.norm(), e.normalized()).toRotationMatrix() : Eigen::Matrix3d::Identity()) * rot;
    s.angular_rate = rot.transpose() * TrueOmega(t) + gyro_sigma * gyro_noise;
    s.specific_force = rot.transpose() * V3(0, 0, kG);
    r->samples.push_back(s);
  }
  return r;
}

struct Result {
  double rmse_omega_dot = 0.0, rms_omega_dot = 0.0, rmse_omega = 0.0, rmse_difference = 0.0;
};

Result RunFilter(const AngularAccelerationKfConfig& config, double gyro_sigma, double attitude_sigma, double duration = 4.0) {
  auto readings = MakeReadings(duration, gyro_sigma, attitude_sigma, 7);
  DiagramBuilder b("kf");
  auto& src = b.Add<FunctionSource<ImuReading>>("imu", [readings](double t) { return readings->At(t); });
  auto& kf = b.Add<AngularAccelerationKf>("kf", config);
  b.Connect(src.y(), kf.imu());
  auto diagram = b.Build();
  Simulator sim(*diagram);
  sim.Initialize();
  std::vector<V3> e_dot, truth, e_omega, e_diff;
  V3 prev_gyro = V3::Zero();
  const long n = std::lround(duration / kDt);
  for (long k = 1; k <= n; ++k) {
    const double t = k * kDt;
    sim.AdvanceTo(t);
    const V3 est = sim.context().Get(kf.omega_dot());
    EXPECT_TRUE(est.allFinite());
    const ImuReading& s = readings->At(t);
    const V3 gyro = s.rotation * s.angular_rate;
    if (t >= 0.5) {  // after the filter has converged
      e_dot.push_back(est - TrueOmegaDot(t));
      truth.push_back(TrueOmegaDot(t));
      e_omega.push_back(sim.context().Get(kf.omega()) - TrueOmega(t));
      e_diff.push_back((gyro - prev_gyro) / kDt - TrueOmegaDot(t - 0.5 * kDt));
    }
    prev_gyro = gyro;
  }
  return {Rms(e_dot), Rms(truth), Rms(e_omega), Rms(e_diff)};
}

TEST(AngularAccelerationKfTest, RecoversTheAngularAccelerationOfANoisySinusoidalRotation) {
  // Noise as configured (sigma_omega 0.01 rad/s: a MEMS gyro's ~6e-4 rad/s/sqrt(Hz) at 500 Hz;
  // sigma_phi 1e-3 rad white on the attitude); j_max sized from the rotation's largest jerk
  // (0.1 rad (2 pi 2.5 Hz)^3 = 390 rad/s^3).
  AngularAccelerationKfConfig c;
  c.max_angular_jerk = 500.0;
  const Result r = RunFilter(c, 0.01, 1e-3);
  Report("gyro 0.01 rad/s, attitude 1e-3 rad: RMS of the true omega_dot (rad/s^2)", r.rms_omega_dot);
  Report("gyro 0.01 rad/s, attitude 1e-3 rad: RMSE of omega_dot (rad/s^2)", r.rmse_omega_dot);
  Report("gyro 0.01 rad/s, attitude 1e-3 rad: RMSE of omega (rad/s)", r.rmse_omega);
  Report("gyro 0.01 rad/s: RMSE of the gyro's backward difference (rad/s^2)", r.rmse_difference);
  EXPECT_LT(r.rmse_omega_dot, 0.15 * r.rms_omega_dot);
  EXPECT_LT(r.rmse_omega_dot, 0.25 * r.rmse_difference);
  EXPECT_LT(r.rmse_omega, 0.015);
}

TEST(AngularAccelerationKfTest, ExactReadingsGiveTheExactAngularAcceleration) {
  AngularAccelerationKfConfig c;
  c.gyro_noise = 1e-4;
  c.attitude_noise = 1e-5;
  const Result r = RunFilter(c, 0.0, 0.0);
  Report("exact readings: RMSE of omega_dot (rad/s^2)", r.rmse_omega_dot);
  EXPECT_LT(r.rmse_omega_dot, 0.02 * r.rms_omega_dot);
}

// The paper's observer comparison adds N(0, 1) rad/s to the angular velocity (eq. 32); the
// attitude then carries the information (1e-4 rad white noise here; the project's ImuModel
// reports the true attitude).
TEST(AngularAccelerationKfTest, PaperGyroNoiseOfOneRadianPerSecond) {
  AngularAccelerationKfConfig c;
  c.gyro_noise = 1.0;
  c.attitude_noise = 1e-4;
  const Result r = RunFilter(c, 1.0, 1e-4);
  Report("eq. 32 gyro noise N(0,1), attitude 1e-4 rad: RMSE of omega_dot (rad/s^2)", r.rmse_omega_dot);
  Report("eq. 32 gyro noise N(0,1): RMSE of omega (rad/s)", r.rmse_omega);
  Report("eq. 32 gyro noise N(0,1): RMSE of the gyro's backward difference (rad/s^2)", r.rmse_difference);
  EXPECT_LT(r.rmse_omega_dot, 0.3 * r.rms_omega_dot);
  EXPECT_LT(r.rmse_omega_dot, 0.01 * r.rmse_difference);
  EXPECT_LT(r.rmse_omega, 0.05);  // the gyro alone is off by sqrt(3) rad/s
}

TEST(AngularAccelerationKfTest, MatricesAreThoseOfEquations13And14) {
  AngularAccelerationKfConfig c;
  c.period_s = 0.002;
  AngularAccelerationKf kf("kf", c);
  const double dt = 0.002;
  EXPECT_DOUBLE_EQ(kf.F()(0, 3), dt);
  EXPECT_DOUBLE_EQ(kf.F()(1, 7), 0.5 * dt * dt);
  EXPECT_DOUBLE_EQ(kf.F()(5, 8), dt);
  EXPECT_DOUBLE_EQ(kf.F()(6, 0), 0.0);
  EXPECT_TRUE(kf.F().diagonal().isOnes());
  EXPECT_EQ(kf.H().leftCols<6>(), (Eigen::Matrix<double, 6, 6>::Identity()));
  EXPECT_EQ(kf.H().rightCols<3>(), (Eigen::Matrix<double, 6, 3>::Zero()));
  EXPECT_DOUBLE_EQ(kf.Q()(6, 6), std::pow(dt * c.max_angular_jerk, 2));  // eq. 16: dt phi_dddot
  EXPECT_DOUBLE_EQ(kf.R()(3, 3), c.gyro_noise * c.gyro_noise);
  AngularAccelerationKfConfig bad;
  bad.gyro_noise = 0.0;
  EXPECT_THROW(AngularAccelerationKf("x", bad), InputError);
}

TEST(AngularAccelerationKfTest, NonFiniteReadingsHoldTheOutputAndRaiseTheFlag) {
  auto readings = MakeReadings(1.0, 0.0, 0.0, 3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (long k = 200; k < 205; ++k) readings->samples[k].angular_rate.x() = nan;
  readings->samples[300].rotation(0, 0) = std::numeric_limits<double>::infinity();
  DiagramBuilder b("kf");
  auto& src = b.Add<FunctionSource<ImuReading>>("imu", [readings](double t) { return readings->At(t); });
  auto& kf = b.Add<AngularAccelerationKf>("kf");
  b.Connect(src.y(), kf.imu());
  auto diagram = b.Build();
  Simulator sim(*diagram);
  sim.Initialize();
  V3 last = V3::Zero();
  for (long k = 1; k <= 450; ++k) {
    sim.AdvanceTo(k * kDt);
    const V3 w_dot = sim.context().Get(kf.omega_dot());
    const EstimatorHealth h = sim.context().Get(kf.health());
    ASSERT_TRUE(w_dot.allFinite() && sim.context().Get(kf.omega()).allFinite()) << "k = " << k;
    if ((k >= 200 && k < 205) || k == 300) {
      EXPECT_FALSE(h.valid);
      EXPECT_EQ(w_dot, last);  // held
    } else {
      EXPECT_TRUE(h.valid);
    }
    last = w_dot;
  }
  EXPECT_EQ(sim.context().Get(kf.health()).bad_samples, 6);
  // Recovered: back on the true angular acceleration.
  EXPECT_LT((sim.context().Get(kf.omega_dot()) - TrueOmegaDot(450 * kDt)).norm(), 1.0);
}

}  // namespace
}  // namespace braver
