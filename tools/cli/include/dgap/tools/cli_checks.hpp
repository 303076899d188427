// SPDX-License-Identifier: MIT
#pragma once

// CLI11 validators with messages a user can act on (CLI11's own print the limits of double).

#include <CLI/CLI.hpp>
#include <limits>
#include <string>
#include <vector>

#include "nlohmann/json.hpp"

namespace dgap::tools {

/// A seed: decimal digits only, at most 2^64 - 1 (CLI11 would wrap `-1` to 2^64 - 1).
CLI::Validator SeedText();
/// A name of the planner registry ("unknown planner 'x'; available: dgap, …").
CLI::Validator PlannerName();
/// "`what`:" and one line per planner of the registry (name and description), for `--help`.
std::string PlannersOptionHelp(const std::string& what);
/// A finite number > 0.
CLI::Validator PositiveValue();
/// A finite number >= 0.
CLI::Validator NonNegativeValue();
/// A decimal integer in [lo, hi] (for an `int` option: CLI11 would report "Could not convert").
CLI::Validator IntegerValue(long long lo, long long hi = std::numeric_limits<int>::max());

/// The error for an empty item in a comma-separated list option (`--planners a,`, `--worlds
/// ,hospital`) anywhere in the command line, "" when there is none. CLI11 drops empty items
/// while it splits, so this looks at the words as the user wrote them.
/// `args`: the words after the program name.
std::string EmptyListItemError(const std::vector<std::string>& args);

/// Creates the output folder `dir` given by `option` (with parents) unless it exists.
/// @throws InputError naming the option when it exists as something else, cannot be made or
/// cannot be written.
void PrepareOutputFolder(const std::string& dir, const std::string& option);

/// An advisory lock (flock) on an output folder for as long as it lives, so that two batches
/// never write into one folder: the second is refused with the holder's pid. The lock file
/// `dir/.dgap.lock` holds that pid; the kernel drops the lock when the holder exits, however it
/// exits, and worker processes do not inherit it.
class OutputFolderLock {
 public:
  /// @throws InputError naming `option` when another process holds the lock or the lock file
  /// cannot be made.
  OutputFolderLock(const std::string& dir, const std::string& option);
  ~OutputFolderLock();
  OutputFolderLock(const OutputFolderLock&) = delete;
  OutputFolderLock& operator=(const OutputFolderLock&) = delete;

 private:
  int fd_{-1};
};

/// "N episodes ended in an error:" and one line per error record (its key and reason); "" when
/// there are none. `bench` and `check` exit 1 when it is not empty.
std::string DescribeErrorRecords(const std::vector<nlohmann::json>& records);

/// One line per record in which a CPU-time guard bound (a `*_status.cpu_time` counter above
/// 0): its result depends on the machine's load, not only on the inputs. "" when none.
std::string DescribeCpuBudgetHits(const std::vector<nlohmann::json>& records);

}  // namespace dgap::tools
