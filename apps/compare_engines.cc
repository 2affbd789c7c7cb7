#include "apps/compare_engines.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "apps/log_table.h"
#include "apps/output_folder.h"
#include "apps/plot.h"
#include "apps/walk_scenario.h"
#include "diagrams/estimate_error.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

const char* const kEngines[] = {"simbody", "mujoco"};

// The flat summary.json of a walk: "key": value per line.
std::map<std::string, std::string> ReadSummary(const std::string& json) {
  std::istringstream in(json);
  std::map<std::string, std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    const size_t a = line.find('"'), b = line.find('"', a + 1), colon = line.find(':', b);
    if (a == std::string::npos || b == std::string::npos || colon == std::string::npos) continue;
    std::string value = line.substr(colon + 1);
    value.erase(0, value.find_first_not_of(' '));
    while (!value.empty() && (value.back() == ',' || value.back() == ' ')) value.pop_back();
    if (value.size() >= 2 && value.front() == '"') value = value.substr(1, value.size() - 2);
    out[line.substr(a + 1, b - a - 1)] = value;
  }
  return out;
}

std::string Fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// Observer log names present in the log (f_ext_<name>_x columns other than the truth).
std::vector<std::string> Observers(const LogTable& log) {
  std::vector<std::string> names;
  for (const std::string& c : log.names()) {
    if (c.rfind("f_ext_", 0) != 0 || c.size() < 9 || c.substr(c.size() - 2) != "_x") continue;
    const std::string name = c.substr(6, c.size() - 8);
    if (name != "true") names.push_back(name);
  }
  return names;
}

}  // namespace

int CompareEnginesScenario(const std::vector<std::string>& args) {
  std::string out = "out/compare-engines";
  std::vector<std::string> walk_args;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::cout << "braver run compare-engines --out DIR [run walk flags]: the same walk on Simbody and on MuJoCo; "
                   "DIR/simbody, DIR/mujoco (each run walk's outputs), DIR/table.md (summaries and estimate RMSE "
                   "side by side), DIR/compare.csv and DIR/compare.png (pitch, height, vertical contact force of "
                   "both). The run walk flags: braver run walk --help\n";
      return 0;
    }
    if (a == "--engine" || a.rfind("--engine=", 0) == 0 || a == "--graph" || a.rfind("--graph=", 0) == 0) {
      throw InputError("compare-engines runs both engines and draws nothing: drop " + a.substr(0, a.find('=')));
    }
    if (a == "--out" || a.rfind("--out=", 0) == 0) {
      if (a == "--out") {
        if (i + 1 >= args.size()) throw InputError("--out needs a folder");
        out = args[++i];
      } else {
        out = a.substr(6);
      }
      continue;
    }
    walk_args.push_back(a);
  }
  PrepareOutputFolder(out);
  // Both runs in this process, their logs kept in memory (each also writes its folder).
  int status = 0;
  WalkRun runs[2];
  for (int i = 0; i < 2; ++i) {
    std::vector<std::string> a = walk_args;
    a.insert(a.end(), {"--engine", kEngines[i], "--out", out + "/" + kEngines[i]});
    std::cout << "--- " << kEngines[i] << "\n";
    const int rc = WalkScenarioRun(a, &runs[i]);
    if (rc != 0 && rc != 3) return rc;
    status = std::max(status, rc);
  }
  if (!runs[0].result.loop.log || !runs[1].result.loop.log) return status;  // --validate: nothing ran

  std::map<std::string, std::string> summary[2];
  const LogTable logs[2] = {LogTable::FromLog(*runs[0].result.loop.log, runs[0].result.log_context(), "the simbody run's log"),
                            LogTable::FromLog(*runs[1].result.loop.log, runs[1].result.log_context(), "the mujoco run's log")};
  for (int i = 0; i < 2; ++i) summary[i] = ReadSummary(runs[i].summary_json);
  std::ostringstream md;
  md << "Same walk on both engines: `braver run walk";
  for (const auto& a : walk_args) md << " " << a;
  md << "`\n\n| field | simbody | mujoco | mujoco - simbody |\n|---|---|---|---|\n";
  for (const char* f : {"fell", "fall_time_s", "reason", "duration_s", "mean_speed_x", "lateral_drift_m", "drift_x_m",
                        "yaw_drift_rad", "max_abs_roll", "max_abs_pitch", "height_min", "height_max", "height_initial",
                        "qp_failures", "wall_time_s", "realtime_factor"}) {
    const std::string a = summary[0][f], b = summary[1][f];
    std::string diff;
    try {
      size_t used_a = 0, used_b = 0;
      const double x = std::stod(a, &used_a), y = std::stod(b, &used_b);
      if (used_a == a.size() && used_b == b.size()) diff = Fmt(y - x);
    } catch (const std::exception&) {
    }
    md << "| " << f << " | " << a << " | " << b << " | " << diff << " |\n";
  }
  md << "\nEstimate RMSE against the true external wrench after 2 s (force N, torque N m):\n\n"
     << "| observer | channel | simbody | mujoco |\n|---|---|---|---|\n";
  for (const std::string& name : Observers(logs[0])) {
    for (const char* kind : {"f", "tau"}) {
      for (const char* axis : {"x", "y", "z"}) {
        const std::string est = std::string(kind) + "_ext_" + name + "_" + axis;
        const std::string truth = std::string(kind) + "_ext_true_" + axis;
        if (!logs[1].Has(est)) continue;
        // RMSE of the estimate against the truth over the rows with t >= 2 s.
        const auto rmse = [&](const LogTable& l) { return Rmse(l.Column("t"), l.Column(est), l.Column(truth), 2.0); };
        md << "| " << name << " | " << kind << "_" << axis << " | " << Fmt(rmse(logs[0])) << " | " << Fmt(rmse(logs[1]))
           << " |\n";
      }
    }
  }
  std::ofstream(out + "/table.md") << md.str();
  std::cout << "\n" << md.str() << "\nwrote " << out << "/table.md\n";

  const size_t rows = std::min(logs[0].rows(), logs[1].rows());
  std::ofstream csv(out + "/compare.csv");
  csv << "t [s],pitch_simbody [rad],pitch_mujoco [rad],base_z_simbody [m],base_z_mujoco [m],grf_z_simbody [N],"
         "grf_z_mujoco [N]\n";
  csv.precision(17);
  for (size_t k = 0; k < rows; ++k) {
    csv << logs[0].Column("t")[k];
    for (const char* c : {"pitch", "base_z"}) csv << "," << logs[0].Column(c)[k] << "," << logs[1].Column(c)[k];
    for (const LogTable& l : logs) csv << "," << l.Column("grf_left_z")[k] + l.Column("grf_right_z")[k];
    csv << "\n";
  }
  csv.close();
  std::cout << "wrote " << out << "/compare.csv\n";
  if (Plot(out + "/compare.csv", out + "/compare.png",
           {"pitch_simbody,pitch_mujoco", "base_z_simbody,base_z_mujoco", "grf_z_simbody,grf_z_mujoco"},
           "Simbody against MuJoCo"))
    std::cout << "wrote " << out << "/compare.png\n";
  return status;
}

}  // namespace braver
