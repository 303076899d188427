// SPDX-License-Identifier: MIT
// Batch workflows across commands, as users run them through the built dgap binary
// (../tools/dgap): real episodes independent of -j and shards, merged shards equal to one run,
// a batch killed with SIGKILL and resumed, Slurm array shards merged against a --plan manifest.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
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

constexpr const char* kSlurmTask2Of4 =
    "SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=4 SLURM_ARRAY_TASK_MIN=0 "
    "SLURM_ARRAY_TASK_MAX=3";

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

TEST(BenchCli, ASecondBatchIntoALockedFolderIsRefusedWithTheHoldersPid) {
  REQUIRE_DGAP();
  if (!HaveEmptyWorld()) GTEST_SKIP() << "no scenarios/empty yet";
  const std::string out = test::TempDir("cli_lock");
  // This test process holds the folder's lock as a running dgap bench would.
  const std::string lock_path = out + "/.dgap.lock";
  const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string pid = std::to_string(::getpid());
  ASSERT_EQ(::pwrite(fd, pid.data(), pid.size(), 0), static_cast<ssize_t>(pid.size()));
  const Outcome refused = test::RunDgap(RealBatch(out, "-j 1"));
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.err, HasSubstr("--out: '" + out +
                                     "' is in use by another dgap process (pid " + pid + ")"));
  EXPECT_FALSE(fs::exists(out + "/results.jsonl"));  // refused before any episode ran
  ::close(fd);                                       // the holder ends: the folder is free again
  const Outcome ran =
      test::RunDgap("bench --worlds empty --planners path --trials 1 -j 1 --out " + out);
  EXPECT_EQ(ran.exit_code, 0) << ran.err;
  EXPECT_EQ(test::RecordsIn(out).size(), 1u);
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

}  // namespace
}  // namespace dgap::tools
