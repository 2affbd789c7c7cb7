#include "sweeps/point_outcome.h"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace braver {

PointOutcome::Status PointOutcome::status() const {
  if (timed_out || signal != 0) return Status::kFailed;
  if (exit_status == 0) return Status::kOk;
  if (exit_status == 3) return Status::kFell;
  return Status::kFailed;
}

const char* PointOutcome::StatusName() const {
  switch (status()) {
    case Status::kOk: return "ok";
    case Status::kFell: return "fell";
    default: return "failed";
  }
}

std::string PointOutcome::Describe() const {
  char buf[160];
  if (timed_out) std::snprintf(buf, sizeof buf, "timed out after %.3g s", wall_s);
  else if (signal) std::snprintf(buf, sizeof buf, "signal %d (%s)", signal, strsignal(signal));
  else std::snprintf(buf, sizeof buf, "exit %d", exit_status);
  return note.empty() ? std::string(buf) : std::string(buf) + ": " + note;
}

std::string JsonString(const std::string& text) {
  std::string s = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') {
      s += '\\';
      s += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      s += buf;
    } else {
      s += static_cast<char>(c);
    }
  }
  return s + "\"";
}

std::string PointOutcome::ToJson() const {
  char wall[40];
  std::snprintf(wall, sizeof wall, "%.6g", wall_s);
  return std::string("{\n  \"key\": ") + JsonString(key) + ",\n  \"status\": \"" + StatusName() + "\",\n  \"exit_status\": " +
         std::to_string(exit_status) + ",\n  \"signal\": " + std::to_string(signal) + ",\n  \"timed_out\": " +
         (timed_out ? "true" : "false") + ",\n  \"wall_time_s\": " + wall + ",\n  \"note\": " + JsonString(note) +
         ",\n  \"stderr_tail\": " + JsonString(stderr_tail) + "\n}\n";
}

void PointOutcome::Write(const std::string& path) const {
  const std::string tmp = path + ".tmp." + std::to_string(getpid());
  {
    std::ofstream f(tmp);
    f << ToJson();
    if (!f.flush()) throw std::runtime_error("cannot write " + tmp);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + ec.message());
}

std::optional<PointOutcome> PointOutcome::Read(const std::string& path) {
  std::ifstream f(path);
  if (!f) return std::nullopt;
  try {
    const YAML::Node n = YAML::Load(f);
    if (!n.IsMap() || !n["key"] || !n["exit_status"]) return std::nullopt;
    PointOutcome o;
    o.key = n["key"].as<std::string>();
    o.exit_status = n["exit_status"].as<int>();
    o.signal = n["signal"].as<int>(0);
    o.timed_out = n["timed_out"].as<bool>(false);
    o.wall_s = n["wall_time_s"].as<double>(0.0);
    o.note = n["note"].as<std::string>("");
    o.stderr_tail = n["stderr_tail"].as<std::string>("");
    return o;
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

}  // namespace braver
