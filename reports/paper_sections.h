#pragma once
// The report's sections, each computed from the metrics its parts measured (reproduce_parts.h)
// and the paper's figures (paper_results.h). The verdicts follow from the numbers by the rules
// below, never by hand:
//   Fig. 5   holds when each estimate follows its sine: correlation >= 0.9 with the truth at a
//            delay <= 0.25 s (the moving average's own delay is 0.2 s).
//   Fig. 6   holds when the GM amplitude ratio falls as the cut-off falls (each step <= +0.02)
//            down to <= 0.5 at the lowest cut-off, and the proposed estimator's interaction
//            noise is below every GM observer's at a cut-off >= 1 Hz.
//   Table I  the ordering holds when the proposed estimator has the lowest mean MSE; the
//            magnitude when its MSE is within a factor 2 of the paper's.
//   Fig. 8   the ordering holds when the pitch RMS with the proposed estimator is below that with
//            the GM observer; the magnitude when both are within 50 % of the paper's.
//   Fig. 10  holds when the robot falls without compensation and walks with the proposed one.
//   Fig. 12  speed change > 0.8 m/s and pitch shift > 0.2 rad as in the paper; recovery within
//            1.25 x the paper's 1.8 s.
#include <string>
#include <vector>

#include "reports/metrics.h"
#include "reports/paper_results.h"
#include "reports/section.h"

namespace braver {

Section Fig5Section(const Metrics& force, const Metrics& torque, const PaperResults& paper);
Section Fig6Section(const Metrics& m, const PaperResults& paper);
// The two halves of the seeds (table1-a, table1-b) together.
Section Table1Section(const std::vector<Metrics>& parts, const PaperResults& paper);
Section DragSection(const Metrics& m, const PaperResults& paper);
Section BoxSection(const Metrics& m, const PaperResults& paper);
Section PushSection(const Metrics& m, const PaperResults& paper);

// Beyond the paper: the push-recovery envelope of `braver sweep push-map` (its folder holds
// envelope.csv, envelope.md, envelope.png). Holds when forward pushes (direction 0) of the paper's
// size, m * 0.8 m/s with m = 8.6 kg, are survived at every gait phase. InputError naming the
// file when it is missing or malformed.
Section PushMapSection(const std::string& push_map_dir, const std::string& relative_dir, const PaperResults& paper);

}  // namespace braver
