// SPDX-License-Identifier: MIT
#include "dgap/tools/compare.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dgap/sim/input_error.hpp"

namespace dgap::tools {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

json Episode(const std::string& planner, const std::string& scenario, const std::string& outcome,
             double time_to_goal) {
  const bool reached = outcome != "timeout";
  return {{"episode_key", planner + "/w/" + scenario},
          {"planner", planner},
          {"world", "w"},
          {"scenario", scenario},
          {"outcome", outcome},
          {"reached_goal", reached},
          {"time_to_goal", reached ? json(time_to_goal) : json(nullptr)},
          {"path_length", reached ? json(time_to_goal / 2.0) : json(nullptr)}};
}

std::vector<json> Records() {
  // a succeeds on s0..s4, b on s0..s2; b is 1..3 s slower where both finish.
  return {Episode("a", "s0", "success", 10),    Episode("b", "s0", "success", 11),
          Episode("a", "s1", "success", 20),    Episode("b", "s1", "success", 22),
          Episode("a", "s2", "success", 30),    Episode("b", "s2", "success", 33),
          Episode("a", "s3", "success", 40),    Episode("b", "s3", "timeout", 0),
          Episode("a", "s4", "success", 50),    Episode("b", "s4", "collision", 54),
          Episode("a", "only_a", "success", 5), Episode("c", "s0", "success", 1)};
}

TEST(ComparePlanners, PairsByScenarioAndTestsSuccessAndEachMetric) {
  const json c = ComparePlanners(Records(), "a", Records(), "b");
  EXPECT_EQ(c["pairs"], 5);
  EXPECT_EQ(c["success"]["a_successes"], 5);
  EXPECT_EQ(c["success"]["b_successes"], 3);
  EXPECT_EQ(c["success"]["a_only"], 2);
  EXPECT_EQ(c["success"]["b_only"], 0);
  EXPECT_DOUBLE_EQ(c["success"]["p_value"].get<double>(), 0.5);  // 2·(½)²
  ASSERT_EQ(c["metrics"].size(), 2u);  // time_to_goal and path_length are in the records
  const json& t = c["metrics"][0];
  EXPECT_EQ(t["metric"], "time_to_goal");
  EXPECT_EQ(t["pairs"], 4);  // s0..s2 and s4 (a collision still reached the goal)
  EXPECT_DOUBLE_EQ(t["mean_a"].get<double>(), 27.5);
  EXPECT_DOUBLE_EQ(t["mean_b"].get<double>(), 30.0);
  EXPECT_DOUBLE_EQ(t["median_difference"].get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(t["p_value"].get<double>(), 2.0 / 16.0);  // all four positive, exact
  EXPECT_DOUBLE_EQ(t["p_holm"].get<double>(), 2.0 * 2.0 / 16.0);
}

TEST(ComparePlanners, NoSharedScenarioIsAnError) {
  EXPECT_THROW(ComparePlanners(Records(), "a", Records(), "nobody"), sim::InputError);
}

TEST(CompareOutput, TerminalTableAndMarkdownNameTheTests) {
  const json c = ComparePlanners(Records(), "a", Records(), "b");
  const std::string table = CompareTable(c);
  EXPECT_THAT(table, HasSubstr("a vs b: 5 paired episodes"));
  EXPECT_THAT(table, HasSubstr("exact McNemar p = 0.5000"));
  EXPECT_THAT(table, HasSubstr("time_to_goal [s]"));
  const std::string md = CompareMarkdown(c);
  EXPECT_THAT(md, HasSubstr("# a vs b"));
  EXPECT_THAT(md, HasSubstr("| `time_to_goal` | s | 4 | 27.5 | 30 | 2.5 | 0.1250 | 0.2500 |"));
}

}  // namespace
}  // namespace dgap::tools
