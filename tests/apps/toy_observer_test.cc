// The observer registry's promise (issue 26): an estimator written outside systems/ and
// diagrams/ and registered in one call (at most 15 lines) runs everywhere the built-in ones do:
// `run walk --estimator`, `run observers --observers`, `braver blocks` and text specs, Python's
// `braver.observers()` (python/diagrams_bindings.cc lists the same registry), the replay page's
// legend (made from the log's f_ext_<name>_* columns: apps/viewer/src/column_sets.js).
//
// The toy: the GM observer (a first-order low-pass of the momentum residual) followed by a second
// first-order low-pass at the same cut-off on each of f_ext and tau_ext, i.e. a critically damped
// second-order response to the external wrench. Both poles have unit DC gain, so under a constant
// force the toy settles on what the GM observer settles on.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "apps/log_table.h"
#include "diagrams/block_library.h"
#include "systems/estimators/observer_registry.h"
#include "systems/estimators/proposed_estimator.h"
#include "systems/estimators/wrench_mux.h"
#include "systems/framework/diagram_builder.h"
#include "systems/primitives/low_pass_filter.h"
#include "tests/apps/run_braver.h"

namespace braver {
namespace {

using V3 = Eigen::Vector3d;
using V6 = Eigen::Matrix<double, 6, 1>;

std::unique_ptr<Diagram> BuildToy(const ObserverSetup& s, const std::vector<double>& v, const std::string& name) {
  DiagramBuilder b(name);
  BaselineEstimatorConfig c;
  c.period_s = s.period_s;
  c.observer.cutoff_hz = v[0];
  auto& gm = b.Add(BuildBaselineEstimator(c, "gm"));
  auto& f = b.Add<LowPassFilter<3>>("f_lpf", v[0], s.period_s);
  auto& tau = b.Add<LowPassFilter<3>>("tau_lpf", v[0], s.period_s);
  auto& mux = b.Add<WrenchMux>("mux", s.period_s);
  b.Connect(gm.GetOutput<V3>("f_ext"), f.u());
  b.Connect(gm.GetOutput<V3>("tau_ext"), tau.u());
  b.Connect(f.y(), mux.force());
  b.Connect(tau.y(), mux.torque());
  b.ExportInput(gm.GetInput<ModelView>("model"), "model");
  b.ExportInput(gm.GetInput<V6>("tau"), "tau");
  b.ExportInput(gm.GetInput<GaitState>("gait"), "gait");
  b.ExportOutput(f.y(), "f_ext");
  b.ExportOutput(tau.y(), "tau_ext");
  b.ExportOutput(mux.wrench(), "wrench");
  b.ExportOutput(gm.GetOutput<EstimatorHealth>("observer_health"), "health");
  return b.Build();
}

// The registration: one call.
void RegisterToy() {
  if (Observers().Find("toy")) return;
  Observers().Add({.name = "toy",
                   .summary = "the GM observer followed by a second first-order low-pass (a test's toy)",
                   .params = {{.name = "cutoff_hz", .unit = "Hz", .default_value = 5.0, .min = 0.0, .max = 1e3,
                               .doc = "cut-off of both poles", .min_exclusive = true}},
                   .build = BuildToy});
}

// The mean of `column` over the rows with t0 <= t < t1 (t: column "t", s).
double Mean(const LogTable& log, const std::string& column, double t0, double t1) {
  const int t = log.Find("t"), c = log.Find(column);
  EXPECT_GE(c, 0) << column;
  if (t < 0 || c < 0) return 0.0;
  double sum = 0.0;
  int n = 0;
  for (std::size_t r = 0; r < log.rows(); ++r) {
    if (log.columns()[t][r] < t0 || log.columns()[t][r] >= t1) continue;
    sum += log.columns()[c][r];
    ++n;
  }
  EXPECT_GT(n, 0);
  return n ? sum / n : 0.0;
}

std::string TempDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("braver_toy_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d.string();
}

TEST(ToyObserver, RegistersInOneCallAndIsListedEverywhere) {
  RegisterToy();
  EXPECT_EQ(Observers().Parse("toy").log_name, "toy5");
  EXPECT_EQ(Observers().Parse("toy:2").log_name, "toy2");
  EXPECT_THAT(Observers().Forms(), testing::HasSubstr("toy[:cutoff_hz]"));
  EXPECT_TRUE(MakeBlockLibrary().Has("ToyObserver"));
  testing::internal::CaptureStdout();
  EXPECT_EQ(app_testing::RunBraver({"blocks"}), 0);
  EXPECT_THAT(testing::internal::GetCapturedStdout(), testing::HasSubstr("ToyObserver"));
  testing::internal::CaptureStdout();
  EXPECT_EQ(app_testing::RunBraver({"run", "walk", "--help"}), 0);
  EXPECT_THAT(testing::internal::GetCapturedStdout(), testing::HasSubstr("toy[:cutoff_hz]"));
  // A bad parameter is refused by the registry, naming the observer, the parameter and its range.
  testing::internal::CaptureStderr();
  EXPECT_EQ(app_testing::RunBraver({"run", "walk", "--estimator", "toy:-1", "--validate"}), 2);
  EXPECT_THAT(testing::internal::GetCapturedStderr(),
              testing::AllOf(testing::HasSubstr("observer 'toy:-1'"), testing::HasSubstr("cutoff_hz"), testing::HasSubstr("(0, 1000] Hz")));
}

// Under a constant 10 N lateral force (from t = 1 s) the toy, compensating, tracks it. Over the
// last two gait cycles (0.8 s) its mean is the GM observer's (same cut-off, unit DC gain) to
// within what the extra pole's lag (1 / (2 pi 5 Hz) = 0.032 s) can shift a window mean by,
// 0.032 / 0.8 of the estimate's peak-to-peak change at the window's ends, bounded by 0.25 N; the
// estimate has crossed half the force (the detection threshold of a step).
TEST(ToyObserver, RunsFromTheCommandLineAndTracksAConstantForce) {
  RegisterToy();
  const std::string out = TempDir("walk");
  testing::internal::CaptureStdout();
  const int rc = app_testing::RunBraver({"run", "walk", "--speed", "0.1", "--duration", "4", "--estimator", "toy", "--observers",
                                         "gm:5", "--compensation", "on", "--disturbance", "force:y:step:amp=10:start=1", "--out", out});
  testing::internal::GetCapturedStdout();
  ASSERT_EQ(rc, 0);
  const LogTable log = LogTable::Read(out + "/log.csv");
  const double toy = Mean(log, "f_ext_toy5_y", 3.2, 4.0), gm = Mean(log, "f_ext_gm5_y", 3.2, 4.0), truth = Mean(log, "f_ext_true_y", 3.2, 4.0);
  EXPECT_NEAR(truth, 10.0, 1e-9);
  EXPECT_NEAR(toy, gm, 0.25);
  EXPECT_GT(toy, 0.5 * truth);
  EXPECT_TRUE(std::filesystem::exists(out + "/replay.html"));
  std::filesystem::remove_all(out);
}

TEST(ToyObserver, RunsInTheObserverComparison) {
  RegisterToy();
  const std::string out = TempDir("observers");
  testing::internal::CaptureStdout();
  const int rc = app_testing::RunBraver({"run", "observers", "--observers", "proposed,toy", "--runs", "1", "--duration", "3", "--from", "1",
                                         "--gyro-noise", "0", "--out", out});
  testing::internal::GetCapturedStdout();
  ASSERT_EQ(rc, 0);
  std::ifstream table(out + "/table.csv");
  std::stringstream text;
  text << table.rdbuf();
  EXPECT_THAT(text.str(), testing::HasSubstr("\ntoy5,"));
  EXPECT_THAT(text.str(), testing::HasSubstr("\nproposed,"));
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace braver
