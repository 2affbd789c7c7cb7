#pragma once
// ParallelBackend: the `parallel` backend. Writes <sweep dir>/jobs.txt, one command per job,
//   '<braver>' sweep --exec-point '<run dir>' --point-timeout S
// and runs it with GNU parallel:
//   parallel --jobs N --joblog <sweep dir>/parallel.joblog [--sshlogin HOST]... --arg-file jobs.txt
// (a line without a command is run as the command). With --sshlogin the jobs run on those hosts
// (`:` is this one); the hosts must see the sweep folder and the braver executable at the same
// paths (a shared file system). GNU parallel's own output goes to <sweep dir>/parallel.out.
#include <string>
#include <vector>

#include "sweeps/backend.h"

namespace braver {

class ParallelBackend final : public Backend {
 public:
  ParallelBackend(int jobs, double timeout_s, std::string braver_exe, std::string sweep_dir,
                  std::vector<std::string> sshlogins);
  std::string name() const override { return "parallel"; }
  void Run(const std::vector<PointJob>& jobs, const OnPointDone& on_done) override;

  // The shell word for `s` ('...' with embedded quotes escaped).
  static std::string Quote(const std::string& s);

 private:
  int jobs_;
  double timeout_s_;
  std::string exe_, dir_;
  std::vector<std::string> sshlogins_;
};

}  // namespace braver
