// SPDX-License-Identifier: MIT
#include "dgap/tools/bench_results.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "dgap/sim/input_error.hpp"
#include "support/bench_test_support.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

json Record(const std::string& key, const std::string& outcome, double planner_mean = 0.001) {
  return {
      {"episode_key", key},
      {"outcome", outcome},
      {"collisions", 0},
      {"planner_time", {{"mean", planner_mean}, {"p95", 0.002}, {"max", 0.003}, {"count", 9}}},
      {"control_time", {{"mean", 0.1}, {"p95", 0.2}, {"max", 0.3}, {"count", 9}}},
      {"mpc",
       {{"solve_time", {{"mean", 1.0}, {"p95", 2.0}, {"max", 3.0}, {"count", 4}}}, {"solved", 4}}},
      {"stage_seconds", {{"physics", 0.4 * planner_mean}, {"total", 1.0}}},
      {"worker_wall_time", 1.5}};
}

TEST(ResultsFile, AppendedLinesReadBackAndAPartialLastLineIsIgnored) {
  const std::string path = test::TempDir("results_rw") + "/results.jsonl";
  {
    ResultsWriter writer(path);
    writer.Append(Record("a/w/1", "success"));
    writer.Append(Record("a/w/2", "collision"));
  }
  ResultsFile file = ReadResults(path);
  ASSERT_EQ(file.records.size(), 2u);
  EXPECT_FALSE(file.partial_tail);
  EXPECT_EQ(file.records[1]["outcome"], "collision");

  std::ofstream(path, std::ios::app) << R"({"episode_key": "a/w/3", "outc)";
  file = ReadResults(path);
  EXPECT_EQ(file.records.size(), 2u);
  EXPECT_TRUE(file.partial_tail);

  ResultsWriter(path).Append(Record("a/w/4", "success"));  // appending after a partial line
  EXPECT_THROW(ReadResults(path), sim::InputError);        // is what --resume prevents
}

TEST(ResultsFile, ACorruptCompleteLineIsAnErrorWithItsLine) {
  const std::string path = test::TempDir("results_bad") + "/results.jsonl";
  std::ofstream(path) << Record("a/w/1", "success").dump() << "\n{\"no_key\": 1}\n";
  try {
    ReadResults(path);
    FAIL() << "no InputError";
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_THAT(e.what(), HasSubstr("episode_key"));
  }
}

TEST(ResultsFile, ABaselineMustBeWholeAndEveryRecordComparable) {
  const std::string dir = test::TempDir("results_baseline");
  json whole = Record("a/w/1", "success");
  whole.update({{"planner", "a"}, {"world", "w"}, {"scenario", "1"}, {"trajectory_hash", "0"}});
  json error = whole;
  error["outcome"] = "error";
  error.erase("trajectory_hash");  // error records have none
  std::ofstream(dir + "/good.jsonl") << whole.dump() << "\n" << error.dump() << "\n";
  EXPECT_EQ(ReadBaseline(dir + "/good.jsonl").records.size(), 2u);

  std::ofstream(dir + "/torn.jsonl") << whole.dump() << "\n{\"episode_key\": \"a/w";
  json no_outcome = whole;
  no_outcome.erase("outcome");
  std::ofstream(dir + "/no_outcome.jsonl") << whole.dump() << "\n" << no_outcome.dump() << "\n";
  for (const auto& [file, key] : {std::pair{"torn.jsonl", ""}, {"no_outcome.jsonl", "outcome"}}) {
    try {
      ReadBaseline(dir + "/" + file);
      FAIL() << file << " accepted";
    } catch (const sim::InputError& e) {
      EXPECT_EQ(e.line(), 2) << e.what();
      EXPECT_EQ(e.key(), key);
    }
  }
  EXPECT_THROW(ReadBaseline(dir + "/none.jsonl"), sim::InputError);
}

TEST(ResultsFile, MissingReadsAsEmpty) {
  EXPECT_TRUE(ReadResults(test::TempDir("results_missing") + "/none.jsonl").records.empty());
}

TEST(ResultsFile, WriteResultsAtomicallyReplacesTheFile) {
  const std::string path = test::TempDir("results_atomic") + "/results.jsonl";
  std::ofstream(path) << "garbage without newline";
  WriteResultsAtomically(path, {Record("a/w/1", "success")});
  const ResultsFile file = ReadResults(path);
  EXPECT_EQ(file.records.size(), 1u);
  EXPECT_FALSE(file.partial_tail);
}

TEST(CanonicalRecord, DropsEveryTimingField) {
  const json c = CanonicalRecord(Record("a/w/1", "success"));
  EXPECT_FALSE(c.contains("planner_time"));
  EXPECT_FALSE(c.contains("control_time"));
  EXPECT_FALSE(c.contains("worker_wall_time"));
  EXPECT_FALSE(c.contains("stage_seconds"));
  EXPECT_FALSE(c["mpc"].contains("solve_time"));
  EXPECT_EQ(c["mpc"]["solved"], 4);
  EXPECT_EQ(c["outcome"], "success");
}

TEST(EpisodeKeyLess, OrdersPlannerWorldThenScenarioNaturally) {
  EXPECT_TRUE(EpisodeKeyLess("path/factory/7", "path/factory/10"));
  EXPECT_TRUE(EpisodeKeyLess("dgap/zeta/9", "path/alpha/1"));
  EXPECT_TRUE(EpisodeKeyLess("path/alpha/9", "path/beta/1"));
  EXPECT_FALSE(EpisodeKeyLess("path/alpha/1", "path/alpha/1"));
}

TEST(MergeRecords, KeepsOneOfEqualDuplicatesAndSortsByKey) {
  const auto merged =
      MergeRecords({{"one", {Record("p/w/10", "success"), Record("p/w/2", "timeout")}},
                    {"two", {Record("p/w/2", "timeout", /*planner_mean=*/0.5)}}});
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_EQ(merged[0]["episode_key"], "p/w/2");
  EXPECT_EQ(merged[1]["episode_key"], "p/w/10");
}

TEST(MergeRecords, ConflictingDuplicatesAreAnErrorNamingBothFiles) {
  try {
    MergeRecords({{"one.jsonl", {Record("p/w/2", "success")}},
                  {"two.jsonl", {Record("p/w/2", "collision")}}});
    FAIL() << "no InputError";
  } catch (const sim::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("two.jsonl"));
    EXPECT_THAT(e.what(), HasSubstr("'p/w/2' is also in one.jsonl"));
    EXPECT_THAT(e.what(), HasSubstr("/outcome"));
  }
}

TEST(CanonicalHash, IgnoresOrderAndTimingButNotResults) {
  const json a = Record("p/w/1", "success", 0.1);
  const json b = Record("p/w/2", "collision", 0.2);
  EXPECT_EQ(CanonicalHash({a, b}), CanonicalHash({Record("p/w/2", "collision", 9.0), a}));
  EXPECT_NE(CanonicalHash({a, b}), CanonicalHash({a, Record("p/w/2", "success")}));
}

}  // namespace
}  // namespace dgap::tools
