// SPDX-License-Identifier: MIT
#include "dgap/sim/scenario_generator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "dgap/sim/global_path.hpp"
#include "dgap/sim/input_error.hpp"
#include "dgap/sim/random.hpp"
#include "dgap/sim/static_map.hpp"
#include "support/test_paths.hpp"

namespace dgap::sim {
namespace {

namespace fs = std::filesystem;

// A 30 × 20 m room split by a wall at x = 15 with a 6 m gap at the top (y in [14, 20]), and a
// filled 3 × 3 m block. Pedestrian segments must not cross the dividing wall.
constexpr const char* kToyWorld =
    "name: toy\n"
    "bounds: {min: [0, 0], max: [30, 20]}\n"
    "resolution: 0.1\n"
    "walls:\n"
    "  - polyline: [[0, 0], [30, 0], [30, 20], [0, 20]]\n"
    "    closed: true\n"
    "  - segment: [[15, 0], [15, 14]]\n"
    "  - rect: {min: [5, 5], max: [8, 8]}\n";

/// A fresh temporary folder for the running test (tests may run in parallel processes).
std::string TestDir(const std::string& tag) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return dgap::test::TempDir(std::string(info->test_suite_name()) + "_" + info->name() + "_" + tag);
}

std::string WriteWorld(const std::string& name, const std::string& text) {
  const std::string path = TestDir(name) + "/" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

StaticMap ToyWorld() { return LoadWorld(WriteWorld("toy", kToyWorld)); }

/// Does segment a→b cross the dividing wall x = 15, y in [0, 14]?
bool CrossesDivider(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  if ((a.x() - 15.0) * (b.x() - 15.0) > 0.0) return false;
  if (a.x() == b.x()) return a.x() == 15.0;
  const double t = (15.0 - a.x()) / (b.x() - a.x());
  const double y = a.y() + t * (b.y() - a.y());
  return y <= 14.0 + 0.3;
}

/// Text of a scenario, to compare whole scenarios.
std::string Text(const Scenario& s) {
  const std::string path = TestDir("text") + "/s.yaml";
  WriteScenario(s, path);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ScenarioGenerator, ToyWorldScenariosMeetTheProtocol) {
  const StaticMap map = ToyWorld();
  const GeneratorConfig config;
  for (int index = 0; index < 8; ++index) {
    SCOPED_TRACE(index);
    const Scenario s = GenerateScenario(map, config, 2025, index);
    EXPECT_EQ(s.name, "toy_0" + std::to_string(index));
    EXPECT_EQ(s.world, map.source);
    EXPECT_EQ(s.seed, SplitSeed(2025, Stream::kScenario, index));
    EXPECT_EQ(s.timeout, 300.0);
    const double distance = (s.goal - s.start).norm();
    EXPECT_GE(distance, 18.0);
    EXPECT_LE(distance, 38.0);
    EXPECT_GE(map.WallDistance(s.start), 0.4);
    EXPECT_GE(map.WallDistance(s.goal), 0.4);
    EXPECT_FALSE(PlanGlobalPath(map, s.start, s.goal, config.robot_radius).empty());
    ASSERT_EQ(s.agents.size(), 15u);
    for (std::size_t i = 0; i < s.agents.size(); ++i) {
      const auto& w = s.agents[i].waypoints;
      ASSERT_EQ(w.size(), 2u);
      for (const Eigen::Vector2d& p : w) {
        EXPECT_GE(map.WallDistance(p), 0.4);
        EXPECT_FALSE(p.x() > 5.0 - 0.4 && p.x() < 8.0 + 0.4 && p.y() > 5.0 - 0.4 &&
                     p.y() < 8.0 + 0.4)
            << "inside or next to the block";
      }
      EXPECT_FALSE(CrossesDivider(w[0], w[1])) << "agent " << i << " walks through the wall";
      EXPECT_TRUE(map.SegmentClear(w[0], w[1], 0.35));
      EXPECT_GE((w[1] - w[0]).norm(), 2.0);
      EXPECT_LE((w[1] - w[0]).norm(), 30.0);
      EXPECT_GE((w[0] - s.start).norm(), 2.0);
      for (std::size_t j = 0; j < i; ++j) {
        EXPECT_GE((w[0] - s.agents[j].waypoints[0]).norm(), 0.7);
      }
    }
    EXPECT_TRUE(CheckGeneratorConstraints(map, config, s).empty());
  }
}

TEST(ScenarioGenerator, IsDeterministic) {
  const StaticMap map = ToyWorld();
  const GeneratorConfig config;
  const std::string a = Text(GenerateScenario(map, config, 77, 3));
  EXPECT_EQ(Text(GenerateScenario(map, config, 77, 3)), a);
  EXPECT_EQ(Text(GenerateScenario(ToyWorld(), config, 77, 3)), a) << "reloaded world";
  EXPECT_NE(Text(GenerateScenario(map, config, 77, 4)), a) << "index changes the scenario";
  EXPECT_NE(Text(GenerateScenario(map, config, 78, 3)), a) << "seed changes the scenario";
}

TEST(ScenarioGenerator, BehaviorsAndGroupsKeepThePointsAndMeetTheProtocol) {
  const StaticMap map = ToyWorld();
  const GeneratorConfig plain;
  GeneratorConfig mixed;
  mixed.behaviors = BehaviorMix::kMix;
  mixed.groups = 3;
  for (int index = 0; index < 3; ++index) {
    const Scenario a = GenerateScenario(map, plain, 5, index);
    const Scenario b = GenerateScenario(map, mixed, 5, index);
    EXPECT_EQ(a.start, b.start);
    EXPECT_EQ(a.goal, b.goal);
    ASSERT_EQ(a.agents.size(), b.agents.size());
    int followers = 0;
    for (std::size_t i = 0; i < a.agents.size(); ++i) {
      EXPECT_FALSE(a.agents[i].behavior.has_value());
      EXPECT_TRUE(b.agents[i].behavior.has_value());
      if (b.agents[i].waypoints.size() == 1) {
        ++followers;
        EXPECT_FALSE(b.agents[i].group.empty());
      } else {
        EXPECT_EQ(a.agents[i].waypoints, b.agents[i].waypoints) << "agent " << i;
      }
    }
    EXPECT_GE(followers, 3);
    EXPECT_LE(followers, 6);
    EXPECT_EQ(b.agents[0].group, "g0");
    EXPECT_EQ(b.agents[6].group, "g2");
    const std::vector<std::string> problems = CheckGeneratorConstraints(map, mixed, b);
    EXPECT_TRUE(problems.empty()) << problems.front();
  }
}

TEST(ScenarioGenerator, CheckReportsViolations) {
  const StaticMap map = ToyWorld();
  const GeneratorConfig config;
  Scenario s = GenerateScenario(map, config, 1, 0);
  s.goal = s.start + Eigen::Vector2d(1.0, 0.0);         // too close
  s.agents[0].waypoints[1] = s.agents[0].waypoints[0];  // zero-length segment
  s.agents[1].waypoints = {{10.0, 2.0}, {20.0, 2.0}};   // through the dividing wall
  s.agents.pop_back();                                  // 14 agents
  const std::vector<std::string> problems = CheckGeneratorConstraints(map, config, s);
  auto mentions = [&problems](const std::string& part) {
    for (const std::string& p : problems) {
      if (p.find(part) != std::string::npos) return true;
    }
    return false;
  };
  EXPECT_TRUE(mentions("start-goal distance"));
  EXPECT_TRUE(mentions("agent 0 segment length"));
  EXPECT_TRUE(mentions("agent 1 waypoints are not in line of sight"));
  EXPECT_TRUE(mentions("14 agents instead of 15"));
}

TEST(ScenarioGenerator, CrampedWorldIsAnInputError) {
  const StaticMap small =
      LoadWorld(WriteWorld("small",
                           "bounds: {min: [0, 0], max: [10, 8]}\nwalls:\n"
                           "  - polyline: [[0, 0], [10, 0], [10, 8], [0, 8]]\n    closed: true\n"));
  try {
    GenerateScenario(small, GeneratorConfig{}, 1, 0);
    ADD_FAILURE() << "a 10 × 8 m room cannot hold an 18 m start-goal pair";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("too cramped"), std::string::npos) << e.what();
  }
  GeneratorConfig crowded;
  crowded.min_start_goal_distance = 5.0;
  crowded.agent_count = 400;  // 0.7 m spacing cannot fit 400 starts in 10 × 8 m
  crowded.max_agent_attempts = 200;
  EXPECT_THROW(GenerateScenario(small, crowded, 1, 0), InputError);
}

TEST(ScenarioGenerator, InvalidConfigIsAnInputError) {
  GeneratorConfig config;
  config.min_start_goal_distance = 40.0;
  config.robot_radius = -1.0;
  EXPECT_EQ(config.Validate().size(), 2u);
  EXPECT_THROW(GenerateScenario(ToyWorld(), config, 1, 0), InputError);
}

std::vector<std::string> ProjectWorlds() {
  std::vector<std::string> worlds;
  const fs::path dir = dgap::test::SourcePath("worlds");
  if (!fs::is_directory(dir)) return worlds;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".yaml") worlds.push_back(entry.path().string());
  }
  std::sort(worlds.begin(), worlds.end());
  return worlds;
}

TEST(ScenarioGenerator, ProjectWorldsScenariosMeetTheProtocol) {
  const std::vector<std::string> worlds = ProjectWorlds();
  if (worlds.empty()) GTEST_SKIP() << "no worlds/*.yaml yet";
  const GeneratorConfig config;
  for (const std::string& path : worlds) {
    SCOPED_TRACE(path);
    const StaticMap map = LoadWorld(path);
    for (int index = 0; index < 2; ++index) {
      const Scenario s = GenerateScenario(map, config, 99, index);
      const std::vector<std::string> problems = CheckGeneratorConstraints(map, config, s);
      EXPECT_TRUE(problems.empty()) << problems.front();
    }
  }
}

TEST(ScenarioGenerator, CommittedScenariosLoadAndMeetTheProtocol) {
  const fs::path root = dgap::test::SourcePath("scenarios");
  std::vector<fs::path> files;
  if (fs::is_directory(root)) {
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      // The interaction suite is hand-written (its own test builds every scenario of it).
      const bool generated = *entry.path().lexically_relative(root).begin() != "interactions";
      if (entry.path().extension() == ".yaml" && generated) files.push_back(entry.path());
    }
  }
  if (files.empty()) GTEST_SKIP() << "no committed scenarios/*/*.yaml yet";
  std::sort(files.begin(), files.end());
  const GeneratorConfig config;
  std::map<std::string, StaticMap> maps;
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const Scenario s = LoadScenario(file.string());
    auto it = maps.find(s.world);
    if (it == maps.end()) it = maps.emplace(s.world, LoadWorld(s.world)).first;
    const std::vector<std::string> problems = CheckGeneratorConstraints(it->second, config, s);
    EXPECT_TRUE(problems.empty()) << problems.front();
    EXPECT_EQ(s.name, file.stem().string());
  }
}

}  // namespace
}  // namespace dgap::sim
