#include "reports/paper_sections.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

std::string Fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::vector<std::string> Split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string x; std::getline(ss, x, ',');)
    if (!x.empty()) out.push_back(x);
  return out;
}

// "gm10" -> 10 Hz; "gm0.1" -> 0.1; other names -> -1.
double Cutoff(const std::string& name) {
  if (name.rfind("gm", 0) != 0) return -1.0;
  try {
    return std::stod(name.substr(2));
  } catch (...) {
    return -1.0;
  }
}

// The observers of a part that are neither the paper's proposed estimator nor a GM observer.
std::vector<std::string> Beyond(const Metrics& m) {
  std::vector<std::string> out;
  for (const auto& n : Split(m.Text("observers")))
    if (n != "proposed" && Cutoff(n) < 0) out.push_back(n);
  return out;
}

ReportRow Fig5Row(const Metrics& m, const std::string& what, const std::string& unit) {
  ReportRow r;
  const double amp = m.Get("amplitude"), corr = m.Get("corr_proposed"), lag = m.Get("lag_s_proposed");
  r.claim = "the estimate follows the " + what;
  r.paper = "\"rapidly responding\" (qualitative, Fig. 5)";
  r.ours = "correlation " + Fmt("%.3f", corr) + " at a delay of " + Fmt("%.3f", lag) + " s; RMSE " +
           Fmt("%.2f", m.Get("rmse_proposed")) + " " + unit + " (" + Fmt("%.0f", 100 * m.Get("rmse_proposed") / amp) +
           " % of the amplitude)";
  r.verdict = corr >= 0.9 && lag <= 0.25 && !m.Get("fell") ? Verdict::kHolds : Verdict::kDoesNotHold;
  return r;
}

}  // namespace

Section Fig5Section(const Metrics& force, const Metrics& torque, const PaperResults& paper) {
  Section s;
  s.id = "fig5";
  s.title = "Sec. IV-A, Fig. 5: estimating a sine force and a sine roll torque";
  s.paper_claim = paper.fig5_claim;
  s.rows.push_back(Fig5Row(force, "10 N lateral sine force (T = 2 s)", "N"));
  s.rows.push_back(Fig5Row(torque, "2.5 N m roll sine torque (T = 2 s)", "N m"));
  s.figure = "fig5.png";
  s.runs = {"runs/fig5-force", "runs/fig5-torque"};
  for (const auto* m : {&force, &torque}) {
    const std::string unit = m == &force ? "N" : "N m";
    s.reasons.push_back("The error against the truth is the moving average's lag floor (eq. 18, 0.4 s window): against the "
                        "truth through the same average the proposed estimate's RMSE is " +
                        Fmt("%.3f", m->Get("rmse_maf_proposed")) + " " + unit + " instead of " +
                        Fmt("%.2f", m->Get("rmse_proposed")) + " " + unit + ".");
    for (const auto& n : Beyond(*m))
      s.reasons.push_back("Beyond the paper: " + n + " has an RMSE of " + Fmt("%.2f", m->Get("rmse_" + n)) + " " + unit +
                          " against the truth (delay " + Fmt("%.3f", m->Get("lag_s_" + n)) + " s).");
  }
  return s;
}

Section Fig6Section(const Metrics& m, const PaperResults& paper) {
  Section s;
  s.id = "fig6";
  s.title = "Sec. IV-B, Fig. 6: the moving average against first-order filters (roll sine, no sensor noise)";
  s.paper_claim = paper.fig6_claim;
  s.figure = "fig6.png";
  s.runs = {"runs/fig6"};
  std::vector<std::pair<double, std::string>> gm;
  for (const auto& n : Split(m.Text("observers")))
    if (Cutoff(n) > 0) gm.push_back({Cutoff(n), n});
  std::sort(gm.rbegin(), gm.rend());  // highest cut-off first
  if (gm.empty()) throw InputError("fig6 metrics list no GM observer");
  ReportRow att;
  att.claim = "the GM estimate is attenuated more as its cut-off falls";
  att.paper = "significant amplitude attenuation at low cut-offs";
  bool monotone = true;
  for (size_t k = 0; k < gm.size(); ++k) {
    const double ratio = m.Get("amplitude_ratio_" + gm[k].second);
    att.ours += (k ? ", " : "amplitude / true: ") + Fmt("%g Hz ", gm[k].first) + Fmt("%.2f", ratio);
    if (k > 0 && ratio > m.Get("amplitude_ratio_" + gm[k - 1].second) + 0.02) monotone = false;
  }
  const double lowest = m.Get("amplitude_ratio_" + gm.back().second);
  att.verdict = monotone && lowest <= 0.5 ? Verdict::kHolds : Verdict::kDoesNotHold;
  s.rows.push_back(att);
  ReportRow noise;
  noise.claim = "first-order filters fail to remove the interaction noise; the moving average removes it";
  noise.paper = "Fig. 6 (a)-(e) noisy, (f) clean";
  const double own = m.Get("noise_rms_proposed");
  bool below = true;
  noise.ours = "noise RMS (N m): proposed " + Fmt("%.3f", own);
  for (const auto& [c, n] : gm) {
    noise.ours += Fmt(", %g Hz ", c) + Fmt("%.3f", m.Get("noise_rms_" + n));
    if (c >= 1.0 && !(own < m.Get("noise_rms_" + n))) below = false;
  }
  noise.verdict = below ? Verdict::kHolds : Verdict::kDoesNotHold;
  s.rows.push_back(noise);
  s.reasons.push_back("The proposed estimate's amplitude ratio is " + Fmt("%.2f", m.Get("amplitude_ratio_proposed")) +
                      ": the 0.4 s moving average alone passes sin(pi 0.4 / 2) / (pi 0.4 / 2) = 0.94 of a 0.5 Hz sine; "
                      "its RMSE against the truth (" + Fmt("%.3f", m.Get("rmse_proposed")) +
                      " N m) is mostly the 0.2 s delay.");
  for (const auto& n : Beyond(m))
    s.reasons.push_back("Beyond the paper: " + n + " passes " + Fmt("%.2f", m.Get("amplitude_ratio_" + n)) +
                        " of the amplitude with a noise RMS of " + Fmt("%.3f", m.Get("noise_rms_" + n)) + " N m (RMSE " +
                        Fmt("%.3f", m.Get("rmse_" + n)) + " N m).");
  return s;
}

Section Table1Section(const std::vector<Metrics>& parts, const PaperResults& paper) {
  Section s;
  s.id = "table1";
  s.title = "Sec. IV-C, Fig. 7, Table I: the observers under eq. 32 gyro noise";
  s.paper_claim = paper.table1_claim;
  s.figure = "fig7.png";
  s.runs = {"runs/table1-a"};
  if (parts.empty()) throw InputError("table1: no metrics");
  const std::vector<std::string> names = Split(parts.front().Text("observers"));
  std::map<std::string, std::vector<double>> mse;
  for (const auto& p : parts)
    for (const auto& [k, v] : p.numbers())
      for (const auto& n : names)
        if (k.rfind("mse_" + n + "_seed", 0) == 0) mse[n].push_back(v);
  std::map<std::string, double> mean, var;
  for (const auto& n : names) {
    const auto& v = mse[n];
    if (v.empty()) throw InputError("table1: no MSE of observer '" + n + "'");
    for (double x : v) mean[n] += x / v.size();
    for (double x : v) var[n] += (x - mean[n]) * (x - mean[n]) / v.size();
  }
  std::ostringstream t;
  t << "| observer | paper MSE (N m)^2 | paper Var | ours MSE (N m)^2 | ours Var | runs |\n|---|---|---|---|---|---|\n";
  for (const auto& n : names) {
    const bool in_paper = paper.table1_mse.count(n) > 0;
    t << "| " << n << " | " << (in_paper ? Fmt("%.4f", paper.table1_mse.at(n)) : "-") << " | "
      << (in_paper ? Fmt("%.5f", paper.table1_var.at(n)) : "-") << " | " << Fmt("%.4g", mean[n]) << " | "
      << Fmt("%.3g", var[n]) << " | " << mse[n].size() << " |\n";
  }
  s.table_md = t.str();
  // Ordering among the paper's own observers (those of Table I).
  std::string best;
  for (const auto& n : names)
    if ((n == "proposed" || Cutoff(n) > 0) && (best.empty() || mean[n] < mean[best])) best = n;
  ReportRow order;
  order.claim = "the proposed estimator has the lowest MSE";
  order.paper = "proposed 0.4876 < every GM (0.5450-0.8974)";
  order.ours = "lowest: " + best + " (" + Fmt("%.4g", mean[best]) + "); proposed " + Fmt("%.4g", mean["proposed"]);
  order.verdict = best == "proposed" ? Verdict::kHolds : Verdict::kDoesNotHold;
  s.rows.push_back(order);
  ReportRow mag;
  const double p = paper.table1_mse.count("proposed") ? paper.table1_mse.at("proposed") : 0.0;
  mag.claim = "the proposed estimator's MSE";
  mag.paper = Fmt("%.4f", p) + " (N m)^2";
  mag.ours = Fmt("%.4g", mean["proposed"]) + " (N m)^2 (" + Fmt("%.2f", mean["proposed"] / p) + " x the paper's)";
  mag.verdict = mean["proposed"] <= 2 * p && mean["proposed"] >= p / 2 ? Verdict::kHolds : Verdict::kOrderingOnly;
  s.rows.push_back(mag);
  std::vector<std::pair<double, std::string>> gm;
  for (const auto& n : names)
    if (Cutoff(n) > 0) gm.push_back({Cutoff(n), n});
  std::sort(gm.begin(), gm.end());
  if (gm.size() >= 2)
    s.reasons.push_back("The GM observers' noise gain grows with the cut-off under eq. 32's 1 rad/s gyro noise: MSE " +
                        Fmt("%.4g", mean[gm.front().second]) + Fmt(" at %g Hz", gm.front().first) + " to " +
                        Fmt("%.4g", mean[gm.back().second]) + Fmt(" at %g Hz", gm.back().first) +
                        " (the paper's stay within 0.55-0.90, which suggests a far smaller effective gyro noise there).");
  for (const auto& n : names)
    if (n != "proposed" && Cutoff(n) < 0)
      s.reasons.push_back("Beyond the paper: " + n + " has a mean MSE of " + Fmt("%.4g", mean[n]) + " (N m)^2 (" +
                          Fmt("%.2f", mean[n] / mean["proposed"]) + " x the proposed estimator's).");
  return s;
}

namespace {

Section LoadSection(const Metrics& m, const std::string& id, const std::string& title, const std::string& claim) {
  Section s;
  s.id = id;
  s.title = title;
  s.paper_claim = claim;
  s.figure = id + ".png";
  for (const auto& v : Split(m.Text("variants"))) s.runs.push_back("runs/" + (id == "fig8" ? std::string("drag") : "box") + "/" + v);
  std::ostringstream t;
  t << "| compensation | fell | pitch RMS (deg) | roll RMS (deg) | estimate RMSE f x, y, z (N) | estimate RMSE tau x, y, z (N m) |\n"
       "|---|---|---|---|---|---|\n";
  for (const auto& v : Split(m.Text("variants"))) {
    t << "| " << v << " | " << (m.Get("fell_" + v) ? "yes" : "no") << " | " << Fmt("%.3f", m.Get("pitch_rms_deg_" + v))
      << " | " << Fmt("%.3f", m.Get("roll_rms_deg_" + v)) << " | ";
    for (const char* a : {"f_x", "f_y", "f_z"}) t << Fmt("%.2f ", m.Get(std::string("estimate_rmse_") + a + "_" + v));
    t << "| ";
    for (const char* a : {"tau_x", "tau_y", "tau_z"}) t << Fmt("%.3f ", m.Get(std::string("estimate_rmse_") + a + "_" + v));
    t << "|\n";
  }
  s.table_md = t.str();
  return s;
}

std::string GmName(const Metrics& m) {
  for (const auto& v : Split(m.Text("variants")))
    if (Cutoff(v) > 0) return v;
  throw InputError("load metrics list no GM variant");
}

}  // namespace

Section DragSection(const Metrics& m, const PaperResults& paper) {
  Section s = LoadSection(m, "fig8", "Sec. V-A, Fig. 8: dragging a 7 kg load",
                          "the proposed estimator reduces the pitch fluctuation against the GM observer at the same cut-off");
  const std::string gm = GmName(m);
  const double ours_gm = m.Get("pitch_rms_deg_" + gm), ours_p = m.Get("pitch_rms_deg_proposed");
  const double pg = paper.fig8_pitch_rmse_gm_deg, pp = paper.fig8_pitch_rmse_proposed_deg;
  ReportRow order;
  order.claim = "pitch RMS with the proposed estimator below that with the GM observer";
  order.paper = Fmt("%.4f", pp) + " deg < " + Fmt("%.4f", pg) + " deg";
  order.ours = Fmt("%.4f", ours_p) + " deg vs " + Fmt("%.4f", ours_gm) + " deg (off: " +
               Fmt("%.4f", m.Get("pitch_rms_deg_off")) + " deg)";
  order.verdict = ours_p < ours_gm && !m.Get("fell_proposed") ? Verdict::kHolds : Verdict::kDoesNotHold;
  s.rows.push_back(order);
  ReportRow mag;
  mag.claim = "the pitch RMS figures";
  mag.paper = "GM " + Fmt("%.4f", pg) + " deg, proposed " + Fmt("%.4f", pp) + " deg";
  mag.ours = "GM " + Fmt("%.4f", ours_gm) + " deg, proposed " + Fmt("%.4f", ours_p) + " deg";
  const bool close = std::abs(ours_gm - pg) <= 0.5 * pg && std::abs(ours_p - pp) <= 0.5 * pp;
  mag.verdict = close ? Verdict::kHolds : Verdict::kOrderingOnly;
  s.rows.push_back(mag);
  for (const auto& v : Split(m.Text("variants")))
    if (v != "off" && v != "proposed" && Cutoff(v) < 0)
      s.reasons.push_back("Beyond the paper: compensation by " + v + " gives a pitch RMS of " +
                          Fmt("%.4f", m.Get("pitch_rms_deg_" + v)) + " deg" + (m.Get("fell_" + v) ? " and falls" : "") + ".");
  if (!close)
    s.reasons.push_back("The simulated cart's pull is the rope's tension on a cart with a fixed friction coefficient "
                        "(true mean f_x " + Fmt("%.2f", m.Get("true_mean_f_x_proposed")) + " N, tau_y " +
                        Fmt("%.3f", m.Get("true_mean_tau_y_proposed")) + " N m after 3 s); with it the pitch RMS is " +
                        Fmt("%.3f", ours_gm) + " / " + Fmt("%.3f", ours_p) + " deg (GM / proposed) against " +
                        Fmt("%.3f", pg) + " / " + Fmt("%.3f", pp) + " deg on the paper's hardware.");
  return s;
}

Section BoxSection(const Metrics& m, const PaperResults& paper) {
  Section s = LoadSection(m, "fig10", "Sec. V-B, Fig. 10: a 2 kg box on the head for 10 s", paper.fig10_claim);
  ReportRow off;
  off.claim = "without compensation the robot loses its balance";
  off.paper = "falls (Supplementary Video)";
  off.ours = m.Get("fell_off") ? "falls at " + Fmt("%.2f", m.Get("fall_time_s_off")) + " s" : "walks on (pitch RMS " + Fmt("%.3f", m.Get("pitch_rms_deg_off")) + " deg)";
  off.verdict = m.Get("fell_off") ? Verdict::kHolds : Verdict::kDoesNotHold;
  s.rows.push_back(off);
  ReportRow on;
  on.claim = "with the proposed compensation it carries the box";
  on.paper = "walks";
  on.ours = m.Get("fell_proposed") ? "falls" : "walks (pitch RMS " + Fmt("%.3f", m.Get("pitch_rms_deg_proposed")) + " deg)";
  on.verdict = m.Get("fell_proposed") ? Verdict::kDoesNotHold : Verdict::kHolds;
  s.rows.push_back(on);
  for (const auto& v : Split(m.Text("variants")))
    if (v != "off" && v != "proposed" && Cutoff(v) < 0)
      s.reasons.push_back("Beyond the paper: compensation by " + v + " gives a pitch RMS of " +
                          Fmt("%.4f", m.Get("pitch_rms_deg_" + v)) + " deg" + (m.Get("fell_" + v) ? " and falls" : "") + ".");
  if (!m.Get("fell_off"))
    s.reasons.push_back("Our controller carries the " + Fmt("%.0f", paper.fig10_load_kg) +
                        " kg box without compensation: pitch RMS off " + Fmt("%.3f", m.Get("pitch_rms_deg_off")) +
                        " deg, proposed " + Fmt("%.3f", m.Get("pitch_rms_deg_proposed")) +
                        " deg; the box's weight (true mean f_z " + Fmt("%.2f", m.Get("true_mean_f_z_off")) +
                        " N over the run) is estimated with an RMSE of " + Fmt("%.2f", m.Get("estimate_rmse_f_z_proposed")) +
                        " N. The paper's hardware robot fell without compensation.");
  return s;
}

Section PushSection(const Metrics& m, const PaperResults& paper) {
  Section s;
  s.id = "fig12";
  s.title = "Sec. V-C, Fig. 12: recovering from a forward push while walking";
  s.paper_claim = "after a push that shifts the pitch by more than 0.2 rad and the speed by more than 0.8 m/s, BRAVER "
                  "recovers its pose in about 1.8 s";
  s.figure = "fig12.png";
  s.runs = {"runs/push"};
  const double dv = m.Get("peak_speed_change_m_s"), shift = m.Get("pitch_shift_rad"), rec = m.Get("recovery_s");
  s.rows.push_back({"the push changes the speed by more than 0.8 m/s", "> " + Fmt("%.1f", paper.fig12_speed_change_min_m_s) + " m/s",
                    Fmt("%.2f", dv) + " m/s (" + Fmt("%.1f", m.Get("impulse_n_s")) + " N s)",
                    dv > paper.fig12_speed_change_min_m_s ? Verdict::kHolds : Verdict::kDoesNotHold});
  s.rows.push_back({"the push shifts the pitch by more than 0.2 rad", "> " + Fmt("%.1f", paper.fig12_pitch_shift_min_rad) + " rad",
                    Fmt("%.3f", shift) + " rad",
                    shift > paper.fig12_pitch_shift_min_rad ? Verdict::kHolds : Verdict::kDoesNotHold});
  const bool recovered = rec >= 0 && !m.Get("fell") && rec <= 1.25 * paper.fig12_recovery_s;
  s.rows.push_back({"it recovers within about 1.8 s", "~" + Fmt("%.1f", paper.fig12_recovery_s) + " s",
                    rec >= 0 ? Fmt("%.2f", rec) + " s" : std::string("not recovered"),
                    recovered ? Verdict::kHolds : Verdict::kDoesNotHold});
  if (shift <= paper.fig12_pitch_shift_min_rad)
    s.reasons.push_back("The push tilts the simulated torso by " + Fmt("%.3f", shift) +
                        " rad only: here it acts at the torso's CoM (no moment about it), so the pitch moves only "
                        "through the legs' reaction, while the speed change (" + Fmt("%.2f", dv) +
                        " m/s) is as large as the paper's.");
  return s;
}

Section PushMapSection(const std::string& dir, const std::string& relative_dir, const PaperResults& paper) {
  constexpr double kMassKg = 8.6;  // BRAVER's published mass (braver.md)
  Section s;
  s.id = "pushmap";
  s.title = "Beyond the paper: the push-recovery envelope (0.1 s pushes at every direction and gait phase)";
  s.paper_claim = "a forward push that changes the speed by more than 0.8 m/s is recovered from (Fig. 12)";
  s.figure = "envelope.png";
  s.runs = {relative_dir};
  std::ifstream csv(dir + "/envelope.csv");
  if (!csv) throw InputError("push map '" + dir + "/envelope.csv' cannot be read: run braver sweep push-map --out " + dir);
  std::string line;
  std::getline(csv, line);  // direction_deg,phase,max_impulse_survived_ns,max_impulse_recovered_ns
  double forward_min = 1e300, forward_recovered_min = 1e300, all_min = 1e300;
  int phases = 0, directions = 0;
  std::string last_direction;
  while (std::getline(csv, line)) {
    std::stringstream ss(line);
    std::string d, ph, surv, rec;
    if (!std::getline(ss, d, ',') || !std::getline(ss, ph, ',') || !std::getline(ss, surv, ',') || !std::getline(ss, rec, ','))
      throw InputError("push map '" + dir + "/envelope.csv': malformed line '" + line + "'");
    const double survived = std::atof(surv.c_str());
    if (d != last_direction) ++directions, last_direction = d;
    if (std::atof(d.c_str()) == 0.0) {
      forward_min = std::min(forward_min, survived);
      forward_recovered_min = std::min(forward_recovered_min, std::atof(rec.c_str()));
      ++phases;
    }
    all_min = std::min(all_min, survived);
  }
  if (phases == 0) throw InputError("push map '" + dir + "/envelope.csv' has no forward (0 deg) row");
  const double needed = kMassKg * paper.fig12_speed_change_min_m_s;
  s.rows.push_back({"forward pushes of the paper's size are recovered from at every gait phase",
                    "> " + Fmt("%.1f", paper.fig12_speed_change_min_m_s) + " m/s x " + Fmt("%.1f", kMassKg) + " kg = " +
                        Fmt("%.1f", needed) + " N s, recovered",
                    "largest forward impulse recovered from at every one of " + std::to_string(phases) + " phases: " +
                        Fmt("%.1f", forward_recovered_min) + " N s (survived: " + Fmt("%.1f", forward_min) + " N s)",
                    forward_recovered_min >= needed ? Verdict::kHolds : Verdict::kDoesNotHold});
  std::ifstream md(dir + "/envelope.md");
  std::stringstream text;
  text << md.rdbuf();
  const std::string t = text.str();
  const size_t table = t.find("\n|");
  if (table != std::string::npos) s.table_md = t.substr(table + 1);
  s.reasons.push_back("Over all " + std::to_string(directions) + " directions the smallest impulse a phase still survives is " +
                      Fmt("%.1f", all_min) + " N s (the map's resolution is its impulse list).");
  return s;
}

}  // namespace braver
