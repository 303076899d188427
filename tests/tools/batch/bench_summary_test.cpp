// SPDX-License-Identifier: MIT
#include "dgap/tools/bench_summary.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/bench_test_support.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

json Episode(const std::string& world, const std::string& planner, const std::string& outcome,
             int collisions, double time_to_goal, double plan_mean, int calls) {
  return {{"episode_key", planner + "/" + world + "/" + std::to_string(time_to_goal)},
          {"world", world},
          {"planner", planner},
          {"outcome", outcome},
          {"collisions", outcome == "error" ? json(nullptr) : json(collisions)},
          {"time_to_goal", outcome == "timeout" ? json(nullptr) : json(time_to_goal)},
          {"path_length", 2.0 * time_to_goal},
          {"planner_time",
           {{"mean", plan_mean}, {"p95", 2 * plan_mean}, {"max", 0.1}, {"count", calls}}}};
}

std::vector<json> Records() {
  return {Episode("hospital", "path", "success", 0, 30.0, 0.001, 100),
          Episode("hospital", "path", "collision", 3, 40.0, 0.004, 300),
          Episode("hospital", "path", "timeout", 1, 0.0, 0.001, 100),
          Episode("hospital", "path", "error", 0, 1.0, 0.0, 0),
          Episode("empty", "path", "success", 0, 20.0, 0.002, 50)};
}

TEST(Summarise, ComputesRatesMeansAndCallWeightedPlanningTime) {
  const json s = Summarise(Records());
  EXPECT_EQ(s["episodes"], 5);
  ASSERT_EQ(s["worlds"].size(), 2u);
  EXPECT_EQ(s["worlds"][0]["world"], "empty");
  const json row = s["worlds"][1]["planners"][0];
  EXPECT_EQ(row["planner"], "path");
  EXPECT_EQ(row["episodes"], 4);
  EXPECT_DOUBLE_EQ(row["success_percent"].get<double>(), 25.0);
  EXPECT_DOUBLE_EQ(row["collision_percent"].get<double>(), 25.0);
  EXPECT_DOUBLE_EQ(row["timeout_percent"].get<double>(), 25.0);
  EXPECT_DOUBLE_EQ(row["error_percent"].get<double>(), 25.0);
  EXPECT_DOUBLE_EQ(row["mean_collisions"].get<double>(), 4.0 / 3.0);  // errors excluded
  EXPECT_DOUBLE_EQ(row["mean_time_to_goal"].get<double>(), 30.0);     // successes only
  EXPECT_DOUBLE_EQ(row["mean_path_length"].get<double>(), 60.0);
  EXPECT_NEAR(row["planning_time_mean_ms"].get<double>(), 1000.0 * (0.1 + 1.2 + 0.1) / 500, 1e-9);
  EXPECT_NEAR(row["planning_time_p95_ms"].get<double>(), 2000.0 * (0.1 + 1.2 + 0.1) / 500, 1e-9);
}

TEST(Summarise, EveryMetricTheRecordsHoldGetsMeanMedianAndABootstrapInterval) {
  const json s = Summarise(Records());
  const json metrics = s["worlds"][1]["planners"][0]["metrics"];
  // time_to_goal and path_length are summarised over the successes (one: 30 s, 60 m).
  EXPECT_EQ(metrics["time_to_goal"]["n"], 1);
  EXPECT_DOUBLE_EQ(metrics["time_to_goal"]["mean"].get<double>(), 30.0);
  EXPECT_DOUBLE_EQ(metrics["path_length"]["ci95"][0].get<double>(), 60.0);
  EXPECT_DOUBLE_EQ(metrics["path_length"]["ci95"][1].get<double>(), 60.0);
  EXPECT_FALSE(metrics.contains("min_ttc"));  // not in these records
  // Seeded: the same records give the same intervals.
  EXPECT_EQ(Summarise(Records()), s);
  const std::string md = SummaryMarkdown(s);
  EXPECT_THAT(md, HasSubstr("| metric | unit | path |"));
  EXPECT_THAT(md, HasSubstr("| `time_to_goal` | s | 30 (30–30), 30 |"));
}

TEST(Summarise, MissingQuantitiesAreNull) {
  const json s = Summarise({Episode("w", "path", "timeout", 0, 0.0, 0.0, 0)});
  const json row = s["worlds"][0]["planners"][0];
  EXPECT_TRUE(row["mean_time_to_goal"].is_null());
  EXPECT_TRUE(row["planning_time_mean_ms"].is_null());
}

TEST(SummaryMarkdown, HasATablePerWorldWithEveryColumn) {
  const std::string md = SummaryMarkdown(Summarise(Records()));
  EXPECT_THAT(md, HasSubstr("## empty\n"));
  EXPECT_THAT(md, HasSubstr("## hospital\n"));
  EXPECT_THAT(md, HasSubstr("| planner | episodes | success % | success 95 % CI | collision % | "
                            "timeout % | error % | "
                            "collisions / trial | time to goal [s] | path length [m] | "
                            "planning mean [ms] | planning p95 [ms] |"));
  EXPECT_THAT(md, HasSubstr("| path | 4 | 25.0 | 4.6–69.9 | 25.0 | 25.0 | 25.0 | 1.33 | 30.0 | "
                            "60.0 | 2.80 | 5.60 |"));
  EXPECT_THAT(md, HasSubstr("| path | 1 | 100.0 | 20.7–100.0 | 0.0 | 0.0 | 0.0 | 0.00 | 20.0 | "
                            "40.0 | 2.00 | 4.00 |"));
}

TEST(WriteSummary, WritesMarkdownAndJson) {
  const std::string dir = test::TempDir("summary_write");
  WriteSummary(dir, Records());
  EXPECT_THAT(test::ReadText(dir + "/summary.md"), HasSubstr("# Benchmark summary"));
  EXPECT_EQ(json::parse(test::ReadText(dir + "/summary.json"))["episodes"], 5);
}

}  // namespace
}  // namespace dgap::tools
