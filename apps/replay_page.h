#pragma once
// ReplayPage: writes the replay page of one or more run folders, a single self-contained HTML
// file (opens by double-click from file://, offline): the page template with the esbuild bundle
// of apps/viewer (three.js scene, timeline, uPlot plots; README.md, "The replay page") and, per run,
// the data the page shows:
//   - the URDF text the run used (the 3D robot is built from it);
//   - summary.json as text (shown as a table; optional);
//   - every column of log.csv, all rows (the plots are never decimated), packed by ColumnPacker:
//     the time column t as float64, a column whose rows are all one finite value as that
//     constant, a column a float32 cannot hold as float64, every other column as float32
//     (relative rounding <= 6e-8); the float columns delta-coded, byte-planed, deflated, base64
//     ("packed"). A 30 s walking page (15,000 rows) is about 3 MB.
// Errors (InputError): a folder without log.csv (names the file), a log that does not parse
// (LogTable), an unreadable URDF.
#include <string>
#include <vector>

namespace braver {

class ReplayPage {
 public:
  // Adds the run in `folder` (its log.csv and, when present, summary.json) shown as `name`,
  // with the robot of `urdf_path` (empty: plants/models/braver.urdf).
  void AddRun(const std::string& folder, const std::string& name, const std::string& urdf_path);
  std::size_t runs() const { return runs_.size(); }
  // The page's HTML.
  std::string Html() const;
  // Writes Html() to `path` (InputError when it cannot be written).
  void Write(const std::string& path) const;

  // The page of one run, written as `folder`/replay.html; returns that path. What every
  // walking and drop scenario calls after writing its log.
  static std::string WriteForRun(const std::string& folder, const std::string& urdf_path);
  // A run's display name: the last component of its folder ("out/drag/gm10/" -> "gm10").
  static std::string RunName(const std::string& folder);

 private:
  std::vector<std::string> runs_;  // each run's JSON object
};

}  // namespace braver
