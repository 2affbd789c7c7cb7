#include "reports/paper_results.h"

#include <yaml-cpp/yaml.h>

#include "systems/framework/data_path.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

YAML::Node Need(const YAML::Node& n, const std::string& key, const std::string& where, const std::string& path) {
  if (!n.IsMap() || !n[key]) throw InputError("paper results '" + path + "': " + where + " has no '" + key + "'");
  return n[key];
}

}  // namespace

PaperResults LoadPaperResults(const std::string& given) {
  const std::string path = given.empty() ? DataPath("reports/paper_results.yaml") : given;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError("paper results '" + path + "' cannot be read: reinstall or pass the file");
  } catch (const YAML::Exception& e) {
    throw InputError("paper results '" + path + "' is not valid YAML: " + e.what());
  }
  PaperResults p;
  try {
    p.fig5_claim = Need(Need(root, "fig5", "the file", path), "claim", "fig5", path).as<std::string>();
    p.fig6_claim = Need(Need(root, "fig6", "the file", path), "claim", "fig6", path).as<std::string>();
    const YAML::Node t1 = Need(root, "table1", "the file", path);
    p.table1_claim = Need(t1, "claim", "table1", path).as<std::string>();
    for (const auto& row : Need(t1, "rows", "table1", path)) {
      const std::string method = Need(row, "method", "a table1 row", path).as<std::string>();
      std::string key = method;
      if (method == "gm") {
        char buf[32];
        std::snprintf(buf, sizeof buf, "gm%g", Need(row, "cutoff_hz", "a gm row", path).as<double>());
        key = buf;
      }
      p.table1_mse[key] = Need(row, "mse", "a table1 row", path).as<double>();
      p.table1_var[key] = Need(row, "var", "a table1 row", path).as<double>();
    }
    const YAML::Node f8 = Need(Need(root, "fig8", "the file", path), "pitch_rmse_deg", "fig8", path);
    p.fig8_pitch_rmse_gm_deg = Need(f8, "gm", "fig8.pitch_rmse_deg", path).as<double>();
    p.fig8_pitch_rmse_proposed_deg = Need(f8, "proposed", "fig8.pitch_rmse_deg", path).as<double>();
    const YAML::Node f10 = Need(root, "fig10", "the file", path);
    p.fig10_claim = Need(f10, "claim", "fig10", path).as<std::string>();
    p.fig10_load_kg = Need(f10, "load_kg", "fig10", path).as<double>();
    p.fig10_duration_s = Need(f10, "duration_s", "fig10", path).as<double>();
    const YAML::Node f12 = Need(root, "fig12", "the file", path);
    p.fig12_pitch_shift_min_rad = Need(f12, "pitch_shift_rad_min", "fig12", path).as<double>();
    p.fig12_speed_change_min_m_s = Need(f12, "speed_change_m_s_min", "fig12", path).as<double>();
    p.fig12_recovery_s = Need(f12, "recovery_s_about", "fig12", path).as<double>();
  } catch (const YAML::Exception& e) {
    throw InputError("paper results '" + path + "': a value has the wrong type: " + e.what());
  }
  return p;
}

}  // namespace braver
