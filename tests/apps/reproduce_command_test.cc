// `braver reproduce --quick` end to end: every part runs as its own process through the pool,
// and the report has every section, with numbers in every row and verdicts from the rules.
#include "apps/reproduce_command.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "reports/experiment_registry.h"
#include "reports/paper_sections.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

std::string Read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(Reproduce, QuickRunWritesEverySectionWithNumbersAndComputedVerdicts) {
  // ctest runs in the build folder; the pool starts the real program.
  ASSERT_TRUE(std::filesystem::exists("apps/braver")) << "run from the build folder (ctest does)";
  setenv("BRAVER_PROGRAM", (std::filesystem::current_path() / "apps/braver").c_str(), 1);
  const std::string out = testing::TempDir() + "/reproduce_quick";
  std::filesystem::remove_all(out);
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const int rc = ReproduceCommand({"--quick", "--jobs", "2", "--out", out});
  const std::string stdout_text = testing::internal::GetCapturedStdout();
  const std::string progress = testing::internal::GetCapturedStderr();
  ASSERT_EQ(rc, 0) << progress;
  EXPECT_THAT(progress, testing::HasSubstr("8/8"));
  // The quick push map: 2 directions x 2 impulses x 1 phase, each walk a point of the sweep.
  EXPECT_THAT(Read(out + "/runs/push-map/stderr.txt"), testing::HasSubstr("4/4"));
  EXPECT_TRUE(std::filesystem::exists(out + "/runs/push-map/envelope.csv"));  // the sweep pool's progress line
  const std::string md = Read(out + "/report.md"), html = Read(out + "/report.html");
  for (const char* title : {"Fig. 5", "Fig. 6", "Table I", "Fig. 8", "Fig. 10", "Fig. 12", "push-recovery envelope"}) {
    EXPECT_THAT(md, testing::HasSubstr(title));
    EXPECT_THAT(html, testing::HasSubstr(title));
  }
  EXPECT_THAT(html, testing::HasSubstr("data:image/png;base64,"));
  // Every summary row names a number of ours and one of the three verdicts.
  std::istringstream rows(md.substr(md.find("## Summary"), md.find("\n## ", md.find("## Summary") + 1) - md.find("## Summary")));
  int n = 0;
  const std::regex row(R"(^\| (fig5|fig6|table1|fig8|fig10|fig12|pushmap) \|.*\| [^|]*[0-9][^|]* \| (holds|holds in ordering only|does not hold) \|$)");
  for (std::string line; std::getline(rows, line);)
    if (line.rfind("| fig", 0) == 0 || line.rfind("| table", 0) == 0 || line.rfind("| pushmap", 0) == 0) {
      ++n;
      EXPECT_TRUE(std::regex_match(line, row)) << line;
    }
  EXPECT_GE(n, 14);
  // A --push-map folder without an envelope is refused before anything runs.
  testing::internal::CaptureStderr();
  EXPECT_THROW(ReproduceCommand({"--quick", "--out", out + "/again", "--push-map", out}), InputError);
  testing::internal::GetCapturedStderr();
  // The verdicts are those the rules give for the measured numbers, read back from the parts.
  auto sections = Experiments().Sections(out + "/runs", LoadPaperResults());
  sections.push_back(PushMapSection(out + "/runs/push-map", "runs/push-map", LoadPaperResults()));
  for (const auto& s : sections)
    for (const auto& r : s.rows) EXPECT_THAT(md, testing::HasSubstr("| " + r.ours + " | " + ToString(r.verdict) + " |"));
}

// A toy experiment added in one call runs in `reproduce --only toy --jobs 1` (in this process,
// where it was registered) and its section, computed by its own rule from its part's metrics,
// is in the report; unknown experiments are refused before anything runs.
TEST(Reproduce, AToyExperimentAddedInOneCallIsInTheReport) {
  if (!Experiments().Find("toy")) {
    Experiments().Add({.name = "toy",
                       .summary = "a 1 s walk at 0.1 m/s (a test's toy)",
                       .parts = {{"toy-walk", [](const std::string& out, const PartOptions&) {
                                    Metrics m;
                                    m.Set("speed_m_s", 0.1);
                                    m.WriteJson(out + "/metrics.json");
                                  }}},
                       .section = [](const std::vector<Metrics>& m, const PaperResults&) {
                         Section s;
                         s.id = "toy";
                         s.title = "Toy: the commanded speed";
                         char ours[32];
                         std::snprintf(ours, sizeof ours, "%.1f m/s", m[0].Get("speed_m_s"));
                         s.rows.push_back({"the speed is written", "0.1 m/s", ours, Verdict::kHolds});
                         return s;
                       }});
  }
  const std::string out = testing::TempDir() + "/reproduce_toy";
  std::filesystem::remove_all(out);
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const int rc = ReproduceCommand({"--only", "toy", "--jobs", "1", "--out", out});
  testing::internal::GetCapturedStdout();
  const std::string err = testing::internal::GetCapturedStderr();
  ASSERT_EQ(rc, 0) << err;
  EXPECT_THAT(err, testing::HasSubstr("reproduce: part toy-walk (1/1)"));
  const std::string md = Read(out + "/report.md");
  EXPECT_THAT(md, testing::HasSubstr("Toy: the commanded speed"));
  EXPECT_THAT(md, testing::HasSubstr("| 0.1 m/s | holds |"));
  EXPECT_THAT(md, testing::Not(testing::HasSubstr("Fig. 5")));
  testing::internal::CaptureStderr();
  EXPECT_THROW(ReproduceCommand({"--only", "fig99", "--out", out}), InputError);
  testing::internal::GetCapturedStderr();
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace braver
