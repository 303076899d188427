// SPDX-License-Identifier: MIT
#include "dgap/tools/bench_launcher.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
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
/// stops its workers), die with the parent, stdin from `in_fd` (/dev/null when -1), then exec.
/// Only async-signal-safe calls here.
[[noreturn]] void ExecWorker(char* const* argv, int in_fd, int out_fd, int err_fd, pid_t parent) {
  ::setpgid(0, 0);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(127);
  const int stdin_fd = in_fd >= 0 ? in_fd : ::open("/dev/null", O_RDONLY);
  if (stdin_fd >= 0) ::dup2(stdin_fd, STDIN_FILENO);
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

/// Appends a read of a worker's stderr to its tail, keeping the last bytes only.
void AppendTail(std::string* tail, const char* data, std::size_t n) {
  tail->append(data, n);
  if (tail->size() > 2 * kStderrTail) tail->erase(0, tail->size() - kStderrTail);
}

/// A pipe pair, both ends close-on-exec (dup2 in the child clears the flag on the copy).
std::array<int, 2> Pipe() {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("pipe2 failed: ") + std::strerror(errno));
  }
  return {fds[0], fds[1]};
}

constexpr const char* kWorkerExitKey = "dgap_worker_exit";

/// One of a worker's output pipes and where its bytes go: all of them (`tail` false) or the
/// last ones (true).
struct Stream {
  int* fd;
  std::string* text;
  bool tail;
};

/// One poll over `streams`, waiting at most `max_wait`; a stream at end of file is closed.
void PollStreams(const std::vector<Stream>& streams, std::chrono::milliseconds max_wait) {
  std::vector<pollfd> fds;
  std::vector<const Stream*> owners;
  for (const Stream& s : streams) {
    if (*s.fd < 0) continue;
    fds.push_back({*s.fd, POLLIN, 0});
    owners.push_back(&s);
  }
  if (::poll(fds.data(), fds.size(), static_cast<int>(max_wait.count())) <= 0) return;
  char buffer[65536];
  for (std::size_t k = 0; k < fds.size(); ++k) {
    if (fds[k].revents == 0) continue;
    const ssize_t n = ::read(fds[k].fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      CloseFd(*owners[k]->fd);
      continue;
    }
    if (owners[k]->tail) {
      AppendTail(owners[k]->text, buffer, static_cast<std::size_t>(n));
    } else {
      owners[k]->text->append(buffer, static_cast<std::size_t>(n));
    }
  }
}

/// Kills a worker's process group and the worker, and closes its pipes: a grandchild outside
/// the group must not keep them open.
void KillWorker(pid_t pid, std::initializer_list<int*> fds) {
  ::kill(-pid, SIGKILL);
  ::kill(pid, SIGKILL);
  for (int* fd : fds) CloseFd(*fd);
}

void WaitFor(pid_t pid, int* status) {
  while (::waitpid(pid, status, 0) < 0 && errno == EINTR) {
  }
}

}  // namespace

RunArguments SelfRunArguments(std::vector<std::string> extra_args) {
  return [extra = std::move(extra_args)](const EpisodeSpec& e) {
    std::vector<std::string> args = {e.scenario_file, "--planner", e.planner};
    if (!e.map.empty()) {
      args.push_back("--map");
      args.push_back(e.map);
    }
    args.insert(args.end(), extra.begin(), extra.end());
    for (const std::string& set : e.sets) {  // after the batch's own: a sweep cell wins
      args.push_back("--set");
      args.push_back(set);
    }
    return args;
  };
}

std::vector<std::string> SelfWorker() { return {SelfExecutable(), "worker"}; }

std::string WorkerExitLine(int exit_code) { return json{{kWorkerExitKey, exit_code}}.dump(); }

WorkerCommand SelfRunCommand(std::vector<std::string> extra_args) {
  return [exe = SelfExecutable(),
          args = SelfRunArguments(std::move(extra_args))](const EpisodeSpec& e) {
    std::vector<std::string> argv = {exe, "run"};
    const std::vector<std::string> tail = args(e);
    argv.insert(argv.end(), tail.begin(), tail.end());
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
  if (pid == 0) ExecWorker(argv.data(), -1, out[1], err[1], parent);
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
  std::vector<Stream> streams;
  for (auto& w : workers_) {
    streams.push_back({&w.out_fd, &w.out, false});
    streams.push_back({&w.err_fd, &w.err_tail, true});
  }
  PollStreams(streams, max_wait);
}

void ProcessLauncher::KillOverdue() {
  const auto limit = std::chrono::duration<double>(timeout_wall_);
  for (auto& w : workers_) {
    if (w.timed_out || Clock::now() - w.start <= limit) continue;
    KillWorker(w.pid, {&w.out_fd, &w.err_fd});
    w.timed_out = true;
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
    KillWorker(w.pid, {&w.out_fd, &w.err_fd});
    WaitFor(w.pid, &w.status);
  }
  workers_.clear();
}

WorkerPool::WorkerPool(std::vector<std::string> worker, RunArguments arguments, double timeout_wall,
                       std::function<bool()> interrupted)
    : worker_(std::move(worker)),
      arguments_(std::move(arguments)),
      timeout_wall_(timeout_wall),
      interrupted_(std::move(interrupted)) {
  assert(!worker_.empty());
  // A worker that died between episodes must fail the write of the next one, not kill the batch.
  ::signal(SIGPIPE, SIG_IGN);
}

WorkerPool::~WorkerPool() { KillAll(); }

WorkerPool::Worker WorkerPool::Spawn() {
  std::vector<char*> argv;
  for (auto& a : worker_) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::array<int, 2> in = Pipe();
  const std::array<int, 2> out = Pipe();
  const std::array<int, 2> err = Pipe();
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) ExecWorker(argv.data(), in[0], out[1], err[1], parent);
  ::setpgid(pid, pid);  // also here: whichever of parent and child runs first
  for (int fd : {in[0], out[1], err[1]}) ::close(fd);
  ++workers_started_;
  Worker w;
  w.pid = pid;
  w.in_fd = in[1];
  w.out_fd = out[0];
  w.err_fd = err[0];
  return w;
}

namespace {

/// Writes all of `text` to `fd`; false when the reader is gone.
bool WriteAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

void WorkerPool::Start(std::size_t id, const EpisodeSpec& episode) {
  const std::string line = json(arguments_(episode)).dump() + "\n";
  // An idle worker, else a new one. A worker that died while idle fails the write: it is
  // replaced by a new one, which takes the line.
  auto idle = std::find_if(workers_.begin(), workers_.end(), [](const Worker& w) {
    return !w.busy && w.in_fd >= 0 && w.out_fd >= 0;
  });
  if (idle != workers_.end() && !WriteAll(idle->in_fd, line)) {
    KillWorker(idle->pid, {&idle->in_fd, &idle->out_fd, &idle->err_fd});
    int status = 0;
    WaitFor(idle->pid, &status);
    workers_.erase(idle);
    idle = workers_.end();
  }
  if (idle == workers_.end()) {
    workers_.push_back(Spawn());
    idle = workers_.end() - 1;
    if (!WriteAll(idle->in_fd, line)) {
      throw std::runtime_error("dgap bench: a new worker closed its input at once");
    }
  }
  idle->busy = true;
  idle->id = id;
  idle->start = Clock::now();
  idle->err_tail.clear();
  idle->timed_out = false;
}

std::optional<FinishedEpisode> WorkerPool::WaitAny() {
  for (;;) {
    for (Worker& w : workers_) {
      if (std::optional<FinishedEpisode> f = TakeReply(w)) return f;
    }
    bool closing = false;
    for (std::size_t i = 0; i < workers_.size(); ++i) {
      Worker& w = workers_[i];
      if (w.out_fd >= 0 || w.err_fd >= 0) continue;
      int status = 0;
      if (::waitpid(w.pid, &status, WNOHANG) != w.pid) {
        closing = true;
        continue;
      }
      const bool busy = w.busy;
      std::optional<FinishedEpisode> f = Retire(i, status);
      if (busy) return f;
      --i;
    }
    if (interrupted_ && interrupted_()) {
      KillAll();
      return std::nullopt;
    }
    KillOverdue();
    PollOnce(closing ? kExitSlice : kPollSlice);
  }
}

std::optional<FinishedEpisode> WorkerPool::TakeReply(Worker& w) {
  if (!w.busy || w.timed_out) return std::nullopt;
  const std::size_t end = w.out.find('\n');
  if (end == std::string::npos) return std::nullopt;
  const std::string line = w.out.substr(0, end);
  w.out.erase(0, end + 1);
  w.busy = false;
  // The worker wrote its stderr before its reply: what it said about this episode is in the
  // pipe now.
  while (w.err_fd >= 0) {
    pollfd p{w.err_fd, POLLIN, 0};
    if (::poll(&p, 1, 0) <= 0) break;
    PollStreams({{&w.err_fd, &w.err_tail, true}}, std::chrono::milliseconds(0));
  }
  FinishedEpisode finished;
  finished.id = w.id;
  finished.wall_time = std::chrono::duration<double>(Clock::now() - w.start).count();
  const json reply = json::parse(line, nullptr, false);
  if (reply.is_object() && reply.contains(kWorkerExitKey) && reply.size() == 1) {
    finished.error =
        fmt::format("exit code {}{}", reply[kWorkerExitKey].dump(), TailText(w.err_tail));
  } else if (reply.is_object()) {
    finished.record = reply;
  } else {
    finished.error = WorkerFailure(0, false, timeout_wall_, line, w.err_tail);
  }
  return finished;
}

void WorkerPool::PollOnce(std::chrono::milliseconds max_wait) {
  std::vector<Stream> streams;
  for (auto& w : workers_) {
    streams.push_back({&w.out_fd, &w.out, false});
    streams.push_back({&w.err_fd, &w.err_tail, true});
  }
  PollStreams(streams, max_wait);
}

void WorkerPool::KillOverdue() {
  const auto limit = std::chrono::duration<double>(timeout_wall_);
  for (auto& w : workers_) {
    if (!w.busy || w.timed_out || Clock::now() - w.start <= limit) continue;
    KillWorker(w.pid, {&w.in_fd, &w.out_fd, &w.err_fd});
    w.timed_out = true;
  }
}

std::optional<FinishedEpisode> WorkerPool::Retire(std::size_t index, int wait_status) {
  Worker w = std::move(workers_[index]);
  workers_.erase(workers_.begin() + static_cast<std::ptrdiff_t>(index));
  CloseFd(w.in_fd);
  if (!w.busy) return std::nullopt;
  FinishedEpisode finished;
  finished.id = w.id;
  finished.wall_time = std::chrono::duration<double>(Clock::now() - w.start).count();
  finished.error = WorkerFailure(wait_status, w.timed_out, timeout_wall_, w.out, w.err_tail);
  if (finished.error.empty()) finished.error = "the worker exited before its reply";
  return finished;
}

void WorkerPool::KillAll() {
  for (auto& w : workers_) {
    KillWorker(w.pid, {&w.in_fd, &w.out_fd, &w.err_fd});
    int status = 0;
    WaitFor(w.pid, &status);
  }
  workers_.clear();
}

}  // namespace dgap::tools
