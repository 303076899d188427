// SPDX-License-Identifier: MIT
// `dgap check` through the built dgap binary (../tools/dgap): the Arena and interaction-suite
// parts of the gate.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "dgap/tools/bench_results.hpp"
#include "support/bench_test_support.hpp"
#include "support/dgap_cli.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

bool HaveEmptyWorld() {
  const fs::path dir = test::SourcePath("scenarios/empty");
  return fs::is_directory(dir) && !fs::is_empty(dir);
}

/// A one-episode baseline of the path follower in each of `dir`/ours.jsonl (empty_00) and
/// `dir`/arena.jsonl (map_empty/0), both recorded as collisions so no re-run can lose one (a
/// baseline record needs a trajectory_hash; these match no run).
void WriteTinyBaselines(const std::string& dir) {
  const auto record = [](const std::string& world, const std::string& scenario) {
    const std::string stem = fs::path(scenario).filename().string();
    return nlohmann::json{{"episode_key", "path/" + world + "/" + stem},
                          {"planner", "path"},
                          {"world", world},
                          {"scenario", scenario},
                          {"outcome", "collision"},
                          {"trajectory_hash", "0000000000000000"}};
  };
  WriteResultsAtomically(dir + "/ours.jsonl", {record("empty", "empty_00")});
  // Arena records name the scenario "map/N", as the JSON loader does.
  WriteResultsAtomically(dir + "/arena.jsonl", {record("map_empty", "map_empty/0")});
}

TEST(CheckCli, ArenaEpisodesAreSkippedInOneLineWithoutTheDataFolder) {
  REQUIRE_DGAP();
  if (!HaveEmptyWorld()) GTEST_SKIP() << "no scenarios/empty yet";
  const std::string dir = test::TempDir("cli_check_skip");
  WriteTinyBaselines(dir);
  const test::DgapOutcome o =
      test::RunDgap("check --planner path -j 1 --baseline " + dir + "/ours.jsonl --out " + dir +
                    "/c --arena-baseline " + dir + "/arena.jsonl --arena-dir " + dir + "/none");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.err,
              HasSubstr("skipping the Arena episodes: no Arena-Rosnav suite in " + dir + "/none"));
  EXPECT_EQ(test::RecordsIn(dir + "/c").size(), 1u);
  EXPECT_FALSE(fs::exists(dir + "/c/arena"));
}

TEST(CheckCli, ArenaEpisodesOfTheBaselineAreReRunWhenTheDataIsThere) {
  REQUIRE_DGAP();
  if (!HaveEmptyWorld()) GTEST_SKIP() << "no scenarios/empty yet";
  const std::string arena = test::ArenaPath("");
  if (arena.empty()) GTEST_SKIP() << "../shared/arena (Arena-Rosnav data) is absent";
  const std::string dir = test::TempDir("cli_check_arena");
  WriteTinyBaselines(dir);
  const test::DgapOutcome o =
      test::RunDgap("check --planner path -j 1 --baseline " + dir + "/ours.jsonl --out " + dir +
                    "/c --arena-baseline " + dir + "/arena.jsonl --arena-dir " + arena);
  EXPECT_EQ(o.exit_code, 0) << o.err;
  const auto rerun = test::RecordsIn(dir + "/c/arena");
  ASSERT_EQ(rerun.size(), 1u);
  EXPECT_EQ(rerun[0]["episode_key"], "path/map_empty/0");
  EXPECT_NE(rerun[0]["outcome"], "error");
}

TEST(CheckCli, InteractionSuiteEpisodesAreReRunFromTheirSuiteFolder) {
  REQUIRE_DGAP();
  const std::string scenario = "corridor/head_on_1";
  if (!fs::is_regular_file(test::SourcePath("scenarios/interactions/" + scenario + ".yaml"))) {
    GTEST_SKIP() << "no scenarios/interactions yet";
  }
  const std::string dir = test::TempDir("cli_check_interactions");
  WriteTinyBaselines(dir);
  // The record's scenario file names its suite folder (a path from another checkout: only the
  // part below scenarios/ counts).
  WriteResultsAtomically(
      dir + "/interactions.jsonl",
      {nlohmann::json{
          {"episode_key", "path/corridor/head_on_1"},
          {"planner", "path"},
          {"world", "corridor"},
          {"scenario", scenario},
          {"scenario_file", "/elsewhere/share/dgap/scenarios/interactions/" + scenario + ".yaml"},
          {"outcome", "collision"},
          {"trajectory_hash", "0000000000000000"}}});
  const test::DgapOutcome o = test::RunDgap(
      "check --planner path -j 1 --baseline " + dir + "/ours.jsonl --out " + dir +
      "/c --arena-baseline none --interactions-baseline " + dir + "/interactions.jsonl");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("Interaction suite (" + dir + "/interactions.jsonl)"));
  const auto rerun = test::RecordsIn(dir + "/c/interactions");
  ASSERT_EQ(rerun.size(), 1u);
  EXPECT_EQ(rerun[0]["episode_key"], "path/corridor/head_on_1");
  EXPECT_NE(rerun[0]["outcome"], "error");
}

}  // namespace
}  // namespace dgap::tools
