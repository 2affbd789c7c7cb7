#include "sweeps/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace braver {

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::string& stdout_path,
                           const std::string& stderr_path) {
  if (argv.empty()) throw std::runtime_error("ChildProcess: empty argv");
  const int out = open(stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int err = stderr_path == stdout_path ? out : open(stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out < 0 || err < 0) {
    if (out >= 0) close(out);
    if (err >= 0 && err != out) close(err);
    throw std::runtime_error("cannot open " + stdout_path + " or " + stderr_path + ": " + std::strerror(errno));
  }
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t parent = getpid();
  pid_ = fork();
  if (pid_ == 0) {
    // Child: only async-signal-safe calls until exec.
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    dup2(out, 1);
    dup2(err, 2);
    const int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, 0);
    execvp(args[0], args.data());
    const char* msg = "braver sweep: cannot execute ";
    (void)!write(2, msg, std::strlen(msg));
    (void)!write(2, args[0], std::strlen(args[0]));
    (void)!write(2, "\n", 1);
    _exit(127);
  }
  close(out);
  if (err != out) close(err);
  if (pid_ < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  setpgid(pid_, pid_);  // also from the parent, so that Kill() reaches the group at once
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !status_) {
    Kill();
    Wait();
  }
}

std::optional<int> ChildProcess::Poll() {
  if (status_) return status_;
  int st = 0;
  const pid_t r = waitpid(pid_, &st, WNOHANG);
  if (r == pid_) status_ = st;
  else if (r < 0 && errno == ECHILD) status_ = 0;
  return status_;
}

int ChildProcess::Wait() {
  while (!status_) {
    int st = 0;
    const pid_t r = waitpid(pid_, &st, 0);
    if (r == pid_) status_ = st;
    else if (r < 0 && errno != EINTR) status_ = 0;
  }
  return *status_;
}

void ChildProcess::Kill() {
  if (pid_ > 0 && !status_) {
    kill(-pid_, SIGKILL);
    kill(pid_, SIGKILL);
  }
}

ChildProcess::Captured ChildProcess::Capture(const std::vector<std::string>& argv) {
  char path[] = "/tmp/braver-capture-XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) throw std::runtime_error(std::string("mkstemp: ") + std::strerror(errno));
  close(fd);
  Captured c;
  int st = 0;
  {
    ChildProcess p(argv, path, path);
    st = p.Wait();
  }
  c.exit_status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  c.output = s.str();
  std::remove(path);
  return c;
}

}  // namespace braver
