// SPDX-License-Identifier: MIT
// The Arena-Rosnav suite: where its data folder is, what it lists, and what happens without it.
#include "dgap/tools/arena_suite.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <set>

#include "dgap/sim/input_error.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

#define REQUIRE_ARENA()                          \
  const std::string arena = test::ArenaPath(""); \
  if (arena.empty()) GTEST_SKIP() << "../shared/arena (Arena-Rosnav data) is absent"

TEST(ArenaSuiteTest, DataFolderIsTheOptionThenTheEnvironmentThenBesideTheSources) {
  const char* saved = std::getenv("DGAP_ARENA_DIR");
  const std::string restore = saved != nullptr ? saved : "";
  unsetenv("DGAP_ARENA_DIR");
  EXPECT_EQ(fs::path(ArenaDir("")),
            (fs::path(test::SourcePath("")) / ".." / "shared" / "arena").lexically_normal());
  setenv("DGAP_ARENA_DIR", "/data/arena", 1);
  EXPECT_EQ(ArenaDir(""), "/data/arena");
  EXPECT_EQ(ArenaDir("/mine"), "/mine");
  if (saved != nullptr) {
    setenv("DGAP_ARENA_DIR", restore.c_str(), 1);
  } else {
    unsetenv("DGAP_ARENA_DIR");
  }
}

TEST(ArenaSuiteTest, MissingFolderIsOneClearInputError) {
  const std::string dir = test::TempDir("arena_missing");
  EXPECT_FALSE(HasArenaSuite(dir + "/nothing"));
  try {
    ArenaSuiteSources(dir + "/nothing");
    FAIL() << "no error";
  } catch (const sim::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(dir + "/nothing"));
    EXPECT_THAT(e.what(), HasSubstr("--arena-dir"));
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
  // A folder with only some of the maps is not the suite either.
  fs::create_directories(dir + "/partial/maps/map_empty");
  fs::create_directories(dir + "/partial/scenarios/map_empty");
  EXPECT_FALSE(HasArenaSuite(dir + "/partial"));
  EXPECT_THROW(ArenaSuiteSources(dir + "/partial"), sim::InputError);
}

TEST(ArenaSuiteTest, ListsThreeMapsOfTwentyFiveScenariosNamedAfterTheMap) {
  REQUIRE_ARENA();
  ASSERT_TRUE(HasArenaSuite(arena));
  const EpisodeList list = ListEpisodes(ArenaSuiteSources(arena), {"dgap", "path"}, 25);
  EXPECT_TRUE(list.warnings.empty());
  ASSERT_EQ(list.episodes.size(), 150u);
  std::set<std::string> worlds;
  for (const EpisodeSpec& e : list.episodes) {
    worlds.insert(e.world);
    EXPECT_EQ(fs::path(e.scenario_file).extension(), ".json");
    EXPECT_EQ(fs::path(e.map), fs::path(arena) / "maps" / e.world / "map.yaml");
  }
  EXPECT_EQ(worlds, (std::set<std::string>{"arena_hospital_large", "factory", "map_empty"}));
}

TEST(ArenaSuiteTest, CommittedEpisodesAreFoundByWorldAndScenario) {
  REQUIRE_ARENA();
  const EpisodeSpec e = ArenaEpisode(arena, "dgap", "factory", "7");
  EXPECT_EQ(e.Key(), "dgap/factory/7");
  EXPECT_EQ(fs::path(e.scenario_file), fs::path(arena) / "scenarios" / "factory" / "7.json");
  EXPECT_THROW(ArenaEpisode(arena, "dgap", "hospital", "7"), sim::InputError);
  EXPECT_THROW(ArenaEpisode(arena, "dgap", "factory", "99"), sim::InputError);
}

}  // namespace
}  // namespace dgap::tools
