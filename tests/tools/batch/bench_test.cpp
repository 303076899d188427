// SPDX-License-Identifier: MIT
// The batch runner without processes: episode lists, shards, RunBatch with a fake launcher
// (order independence, resume after a kill, refusals), progress text.
#include "dgap/tools/bench.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "dgap/sim/input_error.hpp"
#include "dgap/tools/bench_results.hpp"
#include "support/bench_test_support.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

void Touch(const fs::path& p) { std::ofstream(p) << "x\n"; }

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const sim::InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

BatchSpec FakeSpec(const std::string& dir, int jobs) {
  BatchSpec spec;
  spec.episodes = test::FakeEpisodes(2, 2, 7);
  spec.jobs = jobs;
  spec.out_dir = dir;
  return spec;
}

TEST(NaturalLess, OrdersDigitRunsByValue) {
  EXPECT_TRUE(NaturalLess("2", "10"));
  EXPECT_FALSE(NaturalLess("10", "2"));
  EXPECT_TRUE(NaturalLess("hospital_09", "hospital_10"));
  EXPECT_TRUE(NaturalLess("a", "b"));
  EXPECT_TRUE(NaturalLess("a", "a1"));
  EXPECT_FALSE(NaturalLess("a1", "a1"));
}

TEST(ListEpisodes, SortsByPlannerWorldScenarioAndTakesTheFirstTrials) {
  const fs::path root = test::TempDir("bench_list");
  for (const char* w : {"beta", "alpha"}) {
    fs::create_directories(root / w);
    for (const char* s : {"10.yaml", "2.yaml", "1.yaml", "notes.txt"}) Touch(root / w / s);
  }
  const EpisodeList list =
      ListEpisodes({{(root / "beta").string(), ""}, {(root / "alpha").string(), ""}}, {"path"}, 2);
  std::vector<std::string> keys;
  for (const auto& e : list.episodes) keys.push_back(e.Key());
  EXPECT_THAT(keys,
              ::testing::ElementsAre("path/alpha/1", "path/alpha/2", "path/beta/1", "path/beta/2"));
  EXPECT_TRUE(list.warnings.empty());
  EXPECT_EQ(list.episodes[0].scenario_file, (root / "alpha" / "1.yaml").string());
}

TEST(ListEpisodes, WarnsWhenAFolderHasFewerScenariosThanTrials) {
  const fs::path root = test::TempDir("bench_few");
  Touch(root / "a.yaml");
  const EpisodeList list = ListEpisodes({{root.string(), ""}}, {"path"}, 25);
  EXPECT_EQ(list.episodes.size(), 1u);
  ASSERT_EQ(list.warnings.size(), 1u);
  EXPECT_THAT(list.warnings[0], HasSubstr("only 1 scenarios"));
}

TEST(ListEpisodes, ArenaFoldersTakeJsonFilesAndKeepTheirMap) {
  const fs::path root = test::TempDir("bench_arena");
  Touch(root / "0.json");
  Touch(root / "map.yaml");
  const EpisodeList list = ListEpisodes({{root.string(), "map.yaml"}}, {"path"}, 25);
  ASSERT_EQ(list.episodes.size(), 1u);
  EXPECT_EQ(list.episodes[0].scenario, "0");
  EXPECT_EQ(list.episodes[0].map, "map.yaml");
}

TEST(ListEpisodes, RejectsBadInputNamingIt) {
  const fs::path root = test::TempDir("bench_bad");
  fs::create_directories(root / "empty");
  fs::create_directories(root / "x" / "same");
  fs::create_directories(root / "y" / "same");
  Touch(root / "x" / "same" / "1.yaml");
  Touch(root / "y" / "same" / "1.yaml");
  const std::string empty = (root / "empty").string();
  EXPECT_THAT(ErrorOf([&] {
                ListEpisodes({{empty, ""}}, {"path"}, 1);
              }),
              HasSubstr("no scenario files (*.yaml)"));
  EXPECT_THAT(ErrorOf([&] {
                ListEpisodes({{(root / "nope").string(), ""}}, {"path"}, 1);
              }),
              HasSubstr("no such folder"));
  const std::string x = (root / "x" / "same").string();
  const std::string y = (root / "y" / "same").string();
  EXPECT_THAT(ErrorOf([&] {
                ListEpisodes({{x, ""}, {y, ""}}, {"path"}, 1);
              }),
              HasSubstr("both named 'same'"));
  EXPECT_THAT(ErrorOf([&] {
                ListEpisodes({{x, ""}}, {"path", "warp"}, 1);
              }),
              HasSubstr("unknown planner 'warp' (known: dgap"));
  EXPECT_THAT(ErrorOf([&] { ListEpisodes({{x, ""}}, {"path"}, 0); }), HasSubstr("--trials"));
}

TEST(ParseShard, AcceptsKOfNAndRejectsEverythingElse) {
  const Shard s = ParseShard("3/8");
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 8);
  for (const char* bad : {"0/3", "4/3", "1/0", "a/b", "3", "1/2x", "", "/2", "-1/2", "1//2"}) {
    EXPECT_THAT(ErrorOf([bad] { ParseShard(bad); }), HasSubstr("--shard")) << bad;
  }
}

TEST(SliceOf, ShardsPartitionTheBatch) {
  const auto all = test::FakeEpisodes(2, 3, 5);
  std::vector<std::string> seen;
  for (int k = 1; k <= 4; ++k) {
    const auto slice = SliceOf(all, {k, 4});
    for (const auto& e : slice) seen.push_back(e.Key());
    EXPECT_EQ(slice.front().Key(), all[static_cast<std::size_t>(k - 1)].Key());
  }
  std::sort(seen.begin(), seen.end());
  std::vector<std::string> expected;
  for (const auto& e : all) expected.push_back(e.Key());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(seen, expected);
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
  const std::string dir = test::TempDir("bench_done");
  test::FakeLauncher first;
  RunBatch(FakeSpec(dir, 2), first);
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
  const std::string dir = test::TempDir("bench_overwrite");
  test::FakeLauncher launcher;
  RunBatch(FakeSpec(dir, 2), launcher);
  test::FakeLauncher again;
  EXPECT_THAT(ErrorOf([&] { RunBatch(FakeSpec(dir, 2), again); }), HasSubstr("--resume"));
  EXPECT_EQ(again.finished(), 0);
}

TEST(RunBatch, RefusesToResumeAnotherBatchOrConfiguration) {
  const std::string dir = test::TempDir("bench_other");
  test::FakeLauncher launcher;
  RunBatch(FakeSpec(dir, 2), launcher);

  BatchSpec fewer = FakeSpec(dir, 2);
  fewer.resume = true;
  fewer.shard = {1, 2};
  test::FakeLauncher a;
  EXPECT_THAT(ErrorOf([&] { RunBatch(fewer, a); }), HasSubstr("is not part of this batch"));

  BatchSpec other_config = FakeSpec(dir, 2);
  other_config.resume = true;
  other_config.expected_config = {{"sim", {{"physics_dt", 0.01}}},
                                  {"episode", {{"plan_rate", 5.0}}}};
  test::FakeLauncher b;
  EXPECT_THAT(ErrorOf([&] { RunBatch(other_config, b); }),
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
