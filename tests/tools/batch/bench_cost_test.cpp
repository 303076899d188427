// SPDX-License-Identifier: MIT
#include "dgap/tools/bench_cost.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace dgap::tools {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

json Record(const std::string& planner, double worker, double total, double planning,
            double duration) {
  return {{"planner", planner},
          {"world", "hospital"},
          {"worker_wall_time", worker},
          {"duration", duration},
          {"stage_seconds", {{"total", total}, {"planning", planning}, {"physics", 0.1}}}};
}

TEST(CostByPlanner, SumsEachPlannersEpisodesInRegistryOrder) {
  const std::vector<json> records = {Record("mpc", 10.0, 9.0, 4.0, 300.0),
                                     Record("dgap", 1.5, 1.25, 0.25, 60.0),
                                     Record("mpc", 2.0, 1.5, 0.5, 30.0),
                                     {{"planner", "dgap"}, {"outcome", "error"}}};
  const std::vector<PlannerCost> costs = CostByPlanner(records);
  ASSERT_EQ(costs.size(), 2u);
  EXPECT_EQ(costs[0].planner, "dgap");  // the registry lists dgap before mpc
  EXPECT_EQ(costs[0].episodes, 2);      // the error record counts, with no seconds
  EXPECT_DOUBLE_EQ(costs[0].worker_seconds, 1.5);
  EXPECT_EQ(costs[1].planner, "mpc");
  EXPECT_EQ(costs[1].episodes, 2);
  EXPECT_DOUBLE_EQ(costs[1].worker_seconds, 12.0);
  EXPECT_DOUBLE_EQ(costs[1].episode_seconds, 10.5);
  EXPECT_DOUBLE_EQ(costs[1].planning_seconds, 4.5);
  EXPECT_DOUBLE_EQ(costs[1].simulated_seconds, 330.0);
}

TEST(CostTable, ListsEveryPlannerATotalAndTheBatchWallTime) {
  const std::vector<PlannerCost> costs =
      CostByPlanner({Record("dgap", 1.5, 1.25, 0.25, 60.0), Record("mpc", 12.0, 10.5, 4.5, 330.0)});
  const std::string table = CostTable(costs, 7.25, 2);
  EXPECT_THAT(table, HasSubstr("batch wall time 7.2 s with -j 2\n"));
  EXPECT_THAT(table, HasSubstr("worker [s]"));
  EXPECT_THAT(table, ::testing::ContainsRegex("dgap +1 +1\\.5 +1\\.2 +0\\.2 +60\n"));
  EXPECT_THAT(table, ::testing::ContainsRegex("mpc +1 +12\\.0 +10\\.5 +4\\.5 +330\n"));
  EXPECT_THAT(table, ::testing::ContainsRegex("total +2 +13\\.5 +11\\.8 +4\\.8 +390\n"));
  EXPECT_THAT(CostTable(costs, 0.0, 0), ::testing::Not(HasSubstr("batch wall")));
}

}  // namespace
}  // namespace dgap::tools
