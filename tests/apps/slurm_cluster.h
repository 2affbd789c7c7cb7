#pragma once
// SlurmCluster: a real one-node Slurm on this machine for a test (../shared/TOOLCHAIN.md):
// munged as user munge with its socket in a temporary folder, slurmctld and slurmd from a
// slurm.conf in that folder (free ports, no cgroup plugins), SLURM_CONF pointing at it.
// When the object goes out of scope, the jobs still queued or running are cancelled (so their
// slurmstepd and job processes end), the daemons are stopped by their pid files, and whatever
// process still carries this cluster's SLURM_CONF in its environment (a slurmstepd that outlived
// slurmd, a job's own processes) is killed. A watchdog process (its own session) does the same
// if the test process dies without doing so (a crash or the ctest timeout), so nothing outlives
// the test.
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "sweeps/child_process.h"

namespace braver::sweep_test {

class SlurmCluster {
 public:
  SlurmCluster() {
    char tmpl[] = "/tmp/braver-slurm-XXXXXX";
    dir_ = mkdtemp(tmpl);
    namespace fs = std::filesystem;
    fs::permissions(dir_, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                              fs::perms::others_read | fs::perms::others_exec);
    for (const char* d : {"munge", "state", "spool"}) fs::create_directories(dir_ + "/" + d);
    // munged wants its socket folder owned by munge, executable for all, writable only by it.
    Sh("chown munge:munge " + dir_ + "/munge && chmod 711 " + dir_ + "/munge");
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    const std::string h = host;
    std::ofstream(dir_ + "/slurm.conf")
        << "ClusterName=braver\nSlurmctldHost=" << h << "\nSlurmctldPort=" << FreePort() << "\nSlurmdPort=" << FreePort()
        << "\nSlurmUser=root\nSlurmdUser=root\nAuthType=auth/munge\nAuthInfo=socket=" << dir_
        << "/munge/munge.socket\nCredType=cred/munge\nMpiDefault=none\nMailProg=/bin/true\n"
           "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\nJobAcctGatherType=jobacct_gather/none\n"
           "SelectType=select/cons_tres\nSelectTypeParameters=CR_Core\nReturnToService=2\nStateSaveLocation="
        << dir_ << "/state\nSlurmdSpoolDir=" << dir_ << "/spool\nSlurmctldPidFile=" << dir_ << "/ctld.pid\nSlurmdPidFile="
        << dir_ << "/d.pid\nSlurmctldLogFile=" << dir_ << "/ctld.log\nSlurmdLogFile=" << dir_
        << "/d.log\nSchedulerType=sched/backfill\nSchedulerParameters=batch_sched_delay=0\nNodeName=" << h
        << " CPUs=2 State=UNKNOWN\nPartitionName=debug Nodes=" << h << " Default=YES MaxTime=INFINITE State=UP\n";
    setenv("SLURM_CONF", (dir_ + "/slurm.conf").c_str(), 1);
    // The watchdog: when this process is gone, stop whatever the pid files name.
    // (without SLURM_CONF in its own environment, so that it is not among the leftovers it kills)
    Sh("env -u SLURM_CONF setsid sh -c 'while kill -0 " + std::to_string(getpid()) + " 2>/dev/null; do sleep 1; done; " + StopCommand() +
       "; sleep 2; " + StopCommand("KILL") + "; " + KillLeftoversCommand() + "; rm -rf " + dir_ +
       "' >/dev/null 2>&1 < /dev/null &");
    const std::string m = dir_ + "/munge/";
    if (Sh("runuser -u munge -- /usr/sbin/munged --socket=" + m + "munge.socket --pid-file=" + m + "munged.pid --log-file=" +
           m + "munged.log --seed-file=" + m + "munged.seed") != 0) {
      error_ = "munged did not start: " + Read(m + "munged.log");
      return;
    }
    Sh("setsid slurmctld -D -i > " + dir_ + "/ctld.out 2>&1 < /dev/null &");
    Sh("setsid slurmd -D > " + dir_ + "/d.out 2>&1 < /dev/null &");
    for (int i = 0; i < 300; ++i) {  // up to 30 s for the node to be idle
      const auto c = ChildProcess::Capture({"sinfo", "-h", "-o", "%t"});
      if (c.exit_status == 0 && c.output.rfind("idle", 0) == 0) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    error_ = "the Slurm node did not become idle: " + Read(dir_ + "/ctld.out") + Read(dir_ + "/d.out");
  }

  ~SlurmCluster() {
    if (error_.empty()) {  // cancel what is queued or running, and give its steps up to 10 s to end
      Sh("squeue -h -o %i | xargs -r scancel >/dev/null 2>&1");
      for (int i = 0; i < 100; ++i) {
        const auto q = ChildProcess::Capture({"squeue", "-h", "-o", "%i"});
        if (q.exit_status != 0 || q.output.find_first_not_of(" \n") == std::string::npos) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    }
    Sh(StopCommand());
    for (int i = 0; i < 100 && Running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    Sh(StopCommand("KILL"));
    for (pid_t p : Leftovers(conf())) kill(p, SIGKILL);
    unsetenv("SLURM_CONF");
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

  // "" when the cluster is up, else what failed.
  const std::string& error() const { return error_; }
  const std::string& dir() const { return dir_; }
  std::string conf() const { return dir_ + "/slurm.conf"; }
  // Live processes other than this one whose environment holds SLURM_CONF=conf: slurmstepd
  // (started by slurmd, whose environment it inherits) and the jobs' processes.
  static std::vector<pid_t> Leftovers(const std::string& conf) {
    const std::string needle = "SLURM_CONF=" + conf;
    std::vector<pid_t> found;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator("/proc", ec)) {
      const std::string name = e.path().filename();
      if (name.empty() || !std::all_of(name.begin(), name.end(), ::isdigit)) continue;
      const pid_t pid = std::stoi(name);
      if (pid == getpid()) continue;
      std::ifstream f(e.path() / "environ");
      std::string env((std::istreambuf_iterator<char>(f)), {});
      std::replace(env.begin(), env.end(), '\0', '\n');
      if (("\n" + env + "\n").find("\n" + needle + "\n") != std::string::npos && Alive(pid)) found.push_back(pid);
    }
    return found;
  }
  // The running daemons named by the pid files.
  std::vector<pid_t> Pids() const {
    std::vector<pid_t> pids;
    for (const auto& p : PidFiles()) {
      std::ifstream f(p);
      pid_t pid = 0;
      if (f >> pid && pid > 0 && Alive(pid)) pids.push_back(pid);
    }
    return pids;
  }
  bool Running() const { return !Pids().empty(); }
  // A process that exists and is not a zombie (a daemon whose parent shell has exited is
  // reparented, and this container's init may not reap it at once).
  static bool Alive(pid_t pid) {
    if (kill(pid, 0) != 0) return false;
    std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
    std::string stat((std::istreambuf_iterator<char>(f)), {});
    const size_t paren = stat.rfind(')');
    return paren == std::string::npos || paren + 2 >= stat.size() || stat[paren + 2] != 'Z';
  }
  std::vector<std::string> PidFiles() const { return {dir_ + "/d.pid", dir_ + "/ctld.pid", dir_ + "/munge/munged.pid"}; }

 private:
  static int Sh(const std::string& cmd) { return std::system(cmd.c_str()); }
  static std::string Read(const std::string& p) {
    std::ifstream f(p);
    return std::string(std::istreambuf_iterator<char>(f), {});
  }
  static int FreePort() {
    const int s = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t n = sizeof a;
    getsockname(s, reinterpret_cast<sockaddr*>(&a), &n);
    close(s);
    return ntohs(a.sin_port);
  }
  std::string StopCommand(const std::string& sig = "TERM") const {
    std::string c;
    for (const auto& p : PidFiles()) c += "[ -f " + p + " ] && kill -" + sig + " $(cat " + p + ") 2>/dev/null; ";
    return c + "true";
  }
  // The watchdog's form of Leftovers(): kill -9 every process whose environment names conf.
  std::string KillLeftoversCommand() const {
    return "for e in /proc/[0-9]*/environ; do tr \"\\\\0\" \"\\\\n\" < $e 2>/dev/null | grep -qx SLURM_CONF=" + conf() +
           " && p=${e#/proc/} && kill -9 ${p%/environ} 2>/dev/null; done";
  }

  std::string dir_, error_;
};

}  // namespace braver::sweep_test
