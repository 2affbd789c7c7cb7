#pragma once
// PointJob: one process to run for a sweep: its full argv (the executable first), the folder it
// writes into, and the point key its outcome is recorded under. The folder holds
//   point.json    this job (so that `braver sweep --exec-point DIR` on any host can run it)
//   stdout.txt, stderr.txt   the process's output
//   outcome.json  PointOutcome, once it has ended
#include <optional>
#include <string>
#include <vector>

namespace braver {

struct PointJob {
  std::string id;
  std::string key;
  std::vector<std::string> argv;
  std::string run_dir;

  std::string OutcomePath() const { return run_dir + "/outcome.json"; }
  std::string StderrPath() const { return run_dir + "/stderr.txt"; }
  std::string StdoutPath() const { return run_dir + "/stdout.txt"; }
  // Writes run_dir/point.json. Throws std::runtime_error.
  void Write() const;
  // Reads run_dir/point.json; InputError naming the file when it is missing or malformed.
  static PointJob Read(const std::string& run_dir);
};

}  // namespace braver
