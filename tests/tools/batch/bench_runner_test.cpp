// SPDX-License-Identifier: MIT
// The batch runner without processes: RunBatch with a fake launcher (order independence, resume
// after a kill, refusals), batch records, progress text.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "dgap/sim/input_error.hpp"
#include "dgap/tools/bench.hpp"
#include "dgap/tools/bench_results.hpp"
#include "support/bench_test_support.hpp"
#include "support/input_error_of.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using test::InputErrorOf;

BatchSpec FakeSpec(const std::string& dir, int jobs) {
  BatchSpec spec;
  spec.episodes = test::FakeEpisodes(2, 2, 7);
  spec.jobs = jobs;
  spec.out_dir = dir;
  return spec;
}

/// The folder of a finished 2-worker fake batch (in a temporary folder named `name`).
std::string FinishedBatch(const std::string& name) {
  const std::string dir = test::TempDir(name);
  test::FakeLauncher launcher;
  RunBatch(FakeSpec(dir, 2), launcher);
  return dir;
}

TEST(RunBatch, RecordsEveryEpisodeOnceWithItsKey) {
  const std::string dir = test::TempDir("bench_all");
  test::FakeLauncher launcher;
  const BatchReport report = RunBatch(FakeSpec(dir, 3), launcher);
  const auto records = test::RecordsIn(dir);
  ASSERT_EQ(records.size(), 28u);
  EXPECT_EQ(report.progress.done, 28);
  EXPECT_FALSE(report.interrupted);
  EXPECT_EQ(launcher.max_running(), 3);
  std::set<std::string> keys;
  for (const auto& r : records) {
    keys.insert(r["episode_key"].get<std::string>());
    EXPECT_EQ(r["episode_key"], r["planner"].get<std::string>() + "/" +
                                    r["world"].get<std::string>() + "/" +
                                    r["scenario"].get<std::string>());
    EXPECT_TRUE(r.contains("worker_wall_time"));
  }
  EXPECT_EQ(keys.size(), 28u);
}

TEST(RunBatch, ResultsDoNotDependOnTheNumberOfWorkersOrTheirOrder) {
  const std::string one = test::TempDir("bench_j1");
  const std::string many = test::TempDir("bench_j5");
  test::FakeLauncher in_order;
  test::FakeLauncher newest_first(/*lifo=*/true);
  RunBatch(FakeSpec(one, 1), in_order);
  RunBatch(FakeSpec(many, 5), newest_first);
  const auto a = test::RecordsIn(one);
  const auto b = test::RecordsIn(many);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_NE(a.front()["episode_key"], b.front()["episode_key"]);  // the line order differs
  EXPECT_NE(a.front()["planner_time"], b.back()["planner_time"]);
  EXPECT_EQ(CanonicalHash(a), CanonicalHash(b));
}

TEST(RunBatch, AKilledBatchResumedEndsWithTheUninterruptedResults) {
  const std::string full = test::TempDir("bench_full");
  const std::string killed = test::TempDir("bench_killed");
  test::FakeLauncher uninterrupted;
  RunBatch(FakeSpec(full, 2), uninterrupted);

  test::FakeLauncher dies(/*lifo=*/false, /*stop_after=*/11);
  EXPECT_TRUE(RunBatch(FakeSpec(killed, 2), dies).interrupted);
  {  // the kill hit in the middle of a write
    std::ofstream(killed + "/results.jsonl", std::ios::app) << R"({"episode_key":"p1/w0/s)";
  }
  BatchSpec resume = FakeSpec(killed, 4);
  resume.resume = true;
  test::FakeLauncher rest(/*lifo=*/true);
  const BatchReport report = RunBatch(resume, rest);
  EXPECT_EQ(report.progress.resumed, 11);
  EXPECT_EQ(rest.finished(), 28 - 11);
  EXPECT_THAT(report.warnings, ::testing::Contains(HasSubstr("partial last line")));
  const std::string text = test::ReadText(killed + "/results.jsonl");
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 28);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(CanonicalHash(test::RecordsIn(killed)), CanonicalHash(test::RecordsIn(full)));
}

TEST(RunBatch, ResumeOfAFinishedBatchRunsNothing) {
  const std::string dir = FinishedBatch("bench_done");
  BatchSpec again = FakeSpec(dir, 2);
  again.resume = true;
  test::FakeLauncher second;
  EXPECT_EQ(RunBatch(again, second).progress.resumed, 28);
  EXPECT_EQ(second.finished(), 0);
  EXPECT_EQ(test::RecordsIn(dir).size(), 28u);
}

TEST(RunBatch, AFailedWorkerGivesAnErrorRecordAndResumeRunsItAgain) {
  const std::string dir = test::TempDir("bench_errors");
  BatchSpec spec = FakeSpec(dir, 2);
  spec.episodes.push_back({"p0", "w0", "crash", "/nonexistent/crash.yaml", ""});
  test::FakeLauncher launcher;
  const BatchReport report = RunBatch(spec, launcher);
  EXPECT_EQ(report.progress.outcomes.at("error"), 1);
  const auto records = test::RecordsIn(dir);
  ASSERT_EQ(records.size(), 29u);
  const auto crashed = std::find_if(records.begin(), records.end(), [](const auto& r) {
    return r["episode_key"] == "p0/w0/crash";
  });
  ASSERT_NE(crashed, records.end());
  EXPECT_EQ((*crashed)["outcome"], "error");
  EXPECT_THAT((*crashed)["error"].get<std::string>(), HasSubstr("signal 11"));
  EXPECT_TRUE((*crashed)["collisions"].is_null());

  spec.resume = true;
  test::FakeLauncher again;
  const BatchReport resumed = RunBatch(spec, again);
  EXPECT_EQ(again.finished(), 1);
  EXPECT_EQ(resumed.progress.outcomes.at("error"), 1);
  EXPECT_EQ(test::RecordsIn(dir).size(), 29u);
}

TEST(RunBatch, RefusesToOverwriteWithoutResume) {
  const std::string dir = FinishedBatch("bench_overwrite");
  test::FakeLauncher again;
  EXPECT_THAT(InputErrorOf([&] { RunBatch(FakeSpec(dir, 2), again); }), HasSubstr("--resume"));
  EXPECT_EQ(again.finished(), 0);
}

TEST(RunBatch, RefusesToResumeAnotherBatchOrConfiguration) {
  const std::string dir = FinishedBatch("bench_other");

  BatchSpec fewer = FakeSpec(dir, 2);
  fewer.resume = true;
  fewer.shard = {1, 2};
  test::FakeLauncher a;
  EXPECT_THAT(InputErrorOf([&] { RunBatch(fewer, a); }), HasSubstr("is not part of this batch"));

  BatchSpec other_config = FakeSpec(dir, 2);
  other_config.resume = true;
  other_config.expected_config = {{"sim", {{"physics_dt", 0.01}}},
                                  {"episode", {{"plan_rate", 5.0}}}};
  test::FakeLauncher b;
  EXPECT_THAT(InputErrorOf([&] { RunBatch(other_config, b); }),
              HasSubstr("another configuration (config_hash ?, differs at sim/physics_dt)"));

  BatchSpec same_config = other_config;
  same_config.expected_config["sim"]["physics_dt"] = 0.005;
  test::FakeLauncher c;
  EXPECT_EQ(RunBatch(same_config, c).progress.resumed, 28);
}

TEST(RunBatch, MergedShardsEqualOneUnshardedRun) {
  const std::string whole = test::TempDir("bench_whole");
  test::FakeLauncher launcher;
  RunBatch(FakeSpec(whole, 3), launcher);
  std::vector<RecordSource> shards;
  for (int k = 1; k <= 3; ++k) {
    const std::string dir = test::TempDir("bench_shard" + std::to_string(k));
    BatchSpec spec = FakeSpec(dir, 2);
    spec.shard = {k, 3};
    test::FakeLauncher shard_launcher(/*lifo=*/k == 2);
    RunBatch(spec, shard_launcher);
    shards.push_back({dir, test::RecordsIn(dir)});
  }
  const auto merged = MergeRecords(shards);
  EXPECT_EQ(merged.size(), 28u);
  EXPECT_EQ(CanonicalHash(merged), CanonicalHash(test::RecordsIn(whole)));
}

TEST(MakeBatchRecord, AnErrorRecordNamesTheEpisodeAndTheReason) {
  const EpisodeSpec e{"path", "hospital", "hospital_03", "/x/hospital_03.yaml", ""};
  FinishedEpisode f;
  f.error = "wall-time limit exceeded (600 s): killed";
  f.wall_time = 600.2;
  const nlohmann::json r = MakeBatchRecord(e, f);
  EXPECT_EQ(r["episode_key"], "path/hospital/hospital_03");
  EXPECT_EQ(r["outcome"], "error");
  EXPECT_EQ(r["planner"], "path");
  EXPECT_EQ(r["world"], "hospital");
  EXPECT_EQ(r["error"], f.error);
  EXPECT_TRUE(r["seed"].is_null());
  EXPECT_TRUE(r["provenance"].contains("build"));
  EXPECT_DOUBLE_EQ(r["worker_wall_time"].get<double>(), 600.2);
}

TEST(MakeBatchRecord, KeepsTheWorkersRecordAndSetsTheWorldLabel) {
  const EpisodeSpec e{"path", "factory", "7", "/a/factory/7.json", "/a/map.yaml"};
  FinishedEpisode f;
  f.record = nlohmann::json{{"world", "map"}, {"outcome", "success"}, {"seed", 5}};
  const nlohmann::json r = MakeBatchRecord(e, f);
  EXPECT_EQ(r["world"], "factory");
  EXPECT_EQ(r["seed"], 5);
  EXPECT_EQ(r["episode_key"], "path/factory/7");
}

TEST(FormatProgress, ShowsDoneTotalRateEtaAndOutcomes) {
  BatchProgress p;
  p.total = 75;
  p.done = 30;
  p.resumed = 10;
  p.elapsed = 60.0;
  p.outcomes = {{"success", 25}, {"collision", 5}};
  EXPECT_EQ(FormatProgress(p), "30/75 40% | 20.0 ep/min | ETA 2m15s | collision 5, success 25");
  p.done = p.resumed;
  EXPECT_THAT(FormatProgress(p), HasSubstr("ETA --"));
}

}  // namespace
}  // namespace dgap::tools
