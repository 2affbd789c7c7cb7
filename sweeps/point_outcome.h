#pragma once
// PointOutcome: how one point's process ended, stored as <run dir>/outcome.json. The file is
// written once the process has ended (to a temporary name, then renamed), so a point whose
// outcome file exists finished, and a sweep killed mid-way loses only the points then running.
//   status ok:     exit 0
//   status fell:   exit 3 (the simulated robot fell: a result, not a failure)
//   status failed: any other exit status (1 internal error, 2 bad input), a signal (a crash), or
//                  the point timeout; stderr_tail holds the end of its stderr
#include <optional>
#include <string>

namespace braver {

struct PointOutcome {
  enum class Status { kOk, kFell, kFailed };

  std::string key;          // SweepPoint::key of the point that ran
  int exit_status = -1;     // -1 when it was ended by a signal
  int signal = 0;           // the signal that ended it (0: none)
  bool timed_out = false;   // killed after the point timeout
  double wall_s = 0.0;      // s, from start to end of the process
  std::string stderr_tail;  // the last lines of its stderr (failed points)
  std::string note;         // why the backend recorded it (e.g. a Slurm task that never reported)

  Status status() const;
  const char* StatusName() const;  // "ok", "fell", "failed"
  std::string Describe() const;    // "exit 1", "signal 11 (Segmentation fault)", "timed out after 2 s"

  std::string ToJson() const;
  // Writes `path` atomically (path.tmp.<pid>, then rename). Throws std::runtime_error.
  void Write(const std::string& path) const;
  // nullopt when the file does not exist or is not a complete outcome.
  static std::optional<PointOutcome> Read(const std::string& path);
};

// `text` as a JSON string literal (quotes, backslashes and control characters escaped).
std::string JsonString(const std::string& text);

}  // namespace braver
