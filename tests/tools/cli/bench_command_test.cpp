// SPDX-License-Identifier: MIT
// `dgap bench` as users run it, through the built dgap binary (../tools/dgap): bad input is
// exit 2 with nothing written; --csv writes the flat table.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "dgap/tools/bench_results.hpp"
#include "dgap/viewer/report.hpp"
#include "dgap/viewer/viewer_data.hpp"
#include "support/bench_test_support.hpp"
#include "support/dgap_cli.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(BenchCli, BadInputIsAClearErrorWithExitCode2) {
  REQUIRE_DGAP();
  const std::string dir = test::TempDir("cli_bad");
  fs::create_directories(dir + "/none");
  const struct {
    std::string args;
    std::string message;
  } cases[] = {
      {"--planners nope --out " + dir + "/o", "unknown planner 'nope'; available: "},
      {"--shard 0/3 --out " + dir + "/o", "--shard: '0/3' is not K/N"},
      {"--shard 2 --out " + dir + "/o", "--shard"},
      {"--worlds atlantis --out " + dir + "/o", "unknown world 'atlantis'"},
      {"--scenarios " + dir + "/none --out " + dir + "/o", "no scenario files (*.yaml)"},
      {"--arena-scenarios " + dir + "/none --out " + dir + "/o", "--map"},
      {"--worlds empty --scenarios " + dir + "/none", "only one of"},
      {"--suite arena --arena-dir " + dir + "/none --out " + dir + "/o",
       "no Arena-Rosnav suite here"},
      {"--suite nope --out " + dir + "/o", "unknown suite 'nope'"},
      {"--arena-dir " + dir + " --out " + dir + "/o", "only with --suite arena"},
      {"--suite arena --worlds empty --out " + dir + "/o", "only one of"},
  };
  for (const auto& c : cases) {
    const test::DgapOutcome o = test::RunDgap("bench " + c.args);
    EXPECT_EQ(o.exit_code, 2) << c.args << "\n" << o.err;
    EXPECT_THAT(o.err, HasSubstr(c.message)) << c.args;
  }
}

TEST(ClusterCli, BadInputToTheNewOptionsIsExit2AndWritesNothing) {
  REQUIRE_DGAP();
  const std::string dir = test::TempDir("bench_command_bad");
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
    const test::DgapOutcome o =
        test::RunDgap(c.args, "cd " + test::SourcePath("") + " && " + c.env);
    EXPECT_EQ(o.exit_code, 2) << c.args << "\n" << o.err;
    EXPECT_THAT(o.err, HasSubstr(c.message)) << c.args;
    EXPECT_FALSE(fs::exists(dir + "/o")) << c.args;
  }
}

TEST(ClusterCli, CsvIsTheFlatTableOfTheBatch) {
  REQUIRE_DGAP();
  const std::string root = test::TempDir("bench_command_csv");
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

TEST(BenchCli, ViewerRecordsEveryEpisodeWithoutChangingIt) {
  REQUIRE_DGAP();
  const std::string plain = test::TempDir("bench_command_plain");
  const std::string viewed = test::TempDir("bench_command_viewer");
  const std::string batch = "bench --worlds empty --planners path --trials 2 -j 2 --out ";
  ASSERT_EQ(test::RunDgap(batch + plain).exit_code, 0);
  ASSERT_EQ(test::RunDgap(batch + viewed + " --viewer").exit_code, 0);
  // Two workers append their records in the order they finish: compare episode by episode.
  const auto by_key = [](std::vector<nlohmann::json> records) {
    std::sort(records.begin(), records.end(), [](const nlohmann::json& x, const nlohmann::json& y) {
      return x["episode_key"].get<std::string>() < y["episode_key"].get<std::string>();
    });
    return records;
  };
  const std::vector<nlohmann::json> a = by_key(test::RecordsIn(plain));
  const std::vector<nlohmann::json> b = by_key(test::RecordsIn(viewed));
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_FALSE(fs::exists(plain + "/viewer"));
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i]["trajectory_hash"], b[i]["trajectory_hash"]);
    const std::string key = b[i]["episode_key"];
    const nlohmann::json doc =
        viewer::DecompressViewerData(test::ReadText(viewer::ViewerDataPath(viewed, key)), key);
    EXPECT_EQ(doc["record"]["trajectory_hash"], b[i]["trajectory_hash"]) << key;
  }
}

}  // namespace
}  // namespace dgap::tools
