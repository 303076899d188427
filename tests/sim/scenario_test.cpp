// SPDX-License-Identifier: MIT
#include "dgap/sim/scenario.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/yaml_reader.hpp"
#include "support/test_paths.hpp"

namespace dgap::sim {
namespace {

namespace fs = std::filesystem;

void WriteText(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << text;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A fresh temporary folder for the running test (tests may run in parallel processes).
std::string TestDir(const std::string& tag) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return dgap::test::TempDir(std::string(info->test_suite_name()) + "_" + info->name() + "_" + tag);
}

bool SameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool SameBits(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return SameBits(a.x(), b.x()) && SameBits(a.y(), b.y());
}

/// A scenario folder with a world file next to it: <tmp>/scenarios/s.yaml, <tmp>/worlds/w.yaml.
class ScenarioFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = TestDir("files");
    world_ = dir_ + "/worlds/w.yaml";
    WriteText(world_, "# the loader only checks that the world file exists\n");
  }

  std::string Write(const std::string& text) {
    const std::string path = dir_ + "/scenarios/s.yaml";
    WriteText(path, text);
    return path;
  }

  /// Loads `text` expecting an InputError; checks file, line and key.
  void ExpectError(const std::string& text, int line, const std::string& key,
                   const std::string& message_part) {
    const std::string path = Write(text);
    try {
      LoadScenario(path);
      ADD_FAILURE() << "no error for:\n" << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_NE(std::string(e.what()).find(message_part), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }

  std::string dir_;
  std::string world_;
};

constexpr const char* kValid =
    "name: demo\n"
    "world: ../worlds/w.yaml\n"
    "seed: 18446744073709551615\n"
    "timeout: 120.5\n"
    "robot: {start: [1.5, -2], start_yaw: 0.25, goal: [20, 8.125]}\n"
    "agents:\n"
    "  - waypoints: [[1, 2], [3, 4], [5, 6]]\n"
    "  - waypoints: [[-1, -2], [-3, -4]]\n"
    "planner: {gap: {min_width: 0.6}, horizon: 25}\n";

TEST_F(ScenarioFiles, LoadsEveryField) {
  const std::string path = Write(kValid);
  const Scenario s = LoadScenario(path);
  EXPECT_EQ(s.name, "demo");
  EXPECT_EQ(s.source, path);
  EXPECT_EQ(s.world, fs::path(world_).lexically_normal().string());
  EXPECT_EQ(s.seed, 18446744073709551615ULL);
  EXPECT_EQ(s.timeout, 120.5);
  EXPECT_EQ(s.start, Eigen::Vector2d(1.5, -2.0));
  EXPECT_EQ(s.start_yaw, 0.25);
  EXPECT_EQ(s.goal, Eigen::Vector2d(20.0, 8.125));
  EXPECT_EQ(s.goal_yaw, 0.0);
  ASSERT_EQ(s.agents.size(), 2u);
  ASSERT_EQ(s.agents[0].waypoints.size(), 3u);
  EXPECT_EQ(s.agents[0].waypoints[2], Eigen::Vector2d(5.0, 6.0));
  EXPECT_EQ(s.agents[1].waypoints[1], Eigen::Vector2d(-3.0, -4.0));
  const YAML::Node planner = LoadYamlString(s.planner_yaml, path);
  ASSERT_TRUE(planner.IsMap());
  EXPECT_EQ(planner["gap"]["min_width"].as<double>(), 0.6);
  EXPECT_EQ(planner["horizon"].as<int>(), 25);
}

TEST_F(ScenarioFiles, PlannerLayerParsesAtTheFilesOwnLinesAndColumns) {
  // A block between other keys, a comment on the key's line: only the block is in the layer.
  const std::string block = Write(
      "world: ../worlds/w.yaml\n"
      "seed: 7\n"
      "planner:   # tuned\n"
      "  dgap:\n"
      "    robot: {inf_ratio: 1.5}\n"
      "  mpc: {horizon: 25}\n"
      "robot: {start: [0, 0], goal: [1, 1]}\n");
  const Scenario s = LoadScenario(block);
  const YAML::Node p = LoadYamlString(s.planner_yaml, block);
  EXPECT_EQ(p.size(), 2u);
  EXPECT_EQ(LineOfKey(p, "dgap"), 4);
  EXPECT_EQ(LineOfKey(p, "mpc"), 6);
  EXPECT_EQ(LineOfKey(p["dgap"]["robot"], "inf_ratio"), 5);
  EXPECT_EQ(p["dgap"]["robot"]["inf_ratio"].Mark().column, 23);

  // A flow mapping on the key's line.
  const Scenario f =
      LoadScenario(Write("world: ../worlds/w.yaml\nseed: 7\nrobot: {start: [0, 0], goal: [1, 1]}\n"
                         "planner: {mpc: {horizon: 25}}\n"));
  const YAML::Node fp = LoadYamlString(f.planner_yaml, "f");
  EXPECT_EQ(fp["mpc"]["horizon"].as<int>(), 25);
  EXPECT_EQ(LineOf(fp), 4);
  EXPECT_EQ(fp.Mark().column, 9);

  // A flow-style top level: the block is re-emitted on its own line.
  const Scenario t = LoadScenario(
      Write("{world: ../worlds/w.yaml, seed: 7, robot: {start: [0, 0], goal: [1, 1]},\n"
            " planner: {mpc: {horizon: 25}}}\n"));
  const YAML::Node tp = LoadYamlString(t.planner_yaml, "t");
  EXPECT_EQ(tp["mpc"]["horizon"].as<int>(), 25);
  EXPECT_EQ(LineOfKey(tp, "mpc"), 2);
}

TEST_F(ScenarioFiles, OptionalKeysTakeDefaults) {
  const Scenario s =
      LoadScenario(Write("world: ../worlds/w.yaml\nseed: 7\n"
                         "robot: {start: [0, 0], goal: [1, 1]}\n"));
  EXPECT_EQ(s.name, "s");  // the file stem
  EXPECT_EQ(s.timeout, 300.0);
  EXPECT_EQ(s.start_yaw, 0.0);
  EXPECT_TRUE(s.agents.empty());
  EXPECT_TRUE(s.planner_yaml.empty());
}

TEST_F(ScenarioFiles, RoundTripIsExact) {
  Scenario s;
  s.name = "round: trip #1";  // needs quoting
  s.world = world_;
  s.seed = 0x8000000000000001ULL;
  s.timeout = 1.0 / 3.0;
  s.start = {0.1, -1e-300};
  s.start_yaw = -3.141592653589793;
  s.goal = {12345.678901234567, 2.0 / 7.0};
  s.goal_yaw = 1e-17;
  s.agents.push_back(AgentSpec{{{0.3, 0.7}, {987654.3210987654, -5e-324}}});  // |x| ≤ 1e6 m
  s.agents.push_back(AgentSpec{{{std::nextafter(1.0, 2.0), 0.0}, {-0.0, 4.0}, {9.0, 9.5}}});
  s.planner_yaml = "{mpc: {horizon: 25, weight: 0.1}, label: \"007\"}";

  const std::string out = dir_ + "/out/sub/rt.yaml";
  fs::create_directories(fs::path(out).parent_path());
  WriteScenario(s, out);
  EXPECT_NE(ReadText(out).find("world: ../../worlds/w.yaml"), std::string::npos)
      << "world is written relative to the output file:\n"
      << ReadText(out);

  const Scenario r = LoadScenario(out);
  EXPECT_EQ(r.name, s.name);
  EXPECT_EQ(r.world, s.world);
  EXPECT_EQ(r.seed, s.seed);
  EXPECT_TRUE(SameBits(r.timeout, s.timeout));
  EXPECT_TRUE(SameBits(r.start, s.start));
  EXPECT_TRUE(SameBits(r.start_yaw, s.start_yaw));
  EXPECT_TRUE(SameBits(r.goal, s.goal));
  EXPECT_TRUE(SameBits(r.goal_yaw, s.goal_yaw));
  ASSERT_EQ(r.agents.size(), s.agents.size());
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    ASSERT_EQ(r.agents[i].waypoints.size(), s.agents[i].waypoints.size());
    for (std::size_t j = 0; j < s.agents[i].waypoints.size(); ++j) {
      EXPECT_TRUE(SameBits(r.agents[i].waypoints[j], s.agents[i].waypoints[j]))
          << "agent " << i << " waypoint " << j;
    }
  }
  const YAML::Node written = LoadYamlString(r.planner_yaml, out);
  EXPECT_EQ(YAML::Dump(written), YAML::Dump(YAML::Load(s.planner_yaml)));
  EXPECT_EQ(written["label"].as<std::string>(), "007");

  const std::string again = dir_ + "/out/sub/rt2.yaml";
  WriteScenario(r, again);
  EXPECT_EQ(ReadText(again), ReadText(out)) << "writing a loaded scenario is idempotent";
}

TEST_F(ScenarioFiles, UnknownKeyNamesFileLineAndKey) {
  ExpectError(
      "world: ../worlds/w.yaml\nseed: 1\nrobot:\n  start: [0, 0]\n  goal: [1, 1]\n"
      "  speed: 2\n",
      6, "robot.speed", "unknown key");
  ExpectError(
      "world: ../worlds/w.yaml\nseed: 1\nrobot: {start: [0, 0], goal: [1, 1]}\n"
      "agent: []\n",
      4, "agent", "unknown key");
}

TEST_F(ScenarioFiles, WrongTypeNamesFileLineAndKey) {
  ExpectError("world: ../worlds/w.yaml\nseed: abc\nrobot: {start: [0, 0], goal: [1, 1]}\n", 2,
              "seed", "non-negative integer");
  ExpectError("world: ../worlds/w.yaml\nseed: 1\nrobot:\n  start: [0, x]\n  goal: [1, 1]\n", 4,
              "robot.start[1]", "expected a number");
  ExpectError(
      "world: ../worlds/w.yaml\nseed: 1\nrobot: {start: [0, 0], goal: [1, 1]}\n"
      "agents: {waypoints: []}\n",
      4, "agents", "expected a list");
  ExpectError(
      "world: ../worlds/w.yaml\nseed: 1\nrobot: {start: [0, 0], goal: [1, 1]}\n"
      "planner: 3\n",
      4, "planner", "mapping");
}

TEST_F(ScenarioFiles, NonFiniteNumbersAreRejected) {
  ExpectError(
      "world: ../worlds/w.yaml\nseed: 1\ntimeout: .nan\n"
      "robot: {start: [0, 0], goal: [1, 1]}\n",
      3, "timeout", "finite");
  ExpectError(
      "world: ../worlds/w.yaml\nseed: 1\nrobot: {start: [0, 0], goal: [1, 1]}\n"
      "agents:\n  - waypoints: [[0, 0],\n                [.inf, 1]]\n",
      6, "agents[0].waypoints[1][0]", "finite");
}

TEST_F(ScenarioFiles, NoWaypointIsRejected) {
  ExpectError(
      "world: ../worlds/w.yaml\nseed: 1\nrobot: {start: [0, 0], goal: [1, 1]}\n"
      "agents:\n  - waypoints: [[0, 0], [1, 1]]\n  - waypoints: []\n",
      6, "agents[1].waypoints", "at least 1 waypoint");
}

constexpr const char* kHead =
    "world: ../worlds/w.yaml\nseed: 1\nrobot: {start: [0, 0], goal: [1, 1]}\nagents:\n";

TEST_F(ScenarioFiles, AgentsDescribeThemselves) {
  const Scenario s = LoadScenario(
      Write(std::string(kHead) +
            "  - waypoints: [[0, 0], {at: [4, 0], wait: 2.5}, [4, 4]]\n"
            "    loop: shuttle\n    speed: 0.8\n    radius: 0.25\n    behavior: curious\n"
            "  - waypoints: [[1, 1], [2, 2]]\n    loop: once\n    group: friends\n"
            "  - waypoints: [[1, 2]]\n    group: friends\n    behavior: scared\n"
            "  - waypoints: [[5, 5]]\n"));
  ASSERT_EQ(s.agents.size(), 4u);
  const AgentSpec& a = s.agents[0];
  EXPECT_EQ(a.waypoints[1], Eigen::Vector2d(4, 0));
  EXPECT_EQ(a.waits, (std::vector<double>{0.0, 2.5, 0.0}));
  EXPECT_EQ(a.loop, WaypointLoop::kShuttle);
  EXPECT_EQ(a.speed, 0.8);
  EXPECT_EQ(a.radius, 0.25);
  EXPECT_EQ(a.behavior, Behavior::kCurious);
  EXPECT_EQ(s.LineOf("agents[0].waypoints[1]"), 5);
  EXPECT_EQ(s.agents[1].loop, WaypointLoop::kOnce);
  EXPECT_EQ(s.agents[1].group, "friends");
  EXPECT_EQ(s.agents[2].behavior, Behavior::kScared);
  // Unset keys keep today's pedestrian: no waits, cycle, the config's speed, radius, behaviour.
  const AgentSpec& plain = s.agents[3];
  EXPECT_TRUE(plain.waits.empty());
  EXPECT_EQ(plain.loop, WaypointLoop::kCycle);
  EXPECT_FALSE(plain.speed || plain.radius || plain.behavior);
  EXPECT_TRUE(plain.group.empty());
}

TEST_F(ScenarioFiles, BadAgentKeysNameFileLineAndKey) {
  const std::string one = "  - waypoints: [[0, 0], [1, 1]]\n";
  ExpectError(std::string(kHead) + one + "    behavior: angry\n", 6, "agents[0].behavior",
              "unknown value 'angry' (expected regular | impassive | surprised | curious | "
              "scared | threatening)");
  ExpectError(std::string(kHead) + one + "    loop: pingpong\n", 6, "agents[0].loop",
              "expected cycle | shuttle | once");
  ExpectError(std::string(kHead) + one + "    speed: .nan\n", 6, "agents[0].speed", "finite");
  ExpectError(std::string(kHead) + one + "    speed: -0.5\n", 6, "agents[0].speed", "> 0");
  ExpectError(std::string(kHead) + one + "    radius: 0\n", 6, "agents[0].radius", "> 0");
  ExpectError(std::string(kHead) + one + "    radius: 3\n", 6, "agents[0].radius", "at most");
  ExpectError(std::string(kHead) + one + "    mood: calm\n", 6, "agents[0].mood", "");
  ExpectError(std::string(kHead) + "  - waypoints: [[0, 0], {at: [1, 1], wait: -1}]\n", 5,
              "agents[0].waypoints[1].wait", ">= 0");
  ExpectError(std::string(kHead) + "  - waypoints: [[0, 0], {at: [1, 1], pause: 1}]\n", 5,
              "agents[0].waypoints[1].pause", "");
  ExpectError(std::string(kHead) + "  - waypoints: [[0, 0], {wait: 1}]\n", 5,
              "agents[0].waypoints[1]", "missing required key 'agents[0].waypoints[1].at'");
  ExpectError(std::string(kHead) + one + "    group: g\n" +
                  "  - waypoints: [[2, 2], [3, 3]]\n    group: g\n",
              7, "agents[1].waypoints", "agents[0] leads group 'g'");
  ExpectError(std::string(kHead) + one + "    group: g\n" +
                  "  - waypoints: [[2, 2]]\n    group: g\n    loop: once\n",
              9, "agents[1].loop", "set the loop there");
}

TEST_F(ScenarioFiles, AgentFieldsRoundTrip) {
  Scenario s;
  s.world = world_;
  AgentSpec a{{{0, 0}, {1.5, 2}}};
  a.waits = {0.0, 1.25};
  a.loop = WaypointLoop::kOnce;
  a.speed = 0.7;
  a.radius = 0.35;
  a.behavior = Behavior::kThreatening;
  a.group = "g 1";
  s.agents = {a, AgentSpec{{{3, 3}}}};
  s.agents[1].group = "g 1";
  const std::string out = dir_ + "/out/agents.yaml";
  fs::create_directories(fs::path(out).parent_path());
  WriteScenario(s, out);
  const Scenario r = LoadScenario(out);
  ASSERT_EQ(r.agents.size(), 2u);
  EXPECT_EQ(r.agents[0].waits, a.waits);
  EXPECT_EQ(r.agents[0].loop, a.loop);
  EXPECT_EQ(r.agents[0].speed, a.speed);
  EXPECT_EQ(r.agents[0].radius, a.radius);
  EXPECT_EQ(r.agents[0].behavior, a.behavior);
  EXPECT_EQ(r.agents[0].group, a.group);
  EXPECT_EQ(r.agents[1].group, a.group);
  EXPECT_EQ(r.agents[1].waypoints.size(), 1u);
}

TEST_F(ScenarioFiles, MissingWorldFileIsRejected) {
  ExpectError("seed: 1\nworld: ../worlds/nowhere.yaml\nrobot: {start: [0, 0], goal: [1, 1]}\n", 2,
              "world", "does not exist");
}

TEST_F(ScenarioFiles, MissingRequiredKeyIsRejected) {
  ExpectError("world: ../worlds/w.yaml\nseed: 1\nrobot:\n  start: [0, 0]\n", 4, "robot",
              "missing required key 'robot.goal'");
}

TEST_F(ScenarioFiles, NonPositiveTimeoutIsRejected) {
  ExpectError(
      "world: ../worlds/w.yaml\nseed: 1\ntimeout: 0\nrobot: {start: [0, 0], goal: [1, 1]}\n", 3,
      "timeout", "positive");
}

TEST_F(ScenarioFiles, MalformedYamlNamesFileAndLine) {
  ExpectError(
      "world: ../worlds/w.yaml\nseed: 1\nrobot: {start: [0, 0], goal: [1, 1]\n"
      "agents: [\n",
      4, "", "malformed YAML");
}

TEST_F(ScenarioFiles, JsonNeedsAMap) {
  const std::string json = dir_ + "/scenarios/7.json";
  WriteText(json, "{}");
  EXPECT_THROW(LoadScenario(json), InputError);
  EXPECT_THROW(LoadScenario(json, ""), InputError);
  try {
    LoadScenario(json);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--map"), std::string::npos) << e.what();
  }
  // Our YAML scenarios name their own world, so a map is an error rather than silently ignored.
  EXPECT_THROW(LoadScenario(Write(kValid), world_), InputError);
  EXPECT_EQ(LoadScenario(Write(kValid), "").name, "demo");
}

TEST_F(ScenarioFiles, MissingFileIsAnInputError) {
  EXPECT_THROW(LoadScenario(dir_ + "/nowhere.yaml"), InputError);
}

TEST_F(ScenarioFiles, UnwritableOutputIsAnInputError) {
  Scenario s;
  s.world = world_;
  EXPECT_THROW(WriteScenario(s, dir_ + "/no/such/dir/s.yaml"), InputError);
}

}  // namespace
}  // namespace dgap::sim
