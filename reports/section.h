#pragma once
// One section of the reproduction report: a figure or table of the paper, the paper's claim,
// rows of (claim, the paper's figure, ours, verdict), the section's verdict (the worst of its
// rows: does not hold < holds in ordering only < holds), the measured reasons where ours
// differs, the plot in the paper's layout and the run folders behind it.
#include <string>
#include <vector>

namespace braver {

enum class Verdict { kHolds, kOrderingOnly, kDoesNotHold };
const char* ToString(Verdict v);  // "holds", "holds in ordering only", "does not hold"
Verdict Worst(Verdict a, Verdict b);

struct ReportRow {
  std::string claim, paper, ours;
  Verdict verdict = Verdict::kHolds;
};

struct Section {
  std::string id;       // fig5, fig6, table1, fig8, fig10, fig12
  std::string title;    // "Sec. IV-A, Fig. 5: ..."
  std::string paper_claim;
  std::vector<ReportRow> rows;
  std::vector<std::string> reasons;  // where ours differs, measured
  std::string table_md;              // an extra table (markdown), e.g. Table I beside Table I
  std::string figure;                // file name of the plot in the figures folder ("" if none)
  std::vector<std::string> runs;     // run folders (relative to the report) behind the section
  Verdict verdict() const;
};

}  // namespace braver
