// SPDX-License-Identifier: MIT
// The options of issue 19 as users run them, through the built dgap binary (../tools/dgap):
// --version, --shard auto, --plan and merge --expect, --resume on an empty folder, progress
// lines without a terminal, --csv, run --trajectory; bad input is exit 2 with nothing written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "dgap/tools/bench_results.hpp"
#include "support/bench_test_support.hpp"
#include "support/dgap_cli.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using Outcome = test::DgapOutcome;

constexpr const char* kSlurmTask2Of4 =
    "SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=4 SLURM_ARRAY_TASK_MIN=0 "
    "SLURM_ARRAY_TASK_MAX=3";

TEST(VersionCli, PrintsTheVersionAndGitRevision) {
  REQUIRE_DGAP();
  const Outcome o = test::RunDgap("--version");
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, ::testing::StartsWith("dgap 0."));
  EXPECT_THAT(o.out, HasSubstr("(git "));
}

TEST(ClusterCli, BadInputToTheNewOptionsIsExit2AndWritesNothing) {
  REQUIRE_DGAP();
  const std::string dir = test::TempDir("cluster_cli_bad");
  const struct {
    std::string args;
    std::string env;
    std::string message;
  } cases[] = {
      {"bench --planners path --shard auto --out " + dir + "/o", "", "auto needs"},
      {"bench --planners path --shard auto --out " + dir + "/o",
       "SLURM_ARRAY_TASK_ID=7 SLURM_ARRAY_TASK_COUNT=4 SLURM_ARRAY_TASK_MIN=0", "outside"},
      {"bench --planners path --out " + dir + "/o", "SLURM_CPUS_PER_TASK=lots",
       "SLURM_CPUS_PER_TASK: 'lots'"},
      {"bench --planners path --progress-every 0 --out " + dir + "/o", "", "--progress-every"},
      {"bench --planners path -j -1 --out " + dir + "/o", "", "-j"},
      {"bench --planners path --plan " + test::SourcePath("README.md") + " --out " + dir + "/o", "",
       "--plan: exists and is not a folder"},
      {"merge --expect " + dir + "/nothing.json " + dir + "/o " + dir, "", "no such manifest"},
      {"run scenarios/empty/empty_00.yaml --trajectory " + dir + "/no/dir/t.csv", "",
       "--trajectory: cannot create"},
  };
  for (const auto& c : cases) {
    const Outcome o = test::RunDgap(c.args, "cd " + test::SourcePath("") + " && " + c.env);
    EXPECT_EQ(o.exit_code, 2) << c.args << "\n" << o.err;
    EXPECT_THAT(o.err, HasSubstr(c.message)) << c.args;
    EXPECT_FALSE(fs::exists(dir + "/o")) << c.args;
  }
}

TEST(ClusterCli, ShardsOfAnArrayMergeOnlyWhenTheManifestIsComplete) {
  REQUIRE_DGAP();
  const std::string root = test::TempDir("cluster_cli_plan");
  const std::string batch = "bench --worlds empty --planners path --trials 4 ";
  ASSERT_EQ(test::RunDgap(batch + "--plan " + root + "/plan").exit_code, 0);
  EXPECT_FALSE(fs::exists(root + "/plan/results.jsonl")) << "--plan runs nothing";
  // Shard 2 of 4 from the Slurm variables of a 0-based array (task id 1), resumed from nothing.
  const Outcome shard = test::RunDgap(batch + "--shard auto --resume -j 1 --out " + root + "/s1",
                                      std::string(kSlurmTask2Of4));
  ASSERT_EQ(shard.exit_code, 0) << shard.err;
  EXPECT_THAT(shard.err, HasSubstr("1/1 episodes of shard 2/4"));
  EXPECT_THAT(shard.err, HasSubstr("dgap bench: 1/1 100%")) << "a log line without a terminal";
  ASSERT_EQ(test::RecordsIn(root + "/s1").size(), 1u);
  EXPECT_EQ(test::RecordsIn(root + "/s1")[0]["episode_key"], "path/empty/empty_01");

  const Outcome partial =
      test::RunDgap("merge --expect " + root + "/plan " + root + "/partial " + root + "/s1");
  EXPECT_EQ(partial.exit_code, 1);
  EXPECT_THAT(partial.err, HasSubstr("3 of 4 episodes"));
  EXPECT_THAT(partial.err, HasSubstr("path/empty/empty_00 (missing)"));
  EXPECT_THAT(partial.err, HasSubstr("path/empty/empty_03 (missing)"));
  EXPECT_FALSE(fs::exists(root + "/partial"));

  for (const char* k : {"1/4", "3/4", "4/4"}) {
    const std::string name = std::string("/k") + k[0];
    ASSERT_EQ(test::RunDgap(batch + "-j 1 --shard " + k + " --out " + root + name).exit_code, 0);
  }
  const Outcome all =
      test::RunDgap("merge --expect " + root + "/plan/manifest.json " + root + "/all " + root +
                    "/s1 " + root + "/k1 " + root + "/k3 " + root + "/k4");
  ASSERT_EQ(all.exit_code, 0) << all.err;
  EXPECT_THAT(all.err, HasSubstr("all 4 episodes"));
  EXPECT_EQ(test::RecordsIn(root + "/all").size(), 4u);
}

TEST(ClusterCli, CsvIsTheFlatTableOfTheBatch) {
  REQUIRE_DGAP();
  const std::string root = test::TempDir("cluster_cli_csv");
  ASSERT_EQ(
      test::RunDgap("bench --worlds empty --planners path --trials 2 -j 1 --csv --out " + root)
          .exit_code,
      0);
  const std::string csv = test::ReadText(root + "/results.csv");
  EXPECT_THAT(csv, ::testing::StartsWith("episode_key,planner,world,scenario,seed,outcome,"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_THAT(csv, HasSubstr("\npath/empty/empty_00,path,empty,empty_00,"));
  EXPECT_THAT(test::ReadText(root + "/summary.md"), HasSubstr("success 95 % CI"));
}

TEST(RunCli, TrajectoryWritesTheCsvBesideTheRecord) {
  REQUIRE_DGAP();
  const std::string root = test::TempDir("cluster_cli_traj");
  const Outcome o = test::RunDgap("run " + test::SourcePath("scenarios/empty/empty_00.yaml") +
                                  " --trajectory " + root + "/t.csv");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("\"outcome\""));
  const std::string csv = test::ReadText(root + "/t.csv");
  EXPECT_THAT(csv, ::testing::StartsWith("t,x,y,yaw,v,v_cmd,nearest_pedestrian,plan_status\n"));
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 100);
}

}  // namespace
}  // namespace dgap::tools
