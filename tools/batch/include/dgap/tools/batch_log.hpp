// SPDX-License-Identifier: MIT
#pragma once

// Batch progress for logs (Slurm, CI) and the default number of worker processes.

#include <optional>
#include <string>

#include "dgap/tools/bench.hpp"

namespace dgap::tools {

/// Decides when a batch without a terminal prints a progress line: after every
/// `every_episodes` finished episodes, or at the first finished episode `every_seconds` after
/// the last line, and at the end. Reads no clock (BatchProgress::elapsed carries the time).
class ProgressLog {
 public:
  ProgressLog(int every_episodes, double every_seconds);
  /// True when `p` (the state after a finished episode) deserves a line; remembers it.
  bool Due(const BatchProgress& p);

 private:
  int every_episodes_;
  double every_seconds_;
  int last_done_{-1};
  double last_elapsed_{0.0};
};

/// The progress display of a batch: on a terminal one line rewritten in place; otherwise (a
/// log file, Slurm, CI) a line per `every_episodes` episodes or per 30 s, prefixed "label: ".
ProgressCallback ProgressPrinter(bool terminal, const std::string& label, int every_episodes);

/// The CPUs this process may use: $SLURM_CPUS_PER_TASK when `slurm_cpus_per_task` is given,
/// else `affinity_cpus` (sched_getaffinity), at least 1.
/// @throws InputError (key SLURM_CPUS_PER_TASK) when that value is not a whole number >= 1.
int UsableCpus(const std::optional<std::string>& slurm_cpus_per_task, int affinity_cpus);
/// UsableCpus() of this process's environment and affinity mask: the default -j.
int UsableCpus();

}  // namespace dgap::tools
