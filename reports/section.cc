#include "reports/section.h"

namespace braver {

const char* ToString(Verdict v) {
  switch (v) {
    case Verdict::kHolds: return "holds";
    case Verdict::kOrderingOnly: return "holds in ordering only";
    case Verdict::kDoesNotHold: return "does not hold";
  }
  return "?";
}

Verdict Worst(Verdict a, Verdict b) { return static_cast<int>(a) > static_cast<int>(b) ? a : b; }

Verdict Section::verdict() const {
  Verdict v = Verdict::kHolds;
  for (const auto& r : rows) v = Worst(v, r.verdict);
  return v;
}

}  // namespace braver
