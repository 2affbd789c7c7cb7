// The report's markdown and HTML: every section and row, escaped text, the plot embedded.
#include "reports/report_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace braver {
namespace {

std::vector<Section> Sections() {
  Section a;
  a.id = "fig5";
  a.title = "Fig. 5 <sines>";
  a.paper_claim = "responds";
  a.rows = {{"follows | the force", "rapid", "corr 0.99", Verdict::kHolds}};
  a.figure = "fig5.png";
  a.runs = {"runs/fig5"};
  Section b;
  b.id = "fig10";
  b.title = "Fig. 10";
  b.rows = {{"falls without compensation", "falls", "walks", Verdict::kDoesNotHold},
            {"walks with it", "walks", "walks", Verdict::kHolds}};
  b.table_md = "| a | b |\n|---|---|\n| 1 | 2 |\n";
  b.reasons = {"carried without compensation"};
  return {a, b};
}

TEST(ReportWriter, MarkdownHasTheSummaryEverySectionAndTheWorstVerdict) {
  ReportHeader h{"abc123", "2026-12-15 01:00 UTC", "host, 2 cores", 42.0, false, 2};
  const std::string md = ReportMarkdown(h, Sections());
  EXPECT_THAT(md, testing::HasSubstr("Commit abc123"));
  EXPECT_THAT(md, testing::HasSubstr("total wall time 42.0 s"));
  EXPECT_THAT(md, testing::HasSubstr("| fig5 | follows / the force | rapid | corr 0.99 | holds |"));
  EXPECT_THAT(md, testing::HasSubstr("## Fig. 10\n\nThe paper: \"\"\n\nVerdict: **does not hold**"));
  EXPECT_THAT(md, testing::HasSubstr("- carried without compensation"));
}

TEST(ReportWriter, HtmlEscapesEmbedsThePlotAndNamesAMissingOne) {
  const std::string dir = testing::TempDir() + "/report_writer";
  std::filesystem::create_directories(dir + "/figures");
  std::ofstream(dir + "/figures/fig5.png", std::ios::binary) << "PNG!";  // base64 "UE5HIQ=="
  ReportHeader h{"abc123", "today", "host", 1.0, true, 1};
  auto sections = Sections();
  std::string html = ReportHtml(h, sections, dir, dir + "/figures");
  EXPECT_THAT(html, testing::HasSubstr("Fig. 5 &lt;sines&gt;"));
  EXPECT_THAT(html, testing::HasSubstr("data:image/png;base64,UE5HIQ=="));
  EXPECT_THAT(html, testing::HasSubstr("QUICK MODE"));
  EXPECT_THAT(html, testing::HasSubstr("<td>1</td><td>2</td>"));
  sections[1].figure = "fig10.png";
  html = ReportHtml(h, sections, dir, dir + "/figures");
  EXPECT_THAT(html, testing::HasSubstr("The plot fig10.png is missing"));
}

}  // namespace
}  // namespace braver
