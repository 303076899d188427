// SPDX-License-Identifier: MIT
// `dgap exp1` through the built dgap binary (../tools/dgap): the result file, --sweep, bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/bench_test_support.hpp"
#include "support/dgap_cli.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

/// Runs `dgap exp1 ARGS --out FILE` in a fresh temporary folder; its JSON result, or null (with
/// a test failure) when it did not exit 0.
nlohmann::json Exp1Result(const std::string& args) {
  const std::string file = test::TempDir("exp1_command") + "/result.json";
  const test::DgapOutcome o = test::RunDgap("exp1 " + args + " --out " + file);
  EXPECT_EQ(o.exit_code, 0) << args << "\n" << o.err;
  if (o.exit_code != 0) return nullptr;
  EXPECT_THAT(o.out, HasSubstr(" trials"));
  return nlohmann::json::parse(test::ReadText(file));
}

TEST(Exp1CommandTest, TheResultFileCountsEveryTrialOnceWithTheChoicesMade) {
  REQUIRE_DGAP();
  const nlohmann::json r = Exp1Result("--trials 40 --seed 3 --speed 1.5");
  ASSERT_TRUE(r.is_object());
  EXPECT_EQ(r["experiment"], "exp1");
  EXPECT_EQ(r["trials"], 40);
  EXPECT_EQ(r["seed"], 3);
  EXPECT_EQ(r["choices"]["robot_speed_mps"], 1.5);
  int total = 0;
  for (const auto& [name, count] : r["counts"].items()) total += count.get<int>();
  EXPECT_EQ(total, 40);
  EXPECT_TRUE(r["planner_config"].is_object());
}

TEST(Exp1CommandTest, SweepWritesOneRowPerSpeedOfTheSameTrials) {
  REQUIRE_DGAP();
  const nlohmann::json sweep = Exp1Result("--trials 20 --seed 3 --sweep 0.5,1.5");
  ASSERT_TRUE(sweep.is_object());
  ASSERT_EQ(sweep["sweep"].size(), 2u);
  EXPECT_EQ(sweep["sweep"][0]["robot_speed_mps"], 0.5);
  EXPECT_EQ(sweep["sweep"][1]["robot_speed_mps"], 1.5);
  // The 1.5 m/s row is the single run's counts at that speed and seed.
  const nlohmann::json single = Exp1Result("--trials 20 --seed 3 --speed 1.5");
  ASSERT_TRUE(single.is_object());
  EXPECT_EQ(sweep["sweep"][1]["counts"], single["counts"]);
}

TEST(Exp1CommandTest, FigureAndSweepTogetherAreRejectedBeforeAnyTrialRuns) {
  REQUIRE_DGAP();
  const std::string dir = test::TempDir("exp1_command_bad");
  const test::DgapOutcome o =
      test::RunDgap("exp1 --sweep 1,2 --figure " + dir + "/f.png --out " + dir + "/s.json");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("--figure: not with --sweep"));
  EXPECT_FALSE(fs::exists(dir + "/s.json"));
}

}  // namespace
}  // namespace dgap::tools
