// SPDX-License-Identifier: MIT
#pragma once

// What a batch cost, per planner: the worker seconds its episodes took (each worker's wall
// time from spawn to record, `worker_wall_time`) and their in-process split
// (`stage_seconds.total`, of it `stage_seconds.planning`), beside the batch's own wall time.
// Printed by `dgap bench` at its end, not written into the summary: it depends on the
// machine's load, the summary does not.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dgap::tools {

/// One planner's cost over the records of a batch. Seconds are sums over its episodes.
struct PlannerCost {
  std::string planner;
  int episodes{0};
  double worker_seconds{0.0};     ///< Σ worker_wall_time [s]
  double episode_seconds{0.0};    ///< Σ stage_seconds.total [s]
  double planning_seconds{0.0};   ///< Σ stage_seconds.planning [s]
  double simulated_seconds{0.0};  ///< Σ duration [s]
};

/// Per planner (the summary's order: registry order, then other names), over all worlds.
/// A record without a number for a field adds nothing to that sum.
std::vector<PlannerCost> CostByPlanner(const std::vector<nlohmann::json>& records);

/// A plain-text table of `costs` with a total row; when `batch_wall_seconds` > 0 a first line
/// states the batch's wall time and its worker parallelism (`jobs`).
std::string CostTable(const std::vector<PlannerCost>& costs, double batch_wall_seconds, int jobs);

}  // namespace dgap::tools
