// SPDX-License-Identifier: MIT
#include "dgap/tools/cluster.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "dgap/sim/input_error.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

EnvLookup Env(std::map<std::string, std::string> vars) {
  return [vars = std::move(vars)](const char* name) -> const char* {
    const auto it = vars.find(name);
    return it == vars.end() ? nullptr : it->second.c_str();
  };
}

std::string ShardError(const std::string& text, const EnvLookup& env) {
  try {
    ResolveShard(text, env);
  } catch (const sim::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ResolveShard, KOverNIsParsedAsBefore) {
  const Shard shard = ResolveShard("3/8", Env({}));
  EXPECT_EQ(shard.index, 3);
  EXPECT_EQ(shard.count, 8);
}

TEST(ResolveShard, AutoReadsZeroAndOneBasedSlurmArrays) {
  const Shard zero = ResolveShard("auto", Env({{"SLURM_ARRAY_TASK_ID", "0"},
                                               {"SLURM_ARRAY_TASK_COUNT", "4"},
                                               {"SLURM_ARRAY_TASK_MIN", "0"},
                                               {"SLURM_ARRAY_TASK_MAX", "3"}}));
  EXPECT_EQ(zero.index, 1);
  EXPECT_EQ(zero.count, 4);
  const Shard last = ResolveShard("auto", Env({{"SLURM_ARRAY_TASK_ID", "3"},
                                               {"SLURM_ARRAY_TASK_COUNT", "4"},
                                               {"SLURM_ARRAY_TASK_MIN", "0"}}));
  EXPECT_EQ(last.index, 4);
  const Shard one = ResolveShard("auto", Env({{"SLURM_ARRAY_TASK_ID", "4"},
                                              {"SLURM_ARRAY_TASK_COUNT", "4"},
                                              {"SLURM_ARRAY_TASK_MIN", "1"},
                                              {"SLURM_ARRAY_TASK_MAX", "4"}}));
  EXPECT_EQ(one.index, 4);
  EXPECT_EQ(one.count, 4);
}

TEST(ResolveShard, AutoOutsideAnArrayOrOnAGappedArrayIsAnError) {
  EXPECT_THAT(ShardError("auto", Env({})), HasSubstr("auto needs SLURM_ARRAY_TASK_ID"));
  EXPECT_THAT(ShardError("auto", Env({{"SLURM_ARRAY_TASK_ID", "x"}})),
              HasSubstr("SLURM_ARRAY_TASK_ID: 'x' is not a whole number"));
  // --array=1,3,5: three tasks over a range of five.
  EXPECT_THAT(ShardError("auto", Env({{"SLURM_ARRAY_TASK_ID", "3"},
                                      {"SLURM_ARRAY_TASK_COUNT", "3"},
                                      {"SLURM_ARRAY_TASK_MIN", "1"},
                                      {"SLURM_ARRAY_TASK_MAX", "5"}})),
              HasSubstr("contiguous array"));
  EXPECT_THAT(ShardError("auto", Env({{"SLURM_ARRAY_TASK_ID", "9"},
                                      {"SLURM_ARRAY_TASK_COUNT", "4"},
                                      {"SLURM_ARRAY_TASK_MIN", "0"}})),
              HasSubstr("outside the array 0..3"));
  EXPECT_THAT(ShardError("0/4", Env({})), HasSubstr("is not K/N"));
}

TEST(ResolveShard, EveryTaskOfAnArrayGetsItsOwnSliceAndTogetherAll) {
  std::vector<EpisodeSpec> episodes;
  for (int i = 0; i < 10; ++i) episodes.push_back({"path", "w", std::to_string(i), "", ""});
  std::set<std::string> seen;
  for (int id = 1; id <= 3; ++id) {
    const Shard shard = ResolveShard("auto", Env({{"SLURM_ARRAY_TASK_ID", std::to_string(id)},
                                                  {"SLURM_ARRAY_TASK_COUNT", "3"},
                                                  {"SLURM_ARRAY_TASK_MIN", "1"}}));
    for (const auto& e : SliceOf(episodes, shard)) EXPECT_TRUE(seen.insert(e.Key()).second);
  }
  EXPECT_EQ(seen.size(), episodes.size());
}

TEST(Manifest, RoundTripsTheEpisodeKeysInBatchOrder) {
  const std::string dir = test::TempDir("manifest_roundtrip");
  const std::vector<EpisodeSpec> episodes = {{"dgap", "empty", "empty_00", "", ""},
                                             {"path", "empty", "empty_01", "", ""}};
  const std::string path = WriteManifest(dir + "/plan", MakeManifest(episodes));
  EXPECT_EQ(path, dir + "/plan/manifest.json");
  EXPECT_FALSE(fs::exists(dir + "/plan/manifest.json.tmp"));
  EXPECT_THAT(ReadManifestKeys(dir + "/plan"),
              ElementsAre("dgap/empty/empty_00", "path/empty/empty_01"));
  EXPECT_THAT(ReadManifestKeys(path), ElementsAre("dgap/empty/empty_00", "path/empty/empty_01"));
}

TEST(Manifest, AnythingElseIsAnInputErrorNamingTheFile) {
  const std::string dir = test::TempDir("manifest_bad");
  EXPECT_THROW(ReadManifestKeys(dir + "/none.json"), sim::InputError);
  for (const std::string text :
       {"not json", "{\"episodes\": 1}",
        "{\"kind\": \"dgap-bench-manifest\", \"episodes\": 2, "
        "\"episode_keys\": [\"a/b/c\"]}",
        "{\"kind\": \"dgap-bench-manifest\", \"episodes\": 1, \"episode_keys\": [3]}"}) {
    std::ofstream(dir + "/m.json") << text;
    try {
      ReadManifestKeys(dir + "/m.json");
      ADD_FAILURE() << "accepted " << text;
    } catch (const sim::InputError& e) {
      EXPECT_EQ(e.file(), dir + "/m.json") << text;
    }
  }
}

TEST(UnfinishedEpisodes, NamesMissingAndErrorEpisodesInManifestOrder) {
  const std::vector<std::string> expected = {"p/w/a", "p/w/b", "p/w/c", "p/w/d"};
  const std::vector<nlohmann::json> records = {
      {{"episode_key", "p/w/a"}, {"outcome", "success"}},
      {{"episode_key", "p/w/c"}, {"outcome", "error"}, {"error", "killed"}},
      {{"episode_key", "p/w/x"}, {"outcome", "success"}}};
  EXPECT_THAT(UnfinishedEpisodes(expected, records),
              ElementsAre("p/w/b (missing)", "p/w/c (error: killed)", "p/w/d (missing)"));
  EXPECT_TRUE(UnfinishedEpisodes({"p/w/a"}, records).empty());
}

}  // namespace
}  // namespace dgap::tools
