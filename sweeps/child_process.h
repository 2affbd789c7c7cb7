#pragma once
// ChildProcess: one process started with fork + exec, its stdout and stderr sent to files, in a
// process group of its own (so that a timeout ends its children too) and ended by SIGKILL if the
// process that started it dies (prctl PR_SET_PDEATHSIG; the sweep is single-threaded for this).
// Poll() never blocks. Capture() runs a command to its end and returns its output (for sbatch,
// squeue, ...).
#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace braver {

class ChildProcess {
 public:
  // Throws std::runtime_error if the files cannot be opened or fork fails; an argv[0] that
  // cannot be executed ends the child with status 127 and a message in its stderr file.
  ChildProcess(const std::vector<std::string>& argv, const std::string& stdout_path, const std::string& stderr_path);
  ~ChildProcess();  // kills the process group if it is still running
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // The wait status once it has ended (then cached), nullopt while it runs.
  std::optional<int> Poll();
  int Wait();
  void Kill();  // SIGKILL to its process group
  pid_t pid() const { return pid_; }

  struct Captured {
    int exit_status = -1;  // -1: ended by a signal
    std::string output;    // stdout and stderr together
  };
  static Captured Capture(const std::vector<std::string>& argv);

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
};

}  // namespace braver
