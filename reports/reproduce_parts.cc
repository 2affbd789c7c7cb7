#include "reports/reproduce_parts.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "diagrams/compensation_comparison.h"
#include "diagrams/estimate_error.h"
#include "diagrams/observer_comparison.h"
#include "diagrams/push_recovery.h"
#include "diagrams/walk_run.h"
#include "plants/disturbance_spec.h"
#include "reports/metrics.h"
#include "reports/signal_metrics.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

constexpr double kSettleS = 2.0;        // s: figures after the start-up transient
constexpr double kSinePeriodS = 2.0;    // s: the paper's Fig. 5-7 sines
constexpr int kMafWindow = 200;         // eq. 18: N dt = T = 0.4 s at 500 Hz

std::vector<std::string> WithExtras(std::vector<std::string> base, const PartOptions& o) {
  for (const auto& e : o.extra_observers)
    if (std::find(base.begin(), base.end(), e) == base.end()) base.push_back(e);
  return base;
}

void WriteRun(const WalkResult& r, const std::string& dir) {
  std::filesystem::create_directories(dir);
  r.loop.log->WriteCsv(r.log_context(), dir + "/log.csv");
  std::ofstream(dir + "/summary.json") << ToJson(r.summary);
}

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

// The estimate columns of one disturbance's channel: force:y -> f_ext_%s_y.
std::string ChannelPattern(const std::string& disturbance) {
  const DisturbanceSpec d = DisturbanceSpec::Parse(disturbance);
  return std::string(d.kind() == DisturbanceSpec::Kind::kForce ? "f_ext_" : "tau_ext_") + "%s_" + "xyz"[d.axis()];
}

}  // namespace

void RunFig5Part(const std::string& disturbance, const std::string& out, const PartOptions& o) {
  WalkOptions w;
  w.duration_s = o.quick ? 3.0 : 12.0;
  w.disturbances = DisturbanceSpec::ParseAll({disturbance});
  w.observers = WithExtras({"proposed"}, o);
  const WalkResult r = RunWalk(w);
  WriteRun(r, out);
  const LogSink& log = *r.loop.log;
  const Context& ctx = r.log_context();
  const std::string pattern = ChannelPattern(disturbance);
  const std::string truth = ObserverColumn(pattern, "true");
  Metrics m;
  m.SetText("disturbance", disturbance);
  m.SetText("observers", Join(r.loop.observer_names));
  m.SetText("channel", pattern);
  m.Set("fell", r.summary.fell);
  m.Set("amplitude", DisturbanceSpec::Parse(disturbance).amplitude());
  const auto t = log.Series(ctx, "t"), x = log.Series(ctx, truth);
  for (const auto& name : r.loop.observer_names) {
    const std::string col = ObserverColumn(pattern, name);
    m.Set("rmse_" + name, LogRmse(log, ctx, col, truth, kSettleS));
    m.Set("rmse_maf_" + name, LogRmseToMovingAverage(log, ctx, col, truth, kMafWindow, kSettleS));
    const Lag lag = BestLag(t, x, log.Series(ctx, col), kSettleS, 0.6);
    m.Set("lag_s_" + name, lag.delay_s);
    m.Set("corr_" + name, lag.correlation);
  }
  m.WriteJson(out + "/metrics.json");
}

void RunFig6Part(const std::string& out, const PartOptions& o) {
  WalkOptions w;
  w.duration_s = o.quick ? 3.0 : 12.0;
  w.disturbances = DisturbanceSpec::ParseAll({kRollSinePart});
  w.observers = WithExtras({"proposed", "gm:100", "gm:10", "gm:5", "gm:1", "gm:0.1"}, o);
  const WalkResult r = RunWalk(w);
  WriteRun(r, out);
  const LogSink& log = *r.loop.log;
  const Context& ctx = r.log_context();
  const std::string pattern = ChannelPattern(kRollSinePart);
  const auto t = log.Series(ctx, "t");
  const SineFit truth = FitSine(t, log.Series(ctx, ObserverColumn(pattern, "true")), kSinePeriodS, kSettleS);
  Metrics m;
  m.SetText("observers", Join(r.loop.observer_names));
  m.Set("fell", r.summary.fell);
  m.Set("amplitude_true", truth.amplitude);
  for (const auto& name : r.loop.observer_names) {
    const std::string col = ObserverColumn(pattern, name);
    const SineFit fit = FitSine(t, log.Series(ctx, col), kSinePeriodS, kSettleS);
    m.Set("amplitude_ratio_" + name, truth.amplitude > 0 ? fit.amplitude / truth.amplitude : 0.0);
    m.Set("noise_rms_" + name, fit.residual_rms);
    m.Set("rmse_" + name, LogRmse(log, ctx, col, ObserverColumn(pattern, "true"), kSettleS));
  }
  m.WriteJson(out + "/metrics.json");
}

void RunTable1Part(int first_seed, const std::string& out, const PartOptions& o) {
  ObserverComparisonOptions c;
  c.disturbance = kRollSinePart;
  c.observers = WithExtras(c.observers, o);
  c.runs = o.quick ? 1 : 5;
  c.duration_s = o.quick ? 3.0 : 12.0;
  c.first_seed = static_cast<unsigned long>(first_seed);
  const ObserverComparison result = CompareObservers(c);
  Metrics m;
  std::vector<std::string> names;
  for (const auto& s : result.scores) {
    names.push_back(s.name);
    for (size_t k = 0; k < s.mse.size(); ++k) m.Set("mse_" + s.name + "_seed" + std::to_string(first_seed + k), s.mse[k]);
  }
  m.SetText("observers", Join(names));
  m.Set("runs", c.runs);
  m.Set("first_seed", first_seed);
  m.Set("falls", result.falls);
  // One of the runs logged again (same seed: the same run) for Fig. 7's panels.
  WalkOptions w;
  w.duration_s = c.duration_s;
  w.disturbances = DisturbanceSpec::ParseAll({kRollSinePart});
  w.observers = c.observers;
  w.imu.gyro_noise_stddev.setConstant(c.gyro_noise);
  w.imu.seed = c.first_seed;
  WriteRun(RunWalk(w), out);
  m.WriteJson(out + "/metrics.json");
}

void RunLoadPart(const std::string& load, double speed, const std::string& out, const PartOptions& o) {
  CompensationComparisonOptions c;
  c.walk.speed = speed;
  c.walk.duration_s = o.quick ? 4.0 : 20.0;
  c.t0_s = 3.0;
  ApplyLoadSpec(load, &c.walk.plant);
  const auto variants = CompareCompensation(c, [&](const std::string& v, const WalkResult& r) { WriteRun(r, out + "/" + v); });
  Metrics m;
  m.SetText("load", load);
  std::vector<std::string> names;
  for (const auto& v : variants) {
    names.push_back(v.name);
    m.Set("fell_" + v.name, v.fell);
    m.Set("fall_time_s_" + v.name, v.summary.fall_time_s);
    m.Set("pitch_rms_deg_" + v.name, v.pitch_rms_deg);
    m.Set("roll_rms_deg_" + v.name, v.roll_rms_deg);
    for (int k = 0; k < 6; ++k) {
      const std::string axis = std::string(k < 3 ? "f_" : "tau_") + "xyz"[k % 3];
      m.Set("true_mean_" + axis + "_" + v.name, v.wrench_true_mean[k]);
      m.Set("estimate_rmse_" + axis + "_" + v.name, v.estimate_rmse[k]);
    }
  }
  m.SetText("variants", Join(names));
  m.WriteJson(out + "/metrics.json");
}

void RunPushPart(const std::string& out, const PartOptions& o) {
  // The README's push: 75 N for 0.1 s at 5 s of a 9 s walk (quick: a 7.5 s walk, which leaves
  // the 1 s hold of the recovery test after a ~0.9 s recovery).
  const double start = 5.0, duration = 0.1, amp = 75.0;
  WalkOptions w;
  w.duration_s = o.quick ? 7.5 : 9.0;
  w.disturbances = DisturbanceSpec::ParseAll({"force:x:pulse:amp=75:start=" + std::to_string(start) + ":duration=0.1"});
  const WalkResult r = RunWalk(w);
  WriteRun(r, out);
  const LogSink& log = *r.loop.log;
  const Context& ctx = r.log_context();
  const PushRecovery p = AnalyzePush(log, ctx, 'x', start, duration, w.speed);
  const auto t = log.Series(ctx, "t"), pitch = log.Series(ctx, "pitch");
  double before = 0.0, shift = 0.0;
  long n = 0;
  for (size_t k = 0; k < t.size(); ++k)
    if (t[k] >= start - 0.4 && t[k] < start) before += pitch[k], ++n;
  before = n ? before / n : 0.0;
  for (size_t k = 0; k < t.size(); ++k)
    if (t[k] >= start && t[k] <= start + 1.5) shift = std::max(shift, std::abs(pitch[k] - before));
  Metrics m;
  m.Set("fell", r.summary.fell);
  m.Set("impulse_n_s", amp * duration);
  m.Set("peak_speed_change_m_s", p.peak_dv);
  m.Set("recovery_s", p.recovery_s);
  m.Set("pitch_shift_rad", shift);
  m.Set("push_start_s", start);
  m.Set("push_duration_s", duration);
  m.WriteJson(out + "/metrics.json");
}

}  // namespace braver
