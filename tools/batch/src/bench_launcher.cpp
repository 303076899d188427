// SPDX-License-Identifier: MIT
#include "dgap/tools/bench_launcher.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>
#include <stdexcept>

namespace dgap::tools {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::size_t kStderrTail = 600;              ///< bytes of stderr kept in a reason
constexpr std::chrono::milliseconds kPollSlice{200};  ///< longest wait between checks
constexpr std::chrono::milliseconds kExitSlice{2};    ///< wait for a process closing its pipes

std::string SelfExecutable() {
  char buffer[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  if (n <= 0) throw std::runtime_error("cannot read /proc/self/exe");
  return std::string(buffer, static_cast<std::size_t>(n));
}

/// In the forked child: own process group (terminal Ctrl-C reaches only the batch, which then
/// stops its workers), die with the parent, stdin from /dev/null, then exec. Only
/// async-signal-safe calls here.
[[noreturn]] void ExecWorker(char* const* argv, int out_fd, int err_fd, pid_t parent) {
  ::setpgid(0, 0);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(127);
  const int null_fd = ::open("/dev/null", O_RDONLY);
  if (null_fd >= 0) ::dup2(null_fd, STDIN_FILENO);
  ::dup2(out_fd, STDOUT_FILENO);
  ::dup2(err_fd, STDERR_FILENO);
  ::execv(argv[0], argv);
  constexpr char kMessage[] = "dgap bench: cannot execute the worker\n";
  [[maybe_unused]] const ssize_t ignored = ::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
  ::_exit(127);
}

void CloseFd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

/// The end of a worker's stderr, trimmed, for a reason line.
std::string TailText(const std::string& tail) {
  std::string text = tail.size() > kStderrTail ? tail.substr(tail.size() - kStderrTail) : tail;
  const std::size_t last = text.find_last_not_of(" \t\r\n");
  text.erase(last == std::string::npos ? 0 : last + 1);
  return text.empty() ? "" : ": " + text;
}

bool IsJsonObject(const std::string& text) {
  const json parsed = json::parse(text, nullptr, false);
  return !parsed.is_discarded() && parsed.is_object();
}

}  // namespace

WorkerCommand SelfRunCommand(std::vector<std::string> extra_args) {
  return [exe = SelfExecutable(), extra = std::move(extra_args)](const EpisodeSpec& e) {
    std::vector<std::string> argv = {exe, "run", e.scenario_file, "--planner", e.planner};
    if (!e.map.empty()) {
      argv.push_back("--map");
      argv.push_back(e.map);
    }
    argv.insert(argv.end(), extra.begin(), extra.end());
    for (const std::string& set : e.sets) {  // after the batch's own: a sweep cell wins
      argv.push_back("--set");
      argv.push_back(set);
    }
    return argv;
  };
}

std::string WorkerFailure(int wait_status, bool timed_out, double timeout_wall,
                          const std::string& stdout_text, const std::string& stderr_tail) {
  if (timed_out) return fmt::format("wall-time limit exceeded ({:g} s): killed", timeout_wall);
  if (WIFSIGNALED(wait_status)) {
    const int sig = WTERMSIG(wait_status);
    return fmt::format("killed by signal {} ({}){}", sig, ::strsignal(sig), TailText(stderr_tail));
  }
  const int code = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;
  if (code != 0) return fmt::format("exit code {}{}", code, TailText(stderr_tail));
  if (!IsJsonObject(stdout_text)) {
    return "exit code 0 but no JSON record on stdout" + TailText(stderr_tail);
  }
  return "";
}

ProcessLauncher::ProcessLauncher(WorkerCommand command, double timeout_wall,
                                 std::function<bool()> interrupted)
    : command_(std::move(command)),
      timeout_wall_(timeout_wall),
      interrupted_(std::move(interrupted)) {}

ProcessLauncher::~ProcessLauncher() { KillAll(); }

void ProcessLauncher::Start(std::size_t id, const EpisodeSpec& episode) {
  std::vector<std::string> args = command_(episode);
  assert(!args.empty());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int out[2];
  int err[2];
  if (::pipe2(out, O_CLOEXEC) != 0) throw std::runtime_error("pipe2 failed");
  if (::pipe2(err, O_CLOEXEC) != 0) {
    ::close(out[0]);
    ::close(out[1]);
    throw std::runtime_error("pipe2 failed");
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) ExecWorker(argv.data(), out[1], err[1], parent);
  ::setpgid(pid, pid);  // also here: whichever of parent and child runs first
  ::close(out[1]);
  ::close(err[1]);
  Worker worker;
  worker.id = id;
  worker.pid = pid;
  worker.out_fd = out[0];
  worker.err_fd = err[0];
  worker.start = Clock::now();
  workers_.push_back(std::move(worker));
}

std::optional<FinishedEpisode> ProcessLauncher::WaitAny() {
  assert(!workers_.empty());
  for (;;) {
    bool closing = false;
    for (std::size_t i = 0; i < workers_.size(); ++i) {
      Worker& w = workers_[i];
      if (w.out_fd >= 0 || w.err_fd >= 0) continue;
      if (::waitpid(w.pid, &w.status, WNOHANG) == w.pid) return Reap(i);
      closing = true;
    }
    if (interrupted_ && interrupted_()) {
      KillAll();
      return std::nullopt;
    }
    KillOverdue();
    PollOnce(closing ? kExitSlice : kPollSlice);
  }
}

void ProcessLauncher::PollOnce(std::chrono::milliseconds max_wait) {
  std::vector<pollfd> fds;
  std::vector<int*> owners;
  for (auto& w : workers_) {
    for (int* fd : {&w.out_fd, &w.err_fd}) {
      if (*fd < 0) continue;
      fds.push_back({*fd, POLLIN, 0});
      owners.push_back(fd);
    }
  }
  if (::poll(fds.data(), fds.size(), static_cast<int>(max_wait.count())) <= 0) return;
  char buffer[65536];
  for (std::size_t k = 0; k < fds.size(); ++k) {
    if (fds[k].revents == 0) continue;
    const ssize_t n = ::read(fds[k].fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      CloseFd(*owners[k]);
      continue;
    }
    for (auto& w : workers_) {
      if (&w.out_fd == owners[k]) w.out.append(buffer, static_cast<std::size_t>(n));
      if (&w.err_fd == owners[k]) {
        w.err_tail.append(buffer, static_cast<std::size_t>(n));
        if (w.err_tail.size() > 2 * kStderrTail)
          w.err_tail.erase(0, w.err_tail.size() - kStderrTail);
      }
    }
  }
}

void ProcessLauncher::KillOverdue() {
  const auto limit = std::chrono::duration<double>(timeout_wall_);
  for (auto& w : workers_) {
    if (w.timed_out || Clock::now() - w.start <= limit) continue;
    ::kill(-w.pid, SIGKILL);
    ::kill(w.pid, SIGKILL);
    w.timed_out = true;
    CloseFd(w.out_fd);  // a grandchild outside the group must not keep the episode open
    CloseFd(w.err_fd);
  }
}

FinishedEpisode ProcessLauncher::Reap(std::size_t index) {
  Worker w = std::move(workers_[index]);
  workers_.erase(workers_.begin() + static_cast<std::ptrdiff_t>(index));
  FinishedEpisode finished;
  finished.id = w.id;
  finished.wall_time = std::chrono::duration<double>(Clock::now() - w.start).count();
  finished.error = WorkerFailure(w.status, w.timed_out, timeout_wall_, w.out, w.err_tail);
  if (finished.error.empty()) finished.record = json::parse(w.out);
  return finished;
}

void ProcessLauncher::KillAll() {
  for (auto& w : workers_) {
    ::kill(-w.pid, SIGKILL);
    ::kill(w.pid, SIGKILL);
    CloseFd(w.out_fd);
    CloseFd(w.err_fd);
    while (::waitpid(w.pid, &w.status, 0) < 0 && errno == EINTR) {
    }
  }
  workers_.clear();
}

}  // namespace dgap::tools
