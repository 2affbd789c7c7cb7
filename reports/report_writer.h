#pragma once
// The reproduction report: DIR/report.md (tables and verdicts, for a README or a PR) and
// DIR/report.html (self-contained: the same, with each section's plot embedded as a PNG data URL
// and links to the run folders and their replay pages where they exist).
#include <string>
#include <vector>

#include "reports/section.h"

namespace braver {

struct ReportHeader {
  std::string commit, date, machine;
  double wall_time_s = 0.0;
  bool quick = false;
  int jobs = 1;
};

// The summary table (markdown): one line per row of every section: claim, paper, ours, verdict.
std::string SummaryTable(const std::vector<Section>& sections);
std::string ReportMarkdown(const ReportHeader& header, const std::vector<Section>& sections);
// figures_dir holds each section's `figure` file (missing ones are named in the page).
std::string ReportHtml(const ReportHeader& header, const std::vector<Section>& sections, const std::string& report_dir,
                       const std::string& figures_dir);

}  // namespace braver
