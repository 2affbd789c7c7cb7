#pragma once
// PaperResults: the figures the paper reports (Sec. IV-V), read from reports/paper_results.yaml
// (a copy of the transcription in shared/paper/results.yaml), for the reproduction report.
#include <map>
#include <string>

namespace braver {

struct PaperResults {
  std::string fig5_claim, fig6_claim, table1_claim, fig10_claim;
  // Table I: mean MSE and its variance over 10 runs, keyed "gm200", ..., "gm5", "proposed";
  // units (N m)^2 and (N m)^4 (the roll-torque channel).
  std::map<std::string, double> table1_mse, table1_var;
  double fig8_pitch_rmse_gm_deg = 0.0, fig8_pitch_rmse_proposed_deg = 0.0;
  double fig10_load_kg = 0.0, fig10_duration_s = 0.0;
  double fig12_pitch_shift_min_rad = 0.0, fig12_speed_change_min_m_s = 0.0, fig12_recovery_s = 0.0;
};

// From `path` (default: DataPath("reports/paper_results.yaml")); InputError naming the file and
// the missing key otherwise.
PaperResults LoadPaperResults(const std::string& path = "");

}  // namespace braver
