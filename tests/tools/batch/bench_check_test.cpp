// SPDX-License-Identifier: MIT
// The success-rate gate of `dgap check`.

#include "dgap/tools/bench_check.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace dgap::tools {
namespace {

using nlohmann::json;

json Record(const std::string& planner, const std::string& world, int i,
            const std::string& outcome) {
  const std::string scenario = world + "_" + std::to_string(i);
  return {{"planner", planner},
          {"world", world},
          {"scenario", scenario},
          {"episode_key", planner + "/" + world + "/" + scenario},
          {"outcome", outcome}};
}

/// `successes` successes then collisions, `n` episodes per world.
std::vector<json> Batch(const std::string& planner, const std::string& world, int n,
                        int successes) {
  std::vector<json> out;
  for (int i = 0; i < n; ++i)
    out.push_back(Record(planner, world, i, i < successes ? "success" : "collision"));
  return out;
}

std::vector<json> Join(std::vector<json> a, const std::vector<json>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(BenchCheckTest, LosingOneSuccessPassesLosingTwoFails) {
  const auto baseline = Join(Batch("dgap", "empty", 5, 5), Batch("dgap", "hospital", 5, 4));
  const auto one_less = Join(Batch("dgap", "empty", 5, 4), Batch("dgap", "hospital", 5, 4));
  CheckReport r = CompareWithBaseline(baseline, one_less, "dgap", 1);
  EXPECT_TRUE(r.passed);
  ASSERT_EQ(r.worlds.size(), 2u);
  EXPECT_EQ(r.worlds[0].world, "empty");
  EXPECT_EQ(r.worlds[0].baseline_successes, 5);
  EXPECT_EQ(r.worlds[0].current_successes, 4);
  ASSERT_EQ(r.changes.size(), 1u);
  EXPECT_EQ(r.changes[0], "empty/empty_4: success → collision");

  const auto two_less = Join(Batch("dgap", "empty", 5, 5), Batch("dgap", "hospital", 5, 2));
  r = CompareWithBaseline(baseline, two_less, "dgap", 1);
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(r.worlds[0].passed);
  EXPECT_FALSE(r.worlds[1].passed);
  EXPECT_NE(FormatCheckReport(r, "dgap", 1).find("FAIL"), std::string::npos);
}

TEST(BenchCheckTest, MissingAndErrorEpisodesCountAsFailuresOtherPlannersAreIgnored) {
  const auto baseline = Join(Batch("dgap", "empty", 3, 3), Batch("path", "empty", 3, 0));
  std::vector<json> current = Batch("dgap", "empty", 1, 1);  // two missing
  current.push_back(Record("dgap", "empty", 1, "error"));
  current = Join(current, Batch("path", "empty", 3, 3));  // other planner: ignored
  const CheckReport r = CompareWithBaseline(baseline, current, "dgap", 1);
  ASSERT_EQ(r.worlds.size(), 1u);
  EXPECT_EQ(r.worlds[0].current_successes, 1);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.changes.size(), 2u);
  EXPECT_EQ(r.changes[1], "empty/empty_2: success → missing");
}

TEST(BenchCheckTest, ImprovementsPassAndAreListed) {
  const CheckReport r = CompareWithBaseline(Batch("dgap", "factory", 4, 1),
                                            Batch("dgap", "factory", 4, 4), "dgap", 0);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.changes.size(), 3u);
}

TEST(BenchCheckTest, ChangedTrajectoryHashesAreCountedAndListedWithoutFailing) {
  std::vector<json> baseline = Batch("dgap", "empty", 3, 3);
  std::vector<json> current = baseline;
  for (std::size_t i = 0; i < baseline.size(); ++i) {
    baseline[i]["trajectory_hash"] = "000000000000000" + std::to_string(i);
    current[i]["trajectory_hash"] = baseline[i]["trajectory_hash"];
  }
  current[1]["trajectory_hash"] = "ffffffffffffffff";
  const CheckReport r = CompareWithBaseline(baseline, current, "dgap", 0);
  EXPECT_TRUE(r.passed);
  EXPECT_TRUE(r.changes.empty());
  ASSERT_EQ(r.worlds.size(), 1u);
  EXPECT_EQ(r.worlds[0].same_hashes, 2);
  ASSERT_EQ(r.hash_changes.size(), 1u);
  EXPECT_EQ(r.hash_changes[0], "empty/empty_1: 0000000000000001 → ffffffffffffffff");
  const std::string text = FormatCheckReport(r, "dgap", 0);
  EXPECT_NE(text.find("1 episodes changed their trajectory_hash"), std::string::npos);

  const CheckReport same = CompareWithBaseline(baseline, baseline, "dgap", 0);
  EXPECT_EQ(same.worlds[0].same_hashes, 3);
  EXPECT_NE(FormatCheckReport(same, "dgap", 0).find("every trajectory_hash equals"),
            std::string::npos);
}

TEST(BenchCheckTest, UpdateReplacesOnlyThatPlannersRecordsInKeyOrder) {
  const auto baseline = Join(Batch("path", "empty", 2, 0), Batch("dgap", "empty", 2, 0));
  const auto updated = UpdatedBaseline(baseline, Batch("dgap", "empty", 2, 2), "dgap");
  ASSERT_EQ(updated.size(), 4u);
  EXPECT_EQ(updated[0]["episode_key"], "dgap/empty/empty_0");
  EXPECT_EQ(updated[0]["outcome"], "success");
  EXPECT_EQ(updated[3]["episode_key"], "path/empty/empty_1");
  EXPECT_EQ(updated[3]["outcome"], "collision");
}

}  // namespace
}  // namespace dgap::tools
