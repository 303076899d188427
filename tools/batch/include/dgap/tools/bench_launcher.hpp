// SPDX-License-Identifier: MIT
#pragma once

// The production EpisodeLauncher: every episode in its own worker process (fork + exec of a
// command, by default this very binary's `dgap run`), its record read from the worker's
// stdout. Crash isolation, and no Ipopt state shared between episodes: Ipopt/MUMPS is not
// thread-safe and forking after its initialisation is unsafe, exec starts clean.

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

}  // namespace dgap::tools
