// SPDX-License-Identifier: MIT
#include "dgap/tools/bench_cost.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "dgap/tools/bench_summary.hpp"

namespace dgap::tools {

using nlohmann::json;

namespace {

double NumberAt(const json& record, const json::json_pointer& pointer) {
  if (!record.contains(pointer)) return 0.0;
  const json& value = record.at(pointer);
  return value.is_number() ? value.get<double>() : 0.0;
}

}  // namespace

std::vector<PlannerCost> CostByPlanner(const std::vector<json>& records) {
  static const json::json_pointer kWorker("/worker_wall_time");
  static const json::json_pointer kTotal("/stage_seconds/total");
  static const json::json_pointer kPlanning("/stage_seconds/planning");
  static const json::json_pointer kDuration("/duration");
  std::map<std::string, PlannerCost> by_planner;
  for (const json& r : records) {
    const std::string planner = r.value("planner", "?");
    PlannerCost& c = by_planner[planner];
    c.planner = planner;
    ++c.episodes;
    c.worker_seconds += NumberAt(r, kWorker);
    c.episode_seconds += NumberAt(r, kTotal);
    c.planning_seconds += NumberAt(r, kPlanning);
    c.simulated_seconds += NumberAt(r, kDuration);
  }
  std::vector<PlannerCost> costs;
  for (auto& entry : by_planner) costs.push_back(std::move(entry.second));
  std::sort(costs.begin(), costs.end(), [](const PlannerCost& a, const PlannerCost& b) {
    return PlannerLess(a.planner, b.planner);
  });
  return costs;
}

std::string CostTable(const std::vector<PlannerCost>& costs, double batch_wall_seconds, int jobs) {
  std::string text;
  if (batch_wall_seconds > 0.0) {
    text += fmt::format("batch wall time {:.1f} s with -j {}\n", batch_wall_seconds, jobs);
  }
  text += fmt::format("{:<24} {:>8} {:>14} {:>15} {:>16} {:>14}\n", "planner", "episodes",
                      "worker [s]", "in-process [s]", "of it plan [s]", "simulated [s]");
  PlannerCost total{.planner = "total"};
  const auto row = [&text](const PlannerCost& c) {
    text +=
        fmt::format("{:<24} {:>8} {:>14.1f} {:>15.1f} {:>16.1f} {:>14.0f}\n", c.planner, c.episodes,
                    c.worker_seconds, c.episode_seconds, c.planning_seconds, c.simulated_seconds);
  };
  for (const PlannerCost& c : costs) {
    row(c);
    total.episodes += c.episodes;
    total.worker_seconds += c.worker_seconds;
    total.episode_seconds += c.episode_seconds;
    total.planning_seconds += c.planning_seconds;
    total.simulated_seconds += c.simulated_seconds;
  }
  row(total);
  return text;
}

}  // namespace dgap::tools
