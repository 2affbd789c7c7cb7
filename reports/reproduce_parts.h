#pragma once
// The paper's experiments (Sec. IV and V) as parts of the reproduction, each a function of its
// own output folder, so that the report can run them in process or as separate processes through
// a pool (`braver reproduce-part NAME --out DIR/runs/NAME`); the experiment registry
// (paper_experiments.h) names them. A part runs its walks, writes their logs (log.csv,
// summary.json) and DIR/metrics.json with its figures:
//   fig5-force, fig5-torque  Sec. IV-A, Fig. 5: a 10 N lateral force / 2.5 N m roll sine (T = 2 s)
//                            at 0.05 m/s; RMSE of each observer against the truth and against the
//                            truth through eq. 18's moving average; best delay and correlation.
//   fig6                     Sec. IV-B, Fig. 6: the roll sine, no sensor noise, the proposed
//                            estimator beside GM observers at 100, 10, 5, 1, 0.1 Hz; per observer
//                            the fitted sine amplitude over the true one (attenuation) and the RMS
//                            of what the sine does not explain (interaction noise).
//   table1-a, table1-b       Sec. IV-C, Table I, Fig. 7: the roll sine under eq. 32 gyro noise
//                            (1 rad/s), seeds 1-5 and 6-10; per run and observer the MSE (eq. 33).
//   drag, box                Sec. V-A/B, Figs. 8 and 10: compensation off, GM (10 Hz), proposed;
//                            pitch/roll RMS, falls, estimate RMSE.
//   push                     Sec. V-C, Fig. 12: a 75 N, 0.1 s forward push at 5 s while walking
//                            (quick: a shorter walk after it);
//                            peak speed change, pitch shift, recovery time.
// Quick mode: shorter walks and fewer seeds, for a check of the whole pipeline in seconds.
#include <string>
#include <vector>

namespace braver {

struct PartOptions {
  bool quick = false;
  // Further observers run beside the paper's in every estimator comparison (e.g. an estimator
  // beyond the paper), as `--observers` names.
  std::vector<std::string> extra_observers;
};

// The roll sine of Figs. 5-7: 2.5 N m about x, period 2 s.
inline constexpr const char* kRollSinePart = "torque:x:sine:amp=2.5:period=2";

// fig5-force, fig5-torque: the sine `disturbance` at 0.05 m/s.
void RunFig5Part(const std::string& disturbance, const std::string& out, const PartOptions& options);
void RunFig6Part(const std::string& out, const PartOptions& options);
// table1-a (first_seed 1), table1-b (6): five seeded runs each.
void RunTable1Part(int first_seed, const std::string& out, const PartOptions& options);
// drag ("cart", 0.1 m/s), box ("box", 0.05 m/s).
void RunLoadPart(const std::string& load, double speed, const std::string& out, const PartOptions& options);
void RunPushPart(const std::string& out, const PartOptions& options);

}  // namespace braver
