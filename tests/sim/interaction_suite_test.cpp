// SPDX-License-Identifier: MIT
// The hand-written interaction suite (scenarios/interactions, issue 29 item 4): every scenario
// loads, its world builds with it (points clear of walls), and the suite covers its list.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "dgap/sim/scenario.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/sim/world.hpp"
#include "support/test_paths.hpp"

namespace dgap::sim {
namespace {

namespace fs = std::filesystem;

TEST(InteractionSuite, EveryScenarioBuildsItsWorld) {
  const fs::path root = dgap::test::SourcePath("scenarios/interactions");
  ASSERT_TRUE(fs::is_directory(root));
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  EXPECT_GE(files.size(), 16u);
  std::map<std::string, StaticMap> maps;
  std::set<Behavior> behaviors;
  std::set<std::string> worlds;
  bool group = false, wait = false;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const Scenario s = LoadScenario(file.string());
    EXPECT_EQ(s.name, file.parent_path().filename().string() + "/" + file.stem().string());
    auto it = maps.find(s.world);
    if (it == maps.end()) it = maps.emplace(s.world, LoadWorld(s.world)).first;
    EXPECT_NO_THROW(World(it->second, s, SimConfig{}));
    EXPECT_LE(s.timeout, 120.0) << "short scenarios";
    worlds.insert(file.parent_path().filename().string());
    for (const AgentSpec& agent : s.agents) {
      if (agent.behavior) behaviors.insert(*agent.behavior);
      group = group || !agent.group.empty();
      wait = wait || !agent.waits.empty();
    }
  }
  EXPECT_GE(worlds.size(), 5u);
  EXPECT_TRUE(group);
  EXPECT_TRUE(wait);
  for (const Behavior b : {Behavior::kRegular, Behavior::kSurprised, Behavior::kCurious,
                           Behavior::kScared, Behavior::kThreatening}) {
    EXPECT_EQ(behaviors.count(b), 1u) << "a scenario for " << ToString(b);
  }
}

}  // namespace
}  // namespace dgap::sim
