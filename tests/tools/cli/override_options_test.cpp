// SPDX-License-Identifier: MIT
// --set, --config, --ros-params and --sweep as users run them: the built dgap binary on the
// committed empty world with the path follower (fast, and its trajectory depends on the
// simulator's overrides).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "dgap/tools/bench_results.hpp"
#include "support/bench_test_support.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;

std::string DgapBinary() {
  const fs::path self = fs::read_symlink("/proc/self/exe");
  const fs::path dgap = self.parent_path().parent_path() / "tools" / "dgap";
  return fs::exists(dgap) ? dgap.string() : "";
}

struct Outcome {
  int exit_code{-1};
  std::string out;
  std::string err;
};

Outcome Dgap(const std::string& args) {
  const std::string dir = test::TempDir("ov_cli_io");
  const int status = std::system(
      (DgapBinary() + " " + args + " >" + dir + "/out 2>" + dir + "/err </dev/null").c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, test::ReadText(dir + "/out"),
          test::ReadText(dir + "/err")};
}

std::string Scenario() { return test::SourcePath("scenarios/empty/empty_00.yaml"); }

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = test::TempDir("ov_cli_files") + "/" + name;
  std::ofstream(path) << text;
  return path;
}

#define REQUIRE_DGAP() \
  if (DgapBinary().empty()) GTEST_SKIP() << "the dgap binary is not built"

TEST(OverridesCli, BadOverridesExit2NamingTheirOriginOnEveryCommand) {
  REQUIRE_DGAP();
  const std::string dir = test::TempDir("ov_cli_bad");
  const std::string config = WriteFile("overrides.yaml", "sim:\n  laser:\n    beams: -3\n");
  const struct {
    std::string args;
    std::string message;
  } cases[] = {
      {"run " + Scenario() + " --set dgap.robot.inf_ratio=abc",
       "--set dgap.robot.inf_ratio=abc: dgap.robot.inf_ratio: expected a number"},
      {"run " + Scenario() + " --planner path --config " + config,
       config + ":3: sim.laser.beams: must be > 0 (got -3)"},
      {"render " + Scenario() + " --out " + dir + "/r --set teb.nope=1",
       "--set teb.nope=1: teb.nope: unknown key"},
      {"bench --worlds empty --trials 1 --planners path --set sim.pedestrians.v0=fast --out " +
           dir + "/b",
       "--set sim.pedestrians.v0=fast: sim.pedestrians.v0: expected a number"},
      {"bench --worlds empty --trials 1 --planners path --sweep dgap.robot.inf_ratio=1,x --out " +
           dir + "/s",
       "--set dgap.robot.inf_ratio=x: dgap.robot.inf_ratio: expected a number"},
      {"check --baseline " + test::SourcePath("results/results.jsonl") +
           " --set projection.r_zero=-1 --out " + dir + "/c",
       "--set projection.r_zero=-1: projection.r_zero: must be"},
  };
  for (const auto& c : cases) {
    const Outcome o = Dgap(c.args);
    EXPECT_EQ(o.exit_code, 2) << c.args << "\n" << o.err;
    EXPECT_THAT(o.err, HasSubstr(c.message)) << c.args;
  }
  // Nothing half-written: the batches were refused before their folders were made.
  EXPECT_FALSE(fs::exists(dir + "/b"));
  EXPECT_FALSE(fs::exists(dir + "/s"));
  EXPECT_FALSE(fs::exists(dir + "/c"));
}

TEST(OverridesCli, TheRecordShowsTheOverridesAndTheyChangeTheEpisode) {
  REQUIRE_DGAP();
  const Outcome plain = Dgap("run " + Scenario() + " --planner path");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const std::string config = WriteFile("slow.yaml", "sim:\n  robot:\n    max_speed: 0.5\n");
  const Outcome slow = Dgap("run " + Scenario() + " --planner path --config " + config +
                            " --set episode.goal_radius=0.8");
  ASSERT_EQ(slow.exit_code, 0) << slow.err;
  const json a = json::parse(plain.out);
  const json b = json::parse(slow.out);
  EXPECT_FALSE(a["provenance"].contains("overrides"));
  EXPECT_EQ(b["provenance"]["overrides"], json::array({config, "--set episode.goal_radius=0.8"}));
  EXPECT_EQ(b["config"]["sim"]["robot"]["max_speed"], 0.5);
  EXPECT_EQ(b["config"]["episode"]["goal_radius"], 0.8);
  EXPECT_EQ(b["config"]["overrides"]["sim"]["robot"]["max_speed"], 0.5);
  EXPECT_NE(a["provenance"]["config_hash"], b["provenance"]["config_hash"]);
  EXPECT_NE(a["trajectory_hash"], b["trajectory_hash"]);
  EXPECT_GT(b["duration"].get<double>(), a["duration"].get<double>());
}

TEST(OverridesCli, RosParamsWarnOncePerUnknownName) {
  REQUIRE_DGAP();
  const std::string params = WriteFile("dynamic_gap.yaml",
                                       "DynamicGapPlanner:\n  inf_ratio: 1.25\n  holonomic: true\n"
                                       "  colour: red\n");
  const Outcome o = Dgap("run " + Scenario() + " --planner path --ros-params " + params);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.err, HasSubstr(params + ":3: DynamicGapPlanner/holonomic: "));
  EXPECT_THAT(o.err, HasSubstr(params + ":4: DynamicGapPlanner/colour: unknown DynamicGap"));
  EXPECT_THAT(o.err, Not(HasSubstr("inf_ratio")));
  EXPECT_EQ(json::parse(o.out)["config"]["overrides"]["dgap"]["robot"]["inf_ratio"], 1.25);
}

TEST(OverridesCli, BenchSweepRunsTheGridWithOneSummaryRowPerValue) {
  REQUIRE_DGAP();
  const std::string out = test::TempDir("ov_cli_sweep") + "/b";
  const std::string args =
      "bench --worlds empty --trials 2 --planners path -j 2 --csv "
      "--sweep sim.robot.max_speed=0.5,1.0 --out " +
      out;
  const Outcome o = Dgap(args);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::vector<json> records = test::RecordsIn(out);
  ASSERT_EQ(records.size(), 4u);
  // Records are appended as workers finish (-j 2): look them up by key, not by position.
  std::map<std::string, json> by_key;
  for (const json& r : records) by_key[r["episode_key"].get<std::string>()] = r;
  ASSERT_EQ(by_key.size(), 4u);
  const json& slow_00 = by_key["path[max_speed=0.5]/empty/empty_00"];
  EXPECT_EQ(slow_00["config"]["sim"]["robot"]["max_speed"], 0.5);
  const json& default_00 = by_key["path[max_speed=1.0]/empty/empty_00"];
  EXPECT_EQ(default_00["planner"], "path[max_speed=1.0]");
  EXPECT_EQ(default_00["sweep"]["sim.robot.max_speed"], "1.0");
  const std::string summary = test::ReadText(out + "/summary.md");
  EXPECT_THAT(summary, HasSubstr("path[max_speed=0.5]"));
  EXPECT_THAT(summary, HasSubstr("path[max_speed=1.0]"));
  EXPECT_THAT(test::ReadText(out + "/results.csv"), HasSubstr("path[max_speed=0.5]"));
  // The cell with the default value is the plain batch's episode, bit for bit.
  const Outcome plain = Dgap("run " + Scenario() + " --planner path");
  EXPECT_EQ(default_00["trajectory_hash"], json::parse(plain.out)["trajectory_hash"]);
  // Resume knows the cells: nothing runs again.
  const Outcome resumed = Dgap(args + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_THAT(resumed.err, HasSubstr("(4 resumed, 0 run"));
  // ... and refuses a folder made with other overrides.
  const Outcome other = Dgap(args + " --resume --set sim.robot.max_accel=2");
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_THAT(other.err, HasSubstr("was run with another configuration"));
}

}  // namespace
}  // namespace dgap::tools
