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

/// Creates the output folder `dir` given by `option` (with parents) unless it exists.
/// @throws InputError naming the option when it exists as something else or cannot be made.
void PrepareOutputFolder(const std::string& dir, const std::string& option);

/// "N episodes ended in an error:" and one line per error record (its key and reason); "" when
/// there are none. `bench` and `check` exit 1 when it is not empty.
std::string DescribeErrorRecords(const std::vector<nlohmann::json>& records);

/// One line per record in which a CPU-time guard bound (a `*_status.cpu_time` counter above
/// 0): its result depends on the machine's load, not only on the inputs. "" when none.
std::string DescribeCpuBudgetHits(const std::vector<nlohmann::json>& records);

}  // namespace dgap::tools
