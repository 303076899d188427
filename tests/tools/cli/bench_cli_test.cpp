// SPDX-License-Identifier: MIT
// `dgap bench` and `dgap merge` as users run them: the built dgap binary (next to this test's
// build folder: ../tools/dgap) on bad input, and on real scenarios when the worlds exist.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "dgap/tools/bench_results.hpp"
#include "support/bench_test_support.hpp"
#include "support/dgap_cli.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using test::DgapBinary;
using Outcome = test::DgapOutcome;

TEST(BenchCli, BadInputIsAClearErrorWithExitCode2) {
  REQUIRE_DGAP();
  const std::string dir = test::TempDir("cli_bad");
  fs::create_directories(dir + "/none");
  const struct {
    std::string args;
    std::string message;
  } cases[] = {
      {"--planners nope --out " + dir + "/o", "unknown planner 'nope' (known: "},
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
    const Outcome o = test::RunDgap("bench " + c.args);
    EXPECT_EQ(o.exit_code, 2) << c.args << "\n" << o.err;
    EXPECT_THAT(o.err, HasSubstr(c.message)) << c.args;
  }
}

TEST(MergeCli, ConflictingShardsAreAnError) {
  REQUIRE_DGAP();
  const std::string dir = test::TempDir("cli_conflict");
  nlohmann::json a = {
      {"episode_key", "path/w/1"}, {"world", "w"}, {"planner", "path"}, {"outcome", "success"}};
  nlohmann::json b = a;
  b["outcome"] = "collision";
  WriteResultsAtomically(dir + "/a.jsonl", {a});
  WriteResultsAtomically(dir + "/b.jsonl", {b});
  const Outcome o = test::RunDgap("merge " + dir + "/out " + dir + "/a.jsonl " + dir + "/b.jsonl");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("'path/w/1' is also in"));
}

/// A small batch of real episodes: the first scenarios of the "empty" world.
std::string RealBatch(const std::string& out, const std::string& extra) {
  return "bench --worlds empty --planners path --trials 4 --out " + out + " " + extra;
}

bool HaveEmptyWorld() {
  const fs::path dir = test::SourcePath("scenarios/empty");
  return fs::is_directory(dir) && !fs::is_empty(dir);
}

TEST(BenchCli, RealEpisodesAreIndependentOfJobsAndShardsMergeToTheSame) {
  REQUIRE_DGAP();
  if (!HaveEmptyWorld()) GTEST_SKIP() << "no scenarios/empty yet";
  const std::string root = test::TempDir("cli_real");
  ASSERT_EQ(test::RunDgap(RealBatch(root + "/j1", "-j 1")).exit_code, 0);
  ASSERT_EQ(test::RunDgap(RealBatch(root + "/j2", "-j 2")).exit_code, 0);
  ASSERT_EQ(test::RunDgap(RealBatch(root + "/s1", "-j 1 --shard 1/2")).exit_code, 0);
  ASSERT_EQ(test::RunDgap(RealBatch(root + "/s2", "-j 1 --shard 2/2")).exit_code, 0);
  const Outcome merged =
      test::RunDgap("merge " + root + "/m " + root + "/s1 " + root + "/s2/results.jsonl");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  const auto j1 = test::RecordsIn(root + "/j1");
  ASSERT_EQ(j1.size(), 4u);
  for (const auto& r : j1) {
    EXPECT_NE(r["outcome"], "error") << r.dump();
    for (const char* key : {"planner", "world", "scenario", "seed", "outcome", "collisions",
                            "time_to_goal", "provenance", "episode_key"}) {
      EXPECT_TRUE(r.contains(key)) << key;
    }
  }
  EXPECT_EQ(CanonicalHash(test::RecordsIn(root + "/j2")), CanonicalHash(j1));
  EXPECT_EQ(CanonicalHash(test::RecordsIn(root + "/m")), CanonicalHash(j1));
  EXPECT_THAT(test::ReadText(root + "/m/summary.md"), HasSubstr("## empty"));
}

TEST(BenchCli, ARealBatchKilledWithSigkillAndResumedEqualsAnUninterruptedOne) {
  REQUIRE_DGAP();
  if (!HaveEmptyWorld()) GTEST_SKIP() << "no scenarios/empty yet";
  const std::string root = test::TempDir("cli_kill");
  ASSERT_EQ(test::RunDgap(RealBatch(root + "/full", "-j 2")).exit_code, 0);
  const pid_t batch = fork();
  ASSERT_GE(batch, 0);
  if (batch == 0) {
    const std::string cmd =
        "exec " + DgapBinary() + " " + RealBatch(root + "/killed", "-j 2") + " >/dev/null 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const std::string results = root + "/killed/results.jsonl";
  for (int i = 0; i < 6000 && ReadResults(results).records.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(batch, SIGKILL);
  waitpid(batch, nullptr, 0);
  const Outcome resumed = test::RunDgap(RealBatch(root + "/killed", "-j 2 --resume"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(test::RecordsIn(root + "/killed").size(), 4u);
  EXPECT_EQ(CanonicalHash(test::RecordsIn(root + "/killed")),
            CanonicalHash(test::RecordsIn(root + "/full")));
}

/// A one-episode baseline of the path follower in each of `dir`/ours.jsonl (empty_00) and
/// `dir`/arena.jsonl (map_empty/0), both recorded as collisions so no re-run can lose one.
void WriteTinyBaselines(const std::string& dir) {
  const auto record = [](const std::string& world, const std::string& scenario) {
    const std::string stem = fs::path(scenario).filename().string();
    return nlohmann::json{{"episode_key", "path/" + world + "/" + stem},
                          {"planner", "path"},
                          {"world", world},
                          {"scenario", scenario},
                          {"outcome", "collision"}};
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
  const Outcome o =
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
  const Outcome o =
      test::RunDgap("check --planner path -j 1 --baseline " + dir + "/ours.jsonl --out " + dir +
                    "/c --arena-baseline " + dir + "/arena.jsonl --arena-dir " + arena);
  EXPECT_EQ(o.exit_code, 0) << o.err;
  const auto rerun = test::RecordsIn(dir + "/c/arena");
  ASSERT_EQ(rerun.size(), 1u);
  EXPECT_EQ(rerun[0]["episode_key"], "path/map_empty/0");
  EXPECT_NE(rerun[0]["outcome"], "error");
}

}  // namespace
}  // namespace dgap::tools
