// The report's verdicts follow from the numbers: the same section with numbers on either side of
// each rule's threshold turns from "holds" to "holds in ordering only" or "does not hold".
#include "reports/paper_sections.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

const PaperResults& Paper() {
  static const PaperResults p = LoadPaperResults();
  return p;
}

TEST(PaperResults, HoldTheFiguresThePaperPrints) {
  const PaperResults& p = Paper();
  EXPECT_EQ(p.table1_mse.at("proposed"), 0.4876);
  EXPECT_EQ(p.table1_mse.at("gm200"), 0.6199);
  EXPECT_EQ(p.table1_mse.at("gm5"), 0.8974);
  EXPECT_EQ(p.table1_var.at("gm100"), 0.00120);
  EXPECT_EQ(p.fig8_pitch_rmse_gm_deg, 1.3573);
  EXPECT_EQ(p.fig8_pitch_rmse_proposed_deg, 0.8657);
  EXPECT_EQ(p.fig12_recovery_s, 1.8);
  EXPECT_EQ(p.fig12_speed_change_min_m_s, 0.8);
  EXPECT_EQ(p.fig12_pitch_shift_min_rad, 0.2);
  EXPECT_THAT([] { LoadPaperResults("/nonexistent.yaml"); }, testing::ThrowsMessage<InputError>(testing::HasSubstr("cannot be read")));
}

Metrics Fig5(double corr, double lag) {
  Metrics m;
  m.SetText("observers", "proposed");
  m.Set("amplitude", 10.0);
  m.Set("fell", 0);
  m.Set("corr_proposed", corr);
  m.Set("lag_s_proposed", lag);
  m.Set("rmse_proposed", 4.1);
  m.Set("rmse_maf_proposed", 0.15);
  return m;
}

TEST(PaperSections, Fig5HoldsOnlyForACloseAndTimelyEstimate) {
  EXPECT_EQ(Fig5Section(Fig5(0.99, 0.2), Fig5(0.99, 0.2), Paper()).verdict(), Verdict::kHolds);
  EXPECT_EQ(Fig5Section(Fig5(0.85, 0.2), Fig5(0.99, 0.2), Paper()).verdict(), Verdict::kDoesNotHold);
  EXPECT_EQ(Fig5Section(Fig5(0.99, 0.2), Fig5(0.99, 0.3), Paper()).verdict(), Verdict::kDoesNotHold);
}

Metrics Fig6(double ratio_01, double noise_proposed) {
  Metrics m;
  m.SetText("observers", "proposed,gm100,gm10,gm1,gm0.1");
  const std::vector<std::pair<std::string, double>> ratio = {{"gm100", 1.0}, {"gm10", 1.0}, {"gm1", 0.9}, {"gm0.1", ratio_01}};
  for (const auto& [n, r] : ratio) m.Set("amplitude_ratio_" + n, r), m.Set("noise_rms_" + n, 0.3 / (1 + 10 * (1 - r))), m.Set("rmse_" + n, 1);
  m.Set("amplitude_ratio_proposed", 0.94), m.Set("noise_rms_proposed", noise_proposed), m.Set("rmse_proposed", 1);
  return m;
}

TEST(PaperSections, Fig6NeedsAttenuationAndLessNoiseThanTheFastGmObservers) {
  EXPECT_EQ(Fig6Section(Fig6(0.2, 0.01), Paper()).verdict(), Verdict::kHolds);
  EXPECT_EQ(Fig6Section(Fig6(0.8, 0.01), Paper()).rows[0].verdict, Verdict::kDoesNotHold);  // no attenuation
  EXPECT_EQ(Fig6Section(Fig6(0.2, 0.5), Paper()).rows[1].verdict, Verdict::kDoesNotHold);   // noisier than GM
}

Metrics Table1Half(int first_seed, double proposed, double gm5) {
  Metrics m;
  m.SetText("observers", "proposed,gm200,gm5");
  for (int s = first_seed; s < first_seed + 5; ++s) {
    m.Set("mse_proposed_seed" + std::to_string(s), proposed + 0.01 * s);
    m.Set("mse_gm200_seed" + std::to_string(s), 10.0);
    m.Set("mse_gm5_seed" + std::to_string(s), gm5);
  }
  return m;
}

TEST(PaperSections, Table1OrderingAndMagnitudeAreSeparateRows) {
  // Close to the paper's 0.4876 and lowest: holds.
  const Section close = Table1Section({Table1Half(1, 0.45, 0.9), Table1Half(6, 0.45, 0.9)}, Paper());
  EXPECT_EQ(close.verdict(), Verdict::kHolds);
  EXPECT_THAT(close.table_md, testing::HasSubstr("| proposed | 0.4876 |"));
  // Lowest but three times the paper's: ordering only.
  EXPECT_EQ(Table1Section({Table1Half(1, 1.5, 40), Table1Half(6, 1.5, 40)}, Paper()).verdict(), Verdict::kOrderingOnly);
  // A GM observer lower: does not hold.
  EXPECT_EQ(Table1Section({Table1Half(1, 1.5, 0.9), Table1Half(6, 1.5, 0.9)}, Paper()).verdict(), Verdict::kDoesNotHold);
}

Metrics Load(double off, double gm, double proposed, bool fell_off, bool fell_proposed = false) {
  Metrics m;
  m.SetText("variants", "off,gm10,proposed");
  for (const auto& [v, p, f] : std::vector<std::tuple<std::string, double, bool>>{
           {"off", off, fell_off}, {"gm10", gm, false}, {"proposed", proposed, fell_proposed}}) {
    m.Set("pitch_rms_deg_" + v, p), m.Set("roll_rms_deg_" + v, 0.1), m.Set("fell_" + v, f), m.Set("fall_time_s_" + v, f ? 7.0 : -1.0);
    for (const char* a : {"f_x", "f_y", "f_z", "tau_x", "tau_y", "tau_z"})
      m.Set(std::string("estimate_rmse_") + a + "_" + v, 1.0), m.Set(std::string("true_mean_") + a + "_" + v, -2.0);
  }
  return m;
}

TEST(PaperSections, DragComparesOrderingAndSizeWithThePapersPitchRms) {
  EXPECT_EQ(DragSection(Load(2.0, 1.3, 0.9, false), Paper()).verdict(), Verdict::kHolds);
  EXPECT_EQ(DragSection(Load(2.0, 0.3, 0.2, false), Paper()).verdict(), Verdict::kOrderingOnly);
  EXPECT_EQ(DragSection(Load(2.0, 0.9, 1.3, false), Paper()).verdict(), Verdict::kDoesNotHold);
}

TEST(PaperSections, BoxHoldsOnlyWhenTheUncompensatedRobotFalls) {
  EXPECT_EQ(BoxSection(Load(3.0, 1.0, 1.0, true), Paper()).verdict(), Verdict::kHolds);
  const Section s = BoxSection(Load(0.12, 0.13, 0.13, false), Paper());
  EXPECT_EQ(s.verdict(), Verdict::kDoesNotHold);
  ASSERT_FALSE(s.reasons.empty());
  EXPECT_THAT(s.reasons[0], testing::HasSubstr("without compensation"));
  EXPECT_EQ(BoxSection(Load(3.0, 1.0, 1.0, true, true), Paper()).rows[1].verdict, Verdict::kDoesNotHold);
}

Metrics Push(double dv, double shift, double recovery) {
  Metrics m;
  m.Set("fell", 0), m.Set("impulse_n_s", 7.5), m.Set("peak_speed_change_m_s", dv), m.Set("pitch_shift_rad", shift),
      m.Set("recovery_s", recovery);
  return m;
}

TEST(PaperSections, PushRowsFollowThePapersThresholds) {
  EXPECT_EQ(PushSection(Push(0.9, 0.25, 1.5), Paper()).verdict(), Verdict::kHolds);
  EXPECT_EQ(PushSection(Push(0.7, 0.25, 1.5), Paper()).rows[0].verdict, Verdict::kDoesNotHold);
  EXPECT_EQ(PushSection(Push(0.9, 0.1, 1.5), Paper()).rows[1].verdict, Verdict::kDoesNotHold);
  EXPECT_EQ(PushSection(Push(0.9, 0.25, 2.4), Paper()).rows[2].verdict, Verdict::kDoesNotHold);
  EXPECT_EQ(PushSection(Push(0.9, 0.25, -1.0), Paper()).rows[2].verdict, Verdict::kDoesNotHold);
}

std::string PushMap(const std::string& name, const std::vector<std::string>& rows) {
  const std::string dir = testing::TempDir() + "/" + name;
  std::filesystem::create_directories(dir);
  std::ofstream csv(dir + "/envelope.csv");
  csv << "direction_deg,phase,max_impulse_survived_ns,max_impulse_recovered_ns\n";
  for (const auto& r : rows) csv << r << "\n";
  std::ofstream(dir + "/envelope.md") << "Envelope\n\n| direction (deg) | phase 0 | min |\n|---|---|---|\n| 0 | 8 (8) | 8 |\n";
  return dir;
}

TEST(PaperSections, PushMapHoldsWhenEveryPhaseRecoversFromThePapersImpulse) {
  // m 0.8 m/s = 6.88 N s: 8 N s recovered at both phases holds; 6 N s at one phase does not.
  const Section ok = PushMapSection(PushMap("pm_ok", {"0,0,8,8", "0,0.5,10,8", "90,0,4,4"}), "runs/pm", Paper());
  EXPECT_EQ(ok.verdict(), Verdict::kHolds);
  EXPECT_THAT(ok.rows[0].ours, testing::HasSubstr("2 phases: 8.0 N s"));
  EXPECT_THAT(ok.table_md, testing::StartsWith("| direction (deg)"));
  EXPECT_EQ(PushMapSection(PushMap("pm_low", {"0,0,8,8", "0,0.5,10,6"}), "runs/pm", Paper()).verdict(), Verdict::kDoesNotHold);
  EXPECT_THROW(PushMapSection(testing::TempDir() + "/nonexistent", "x", Paper()), InputError);
}

}  // namespace
}  // namespace braver
