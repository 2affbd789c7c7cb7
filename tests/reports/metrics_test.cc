// Metrics: numbers read back exactly, texts stay texts, missing keys and bad files name themselves.
#include "reports/metrics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

TEST(Metrics, RoundTripsNumbersExactlyAndTexts) {
  Metrics m;
  m.Set("rmse_proposed", 0.1 + 0.2);
  m.Set("fell", 1.0);
  m.Set("tiny", 1e-300);
  m.Set("nan", std::nan(""));
  m.SetText("observers", "proposed,gm10");
  m.SetText("quote", "a \"b\" \\ c");
  m.SetText("number_like", "12");
  const std::string path = testing::TempDir() + "/metrics_roundtrip.json";
  m.WriteJson(path);
  const Metrics r = Metrics::ReadJson(path);
  EXPECT_EQ(r.Get("rmse_proposed"), 0.1 + 0.2);
  EXPECT_EQ(r.Get("fell"), 1.0);
  EXPECT_EQ(r.Get("tiny"), 1e-300);
  EXPECT_TRUE(std::isnan(r.Get("nan")));
  EXPECT_EQ(r.Text("observers"), "proposed,gm10");
  EXPECT_EQ(r.Text("quote"), "a \"b\" \\ c");
  EXPECT_EQ(r.Text("number_like"), "12");
  EXPECT_FALSE(r.Has("number_like"));
  EXPECT_EQ(r.GetOr("absent", -1.0), -1.0);
}

TEST(Metrics, MissingKeysAndBadFilesAreErrorsNamingThem) {
  Metrics m;
  EXPECT_THAT([&] { m.Get("pitch_rms_deg_off"); }, testing::ThrowsMessage<InputError>(testing::HasSubstr("'pitch_rms_deg_off'")));
  EXPECT_THAT([] { Metrics::ReadJson("/nonexistent/metrics.json"); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr("'/nonexistent/metrics.json' cannot be read")));
  const std::string bad = testing::TempDir() + "/metrics_bad.json";
  std::ofstream(bad) << "[1, 2, 3]";
  EXPECT_THAT([&] { Metrics::ReadJson(bad); }, testing::ThrowsMessage<InputError>(testing::HasSubstr("not a JSON object")));
  std::ofstream(bad) << "{\"a\": [1, 2]}";
  EXPECT_THAT([&] { Metrics::ReadJson(bad); }, testing::ThrowsMessage<InputError>(testing::HasSubstr("'a' is not a number")));
}

}  // namespace
}  // namespace braver
