// SPDX-License-Identifier: MIT
// Episode lists and shards of a batch (bench.cpp); the runner itself: bench_runner_test.cpp.
#include "dgap/tools/bench.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "dgap/sim/input_error.hpp"
#include "dgap/tools/bench_results.hpp"
#include "support/bench_test_support.hpp"
#include "support/input_error_of.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

void Touch(const fs::path& p) { std::ofstream(p) << "x\n"; }

using test::InputErrorOf;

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
  EXPECT_THAT(InputErrorOf([&] {
                ListEpisodes({{empty, ""}}, {"path"}, 1);
              }),
              HasSubstr("no scenario files (*.yaml)"));
  EXPECT_THAT(InputErrorOf([&] {
                ListEpisodes({{(root / "nope").string(), ""}}, {"path"}, 1);
              }),
              HasSubstr("no such folder"));
  const std::string x = (root / "x" / "same").string();
  const std::string y = (root / "y" / "same").string();
  EXPECT_THAT(InputErrorOf([&] {
                ListEpisodes({{x, ""}, {y, ""}}, {"path"}, 1);
              }),
              HasSubstr("both named 'same'"));
  EXPECT_THAT(InputErrorOf([&] {
                ListEpisodes({{x, ""}}, {"path", "warp"}, 1);
              }),
              HasSubstr("unknown planner 'warp'; available: dgap"));
  EXPECT_THAT(InputErrorOf([&] { ListEpisodes({{x, ""}}, {"path"}, 0); }), HasSubstr("--trials"));
}

TEST(ParseShard, AcceptsKOfNAndRejectsEverythingElse) {
  const Shard s = ParseShard("3/8");
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 8);
  for (const char* bad : {"0/3", "4/3", "1/0", "a/b", "3", "1/2x", "", "/2", "-1/2", "1//2"}) {
    EXPECT_THAT(InputErrorOf([bad] { ParseShard(bad); }), HasSubstr("--shard")) << bad;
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

}  // namespace
}  // namespace dgap::tools
