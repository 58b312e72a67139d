#include "pdf_step.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

extern char** environ;

namespace bbx::report_app {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A directory only this run uses; removed (with what the browser left in it) on scope exit.
struct PrivateDir {
  fs::path path;
  PrivateDir() {
    std::string tmpl = (fs::temp_directory_path() / "bbx-report-pdf-XXXXXX").string();
    if (::mkdtemp(tmpl.data()) != nullptr) path = tmpl;
  }
  ~PrivateDir() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
};

}  // namespace

PdfResult print_pdf(const std::string& html_path, const PdfParams& params) {
  PdfResult r;
  r.browser_found = ::access(params.browser.c_str(), X_OK) == 0;
  if (!r.browser_found) {
    r.message = params.browser + " not found: HTML only (install Debian's chromium for the PDF)";
    return r;
  }
  PrivateDir dir;
  if (dir.path.empty()) {
    r.message = "cannot create a temporary directory for the browser";
    return r;
  }
  const fs::path pdf = dir.path / "report.pdf", log = dir.path / "browser.log";
  fs::create_directory(dir.path / "profile");
  const std::string url = "file://" + fs::absolute(html_path).string();
  std::vector<std::string> args{params.browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                                "--no-first-run", "--disable-background-networking", "--disable-component-update",
                                "--disable-sync", "--user-data-dir=" + (dir.path / "profile").string(),
                                "--no-pdf-header-footer", "--run-all-compositor-stages-before-draw",
                                "--virtual-time-budget=" + std::to_string(params.script_budget_ms),
                                "--print-to-pdf=" + pdf.string(), url};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, params.browser.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    r.message = params.browser + ": cannot start (errno " + std::to_string(spawned) + ")";
    return r;
  }
  int status = 0;
  bool timed_out = false;
  for (;;) {
    const pid_t w = ::waitpid(pid, &status, WNOHANG);
    if (w == pid || (w < 0 && errno != EINTR)) break;
    if (std::chrono::steady_clock::now() - start > std::chrono::seconds(params.timeout_s)) {
      ::kill(pid, SIGKILL);  // the process this function started, by its id
      ::waitpid(pid, &status, 0);
      timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::error_code ec;
  const std::string bytes = fs::exists(pdf, ec) ? slurp(pdf) : std::string();
  if (!timed_out && WIFEXITED(status) && WEXITSTATUS(status) == 0 && bytes.rfind("%PDF-", 0) == 0 &&
      bytes.find("%%EOF") != std::string::npos) {
    r.made = true;
    r.bytes = bytes;
    return r;
  }
  std::string tail = slurp(log);
  if (tail.size() > 600) tail = tail.substr(tail.size() - 600);
  r.message = (timed_out ? "the browser timed out after " + std::to_string(params.timeout_s) + " s"
                         : "the browser gave no complete PDF (exit status " + std::to_string(status) + ")") +
              (tail.empty() ? "" : "; its log ends: " + tail);
  return r;
}

}  // namespace bbx::report_app
