// SPDX-License-Identifier: MIT
#pragma once

// The EpisodeLaunchers of production: episodes in worker processes (fork + exec, never a bare
// fork: Ipopt/MUMPS is not thread-safe and forking after its initialisation is unsafe, exec
// starts clean), so a crashing or hung episode costs only itself.
// - WorkerPool (`dgap bench`, `dgap check`): long-lived `dgap worker` processes, each fed one
//   episode per line on its stdin and answering with one record line on its stdout; a worker
//   that dies or overruns the wall-time limit takes only its current episode with it and is
//   replaced for the next one.
// - ProcessLauncher: one process per episode running any command (tests, foreign workers).

#include <sys/types.h>

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "dgap/tools/bench.hpp"

namespace dgap::tools {

/// The argv of the worker for one episode.
using WorkerCommand = std::function<std::vector<std::string>(const EpisodeSpec&)>;

/// `/proc/self/exe run SCENARIO --planner P [--map MAP] [EXTRA...] [--set KEY=VALUE...]`: the
/// batch's override options (`extra_args`), then the episode's sweep cell.
WorkerCommand SelfRunCommand(std::vector<std::string> extra_args = {});

/// The `dgap run` arguments of one episode after the subcommand, as SelfRunCommand's.
using RunArguments = std::function<std::vector<std::string>(const EpisodeSpec&)>;

/// `SCENARIO --planner P [--map MAP] [EXTRA...] [--set KEY=VALUE...]`.
RunArguments SelfRunArguments(std::vector<std::string> extra_args = {});

/// `{/proc/self/exe, "worker"}`: this very binary as a WorkerPool worker.
std::vector<std::string> SelfWorker();

/// Why a worker produced no record, from its wait status and output; "" when `stdout_text`
/// holds its record. `stderr_tail` is appended to the reason.
std::string WorkerFailure(int wait_status, bool timed_out, double timeout_wall,
                          const std::string& stdout_text, const std::string& stderr_tail);

class ProcessLauncher final : public EpisodeLauncher {
 public:
  /// @param timeout_wall a worker running longer is killed (SIGKILL) [s]
  /// @param interrupted polled while waiting; true abandons the batch (workers are killed)
  ProcessLauncher(WorkerCommand command, double timeout_wall,
                  std::function<bool()> interrupted = {});
  ~ProcessLauncher() override;
  ProcessLauncher(const ProcessLauncher&) = delete;
  ProcessLauncher& operator=(const ProcessLauncher&) = delete;

  void Start(std::size_t id, const EpisodeSpec& episode) override;
  std::optional<FinishedEpisode> WaitAny() override;

 private:
  struct Worker {
    std::size_t id{0};
    pid_t pid{-1};
    int out_fd{-1};
    int err_fd{-1};
    std::string out;
    std::string err_tail;  ///< the last bytes of stderr
    std::chrono::steady_clock::time_point start;
    bool timed_out{false};
    int status{0};  ///< wait status once reaped
  };

  /// Reads what the workers wrote, waiting at most `max_wait`.
  void PollOnce(std::chrono::milliseconds max_wait);
  /// Kills the workers past the wall-time limit.
  void KillOverdue();
  /// Removes a worker that has exited and closed its pipes.
  FinishedEpisode Reap(std::size_t index);
  void KillAll();

  WorkerCommand command_;
  double timeout_wall_;
  std::function<bool()> interrupted_;
  std::vector<Worker> workers_;
};

/// The reply line a worker writes when an episode ended without a record (bad input, a failure):
/// {"dgap_worker_exit": CODE}, CODE being what `dgap run` would have exited with; the message
/// went to the worker's stderr first, as `dgap run` prints it.
std::string WorkerExitLine(int exit_code);

class WorkerPool final : public EpisodeLauncher {
 public:
  /// @param worker argv of a worker (e.g. {"/proc/self/exe", "worker"}): reads one JSON array of
  ///   `run` arguments per stdin line, answers one line on stdout per episode (a record or a
  ///   WorkerExitLine), exits at end of input
  /// @param arguments the arguments line of each episode
  /// @param timeout_wall an episode running longer is killed with its worker (SIGKILL) [s]
  /// @param interrupted polled while waiting; true abandons the batch (workers are killed)
  WorkerPool(std::vector<std::string> worker, RunArguments arguments, double timeout_wall,
             std::function<bool()> interrupted = {});
  ~WorkerPool() override;
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  void Start(std::size_t id, const EpisodeSpec& episode) override;
  std::optional<FinishedEpisode> WaitAny() override;

  /// Worker processes started so far (the first ones and every replacement).
  int workers_started() const { return workers_started_; }

 private:
  struct Worker {
    pid_t pid{-1};
    int in_fd{-1};
    int out_fd{-1};
    int err_fd{-1};
    bool busy{false};
    std::size_t id{0};  ///< the episode it runs while busy
    std::string out;
    std::string err_tail;  ///< the last bytes of stderr since its episode started
    std::chrono::steady_clock::time_point start;
    bool timed_out{false};
  };

  Worker Spawn();
  /// The finished episode of a busy worker whose reply line is complete, else nullopt.
  std::optional<FinishedEpisode> TakeReply(Worker& w);
  /// Reads what the workers wrote, waiting at most `max_wait`.
  void PollOnce(std::chrono::milliseconds max_wait);
  void KillOverdue();
  /// Removes a reaped worker; its episode (when busy) becomes an error.
  std::optional<FinishedEpisode> Retire(std::size_t index, int wait_status);
  void KillAll();

  std::vector<std::string> worker_;
  RunArguments arguments_;
  double timeout_wall_;
  std::function<bool()> interrupted_;
  std::vector<Worker> workers_;
  int workers_started_{0};
};

}  // namespace dgap::tools
