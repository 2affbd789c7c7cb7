#pragma once
// `braver reproduce --out DIR [--jobs N] [--quick]`: every experiment of the paper's Sec. IV and
// V (reports/reproduce_parts.h), each part a `braver reproduce-part NAME` process run through a
// pool of N at a time with progress on stderr, then DIR/report.md and DIR/report.html (the
// paper's claims, its figures beside ours, computed verdicts, plots in the paper's layouts).
// Exit 0 when the report was written (whatever the verdicts), 1 when a part failed.
#include <string>
#include <vector>

namespace braver {

int ReproduceCommand(const std::vector<std::string>& args);
// The internal per-part entry point the pool runs.
int ReproducePartCommand(const std::vector<std::string>& args);

}  // namespace braver
