#include "apps/replay_page.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "apps/column_packer.h"
#include "apps/log_table.h"
#include "apps/replay_template.h"
#include "sweeps/point_outcome.h"  // JsonString
#include "systems/framework/data_path.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

std::string ReadText(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read " + what + " '" + path + "': the file does not exist or is not readable");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A JSON string literal (the sweep's JsonString) with '<' as \u003c, so that no "</script" can
// end the page's data block.
std::string ScriptJsonString(const std::string& s) {
  std::string o;
  for (const char c : JsonString(s)) {
    if (c == '<') o += "\\u003c";
    else o += c;
  }
  return o;
}

std::string ColumnJson(const std::string& name, const std::string& unit, const std::vector<double>& v, bool time,
                       ColumnPacker& packer) {
  const std::string head = "{\"name\":" + ScriptJsonString(name) + ",\"unit\":" + ScriptJsonString(unit);
  switch (packer.Add(v, time)) {
    case ColumnPacker::Encoding::kConst: {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", v[0]);
      return head + ",\"enc\":\"const\",\"value\":" + buf + "}";
    }
    case ColumnPacker::Encoding::kFloat64: return head + ",\"enc\":\"f64\"}";
    case ColumnPacker::Encoding::kFloat32: break;
  }
  return head + ",\"enc\":\"f32\"}";
}

}  // namespace

void ReplayPage::AddRun(const std::string& folder, const std::string& name, const std::string& urdf_path) {
  const std::string log_path = (std::filesystem::path(folder) / "log.csv").string();
  if (!std::filesystem::is_regular_file(log_path))
    throw InputError("no log in the run folder '" + folder + "': " + log_path +
                     " does not exist; pass a folder written by braver run walk|drop|drag|box");
  const LogTable log = LogTable::Read(log_path);
  if (log.Find("t") != 0) throw InputError("the log '" + log_path + "' does not start with the time column 't [s]'");
  const std::string urdf = ReadText(urdf_path.empty() ? DataPath("plants/models/braver.urdf") : urdf_path, "the URDF");
  const std::string summary_path = (std::filesystem::path(folder) / "summary.json").string();
  const bool has_summary = std::filesystem::is_regular_file(summary_path);

  std::string j = "{\"name\":" + ScriptJsonString(name) + ",\"folder\":" + ScriptJsonString(folder) + ",\"urdf\":" + ScriptJsonString(urdf) +
                  ",\"summary\":" + (has_summary ? ScriptJsonString(ReadText(summary_path, "the summary")) : "null") +
                  ",\"rows\":" + std::to_string(log.rows()) + ",\"columns\":[";
  ColumnPacker packer;
  for (std::size_t c = 0; c < log.names().size(); ++c)
    j += (c ? "," : "") + ColumnJson(log.names()[c], log.units()[c], log.columns()[c], c == 0, packer);
  runs_.push_back(j + "],\"packed\":\"" + packer.Base64Deflated() + "\"}");
}

std::string ReplayPage::Html() const {
  if (runs_.empty()) throw InputError("the replay page has no run: add a run folder");
  std::string data = "{\"runs\":[";
  for (std::size_t i = 0; i < runs_.size(); ++i) data += (i ? "," : "") + runs_[i];
  data += "]}";
  std::string html = ReplayTemplate();
  const std::size_t at = html.find(kReplayDataPlaceholder);
  if (at == std::string::npos) throw std::logic_error("the replay template has no data placeholder");
  html.replace(at, std::strlen(kReplayDataPlaceholder), data);
  return html;
}

void ReplayPage::Write(const std::string& path) const {
  const std::string html = Html();
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError("cannot write the replay page '" + path + "': check that its folder exists and is writable");
  out << html;
  if (!out) throw InputError("could not write all of the replay page '" + path + "' (disk full?)");
}

std::string ReplayPage::RunName(const std::string& folder) {
  const std::filesystem::path p = std::filesystem::path(folder).lexically_normal();
  const std::string name = p.has_filename() ? p.filename().string() : p.parent_path().filename().string();
  return name.empty() || name == "." ? "run" : name;
}

std::string ReplayPage::WriteForRun(const std::string& folder, const std::string& urdf_path) {
  ReplayPage page;
  page.AddRun(folder, RunName(folder), urdf_path);
  const std::string path = (std::filesystem::path(folder) / "replay.html").string();
  page.Write(path);
  return path;
}

}  // namespace braver
