#pragma once
// Runs Debian's headless Chromium for browser tests: a fresh --user-data-dir each time, its own
// process group (killed, with every child, when the run ends or its timeout passes), stdout and
// stderr captured. WebGL through SwiftShader (--enable-unsafe-swiftshader; shared/TOOLCHAIN.md:
// --use-gl=swiftshader and --disable-software-rasterizer break it). CHROMIUM overrides the path.
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <thread>
#include <vector>

namespace braver::testing_chromium {

struct ChromiumRun {
  int exit_code = -1;
  bool timed_out = false;
  std::string out, err;
};

inline std::string ChromiumPath() {
  const char* env = std::getenv("CHROMIUM");
  return env && *env ? env : "/usr/bin/chromium";
}

inline std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Runs argv in its own process group with stdout and stderr captured, at most `timeout_s`
// seconds: then SIGTERM to the group (a node driver closes its browser), SIGKILL 3 s later. The
// group is killed in the end whatever happens (helpers that outlived the main process).
inline ChromiumRun RunProcessGroup(std::vector<std::string> argv_s, double timeout_s, const std::string& dir) {
  ChromiumRun r;
  const std::string out_path = dir + "/stdout", err_path = dir + "/stderr";
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    if (!freopen(out_path.c_str(), "w", stdout) || !freopen(err_path.c_str(), "w", stderr)) _exit(126);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  if (pid < 0) return r;
  setpgid(pid, pid);
  auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  bool termed = false;
  while (true) {
    const pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    if (std::chrono::steady_clock::now() > deadline) {
      r.timed_out = true;
      if (!termed) {
        termed = true;
        kill(-pid, SIGTERM);
        deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
        continue;
      }
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  kill(-pid, SIGKILL);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = Slurp(out_path);
  r.err = Slurp(err_path);
  return r;
}

// A fresh temporary folder for one browser run (removed by the caller).
inline std::string TempRunDir() {
  char tmpl[] = "/tmp/braver-chromium-XXXXXX";
  const char* tmp = mkdtemp(tmpl);
  return tmp ? tmp : "";
}

// chromium --headless ... `args` `url`, at most `timeout_s` seconds.
inline ChromiumRun RunChromium(const std::vector<std::string>& args, const std::string& url, double timeout_s = 90) {
  const std::string dir = TempRunDir();
  if (dir.empty()) return ChromiumRun{};
  std::vector<std::string> argv_s = {ChromiumPath(), "--headless", "--no-sandbox", "--enable-unsafe-swiftshader",
                                     "--no-first-run", "--disable-background-networking", "--disable-component-update",
                                     "--disable-sync", "--disable-dev-shm-usage", "--hide-scrollbars",
                                     "--user-data-dir=" + dir + "/profile", "--enable-logging=stderr", "--v=0"};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  argv_s.push_back(url);
  ChromiumRun r = RunProcessGroup(argv_s, timeout_s, dir);
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  return r;
}

// The page opened in real time by tests/apps/replay_page_driver.mjs (node, playwright-core) with
// `hash` ("act=..."): its self-check JSON once the test steps ran, in `out`.
inline ChromiumRun DriveReplayPage(const std::string& source_dir, const std::string& page, const std::string& hash,
                                   double timeout_s = 120) {
  const std::string dir = TempRunDir();
  if (dir.empty()) return ChromiumRun{};
  ChromiumRun r = RunProcessGroup({"node", source_dir + "/tests/apps/replay_page_driver.mjs", page, hash,
                                   std::to_string(static_cast<int>(timeout_s - 10))},
                                  timeout_s, dir);
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  return r;
}

inline std::string FileUrl(const std::string& path, const std::string& hash = "") {
  return "file://" + std::filesystem::absolute(path).string() + (hash.empty() ? "" : "#" + hash);
}

// The DOM after `budget_ms` of virtual time (timers and animation frames run first).
inline ChromiumRun DumpDom(const std::string& url, int budget_ms = 3000) {
  return RunChromium({"--window-size=1280,800", "--virtual-time-budget=" + std::to_string(budget_ms), "--dump-dom"}, url);
}

inline ChromiumRun Screenshot(const std::string& url, const std::string& png, int budget_ms = 3000) {
  return RunChromium({"--window-size=1280,800", "--virtual-time-budget=" + std::to_string(budget_ms), "--screenshot=" + png}, url);
}

// The text of the element with id `id` in dumped HTML, entities decoded; "" when absent.
// Only an element's start tag counts (`<pre id="x" ...>`), not the id written in a script.
inline std::string ElementText(const std::string& html, const std::string& id) {
  const std::regex start_tag("<[a-z]+( [a-z-]+=\"[^\"<>]*\")* $");
  std::size_t at = 0, tag_start = 0;
  for (at = html.find("id=\"" + id + "\""); at != std::string::npos; at = html.find("id=\"" + id + "\"", at + 1)) {
    tag_start = html.rfind('<', at);
    if (tag_start != std::string::npos && std::regex_match(html.substr(tag_start, at - tag_start), start_tag)) break;
  }
  if (at == std::string::npos) return "";
  const auto open_end = html.find('>', at);
  const std::string tag = html.substr(tag_start + 1, html.find_first_of(" >", tag_start) - tag_start - 1);
  const auto close = html.find("</" + tag + ">", open_end);
  std::string s = html.substr(open_end + 1, close - open_end - 1), o;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') { o += s[i]; continue; }
    const auto semi = s.find(';', i);
    const std::string e = s.substr(i, semi - i + 1);
    o += e == "&lt;" ? "<" : e == "&gt;" ? ">" : e == "&amp;" ? "&" : e == "&quot;" ? "\"" : e == "&#39;" ? "'" : e == "&nbsp;" ? " " : e;
    i = semi;
  }
  return o;
}

// The page's console lines on stderr ("INFO:CONSOLE..."), but for the GL driver's performance
// notes (SwiftShader's, not the page's).
inline std::vector<std::string> ConsoleLines(const std::string& err) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < err.size()) {
    const auto end = err.find('\n', start);
    const std::string line = err.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (line.find(":CONSOLE") != std::string::npos && line.find("GL Driver Message") == std::string::npos) lines.push_back(line);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return lines;
}

}  // namespace braver::testing_chromium
