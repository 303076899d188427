// SPDX-License-Identifier: MIT
// `dgap merge` through the built dgap binary (../tools/dgap).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "dgap/tools/bench_results.hpp"
#include "support/bench_test_support.hpp"
#include "support/dgap_cli.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

TEST(MergeCli, ConflictingShardsAreAnError) {
  REQUIRE_DGAP();
  const std::string dir = test::TempDir("cli_conflict");
  nlohmann::json a = {
      {"episode_key", "path/w/1"}, {"world", "w"}, {"planner", "path"}, {"outcome", "success"}};
  nlohmann::json b = a;
  b["outcome"] = "collision";
  WriteResultsAtomically(dir + "/a.jsonl", {a});
  WriteResultsAtomically(dir + "/b.jsonl", {b});
  const test::DgapOutcome o =
      test::RunDgap("merge " + dir + "/out " + dir + "/a.jsonl " + dir + "/b.jsonl");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, ::testing::HasSubstr("'path/w/1' is also in"));
}

TEST(MergeCli, WarnsAboutAPlannerRunWithTwoConfigurationsNotAboutPlannersThatDiffer) {
  REQUIRE_DGAP();
  const std::string dir = test::TempDir("cli_configs");
  const auto record = [](const std::string& planner, int trial, double scan_rate) {
    return nlohmann::json{
        {"episode_key", planner + "/w/" + std::to_string(trial)},
        {"world", "w"},
        {"planner", planner},
        {"outcome", "success"},
        {"config", {{"sim", {{"physics_dt", 0.02}}}, {"episode", {{"scan_rate", scan_rate}}}}}};
  };
  // Two planners at their own rates: one configuration each, no warning.
  WriteResultsAtomically(dir + "/a.jsonl", {record("path", 1, 25.0), record("rlca", 1, 10.0)});
  test::DgapOutcome o = test::RunDgap("merge " + dir + "/out1 " + dir + "/a.jsonl");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.err, ::testing::Not(::testing::HasSubstr("configurations")));
  // One planner at two rates: the warning names it.
  WriteResultsAtomically(dir + "/b.jsonl", {record("path", 2, 20.0)});
  o = test::RunDgap("merge " + dir + "/out2 " + dir + "/a.jsonl " + dir + "/b.jsonl");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.err, ::testing::HasSubstr("the inputs ran path with 2 configurations"));
}

}  // namespace
}  // namespace dgap::tools
