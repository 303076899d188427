// SPDX-License-Identifier: MIT
// Import of Arena-Rosnav scenario JSON: the 75 DGap files (read from ../shared/arena, skipped
// when absent) and hand-written bad inputs.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/scenario.hpp"
#include "support/test_paths.hpp"

namespace dgap::sim {
namespace {

namespace fs = std::filesystem;

/// One row of dgap_scenarios.csv: world,scenario,kind,index,x0,y0,x1,y1.
struct CsvRow {
  Eigen::Vector2d p0;
  Eigen::Vector2d p1;
};
using CsvKey = std::tuple<std::string, int, std::string, int>;

std::map<CsvKey, CsvRow> ReadCsv(const std::string& path) {
  std::ifstream in(path);
  std::map<CsvKey, CsvRow> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::vector<std::string> f;
    for (std::string field; std::getline(fields, field, ',');) f.push_back(field);
    if (f.size() != 8) continue;
    auto num = [](const std::string& s) { return std::strtod(s.c_str(), nullptr); };
    rows[{f[0], std::stoi(f[1]), f[2], std::stoi(f[3])}] =
        CsvRow{{num(f[4]), num(f[5])}, {num(f[6]), num(f[7])}};
  }
  return rows;
}

TEST(ArenaImport, AllDgapScenariosMatchTheCsv) {
  const std::string csv_path = dgap::test::ArenaPath("dgap_scenarios.csv");
  if (csv_path.empty()) GTEST_SKIP() << "../shared/arena is absent: Arena data not available";
  const std::map<CsvKey, CsvRow> csv = ReadCsv(csv_path);
  ASSERT_EQ(csv.size(), 75u * 16u);
  std::set<std::uint64_t> seeds;
  int imported = 0;
  for (const std::string world : {"map_empty", "factory", "arena_hospital_large"}) {
    const std::string map = dgap::test::ArenaPath("maps/" + world + "/map.yaml");
    ASSERT_FALSE(map.empty()) << world;
    for (int index = 0; index < 25; ++index) {
      const std::string json =
          dgap::test::ArenaPath("scenarios/" + world + "/" + std::to_string(index) + ".json");
      ASSERT_FALSE(json.empty()) << world << "/" << index;
      SCOPED_TRACE(json);
      const Scenario s = ImportArenaScenario(json, map);
      ++imported;
      EXPECT_EQ(s.name, world + "/" + std::to_string(index));
      EXPECT_EQ(s.world, fs::path(map).lexically_normal().string());
      EXPECT_EQ(s.source, json);
      EXPECT_EQ(s.start_yaw, 0.0);
      EXPECT_EQ(s.goal_yaw, 0.0);
      const CsvRow& robot = csv.at({world, index, "robot", 0});
      EXPECT_EQ(s.start, robot.p0);
      EXPECT_EQ(s.goal, robot.p1);
      ASSERT_EQ(s.agents.size(), 15u);
      for (int a = 0; a < 15; ++a) {
        const CsvRow& agent = csv.at({world, index, "agent", a});
        ASSERT_EQ(s.agents[a].waypoints.size(), 2u);
        EXPECT_EQ(s.agents[a].waypoints[0], agent.p0) << "agent " << a;
        EXPECT_EQ(s.agents[a].waypoints[1], agent.p1) << "agent " << a;
      }
      seeds.insert(s.seed);
      EXPECT_EQ(ImportArenaScenario(json, map).seed, s.seed) << "seed is deterministic";
    }
  }
  EXPECT_EQ(imported, 75);
  EXPECT_EQ(seeds.size(), 75u) << "every file gets its own seed";
}

TEST(ArenaImport, LoadScenarioWithMapImportsJson) {
  const std::string json = dgap::test::ArenaPath("scenarios/factory/7.json");
  const std::string map = dgap::test::ArenaPath("maps/factory/map.yaml");
  if (json.empty() || map.empty()) GTEST_SKIP() << "../shared/arena is absent";
  const Scenario s = LoadScenario(json, map);
  EXPECT_EQ(s.name, "factory/7");
  EXPECT_EQ(s.start, Eigen::Vector2d(0.5, -7.5));
  EXPECT_EQ(s.agents.size(), 15u);
}

/// A fresh temporary folder for the running test (tests may run in parallel processes).
std::string TestDir(const std::string& tag) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return dgap::test::TempDir(std::string(info->test_suite_name()) + "_" + info->name() + "_" + tag);
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

/// Hand-written JSON files against a stand-in map file (the importer only checks it exists).
class ArenaBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = TestDir("arena");
    map_ = dir_ + "/map.yaml";
    std::ofstream(map_) << "image: map.pgm\n";
  }

  void ExpectError(const std::string& json, int line, const std::string& key,
                   const std::string& message_part) {
    const std::string path = dir_ + "/bad.json";
    std::ofstream(path) << json;
    try {
      ImportArenaScenario(path, map_);
      ADD_FAILURE() << "no error for: " << json;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
      // Every error carries a line now (json_lines.hpp); `line` 0 means any line of the file.
      if (line > 0) {
        EXPECT_EQ(e.line(), line) << e.what();
      } else {
        EXPECT_GE(e.line(), 1) << e.what();
      }
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_NE(std::string(e.what()).find(message_part), std::string::npos) << e.what();
    }
  }

  static std::string Agent(const std::string& waypoints = "[[1, 2, 0], [3, 4, 0]]",
                           const std::string& pos = "[1, 2, 0]", const std::string& extra = "") {
    return "{\"name\": \"agent0\", \"pos\": " + pos +
           ", \"type\": \"adult\", \"model\": \"actor1\", \"waypoints\": " + waypoints +
           ", \"waypoint_mode\": 1" + extra + "}";
  }

  static std::string Doc(
      const std::string& dynamic, const std::string& static_list = "[]",
      const std::string& robots = "[{\"start\": [0.5, -7.5, 0.0], \"goal\": [20, 8, 1.5]}]") {
    return "{\"robots\": " + robots + ",\n \"obstacles\": {\"static\": " + static_list +
           ", \"interactive\": [], \"dynamic\": [" + dynamic + "]}}\n";
  }

  std::string dir_;
  std::string map_;
};

TEST_F(ArenaBadInput, AWellFormedFileImports) {
  const std::string path = dir_ + "/good.json";
  std::ofstream(path) << Doc(Agent());
  const Scenario s = ImportArenaScenario(path, map_);
  EXPECT_EQ(s.goal, Eigen::Vector2d(20.0, 8.0));
  EXPECT_EQ(s.goal_yaw, 1.5);
  ASSERT_EQ(s.agents.size(), 1u);
  EXPECT_EQ(s.agents[0].waypoints[1], Eigen::Vector2d(3.0, 4.0));
}

TEST_F(ArenaBadInput, MalformedJsonNamesTheLine) {
  ExpectError("{\"robots\": [\n  {\"start\": [0, 0, 0],\n   \"goal\": [1, 1, 0],,\n", 3, "",
              "malformed JSON");
}

TEST_F(ArenaBadInput, MissingKeys) {
  ExpectError("{\"obstacles\": {\"dynamic\": []}}", 0, "robots", "missing required key");
  ExpectError(Doc("", "[]", "[{\"start\": [0, 0, 0]}]"), 0, "robots[0].goal",
              "missing required key");
  ExpectError(Replace(Doc(Agent()), "\"waypoints\"", "\"wayp\""), 0, "obstacles.dynamic[0].wayp",
              "unknown key");
}

TEST_F(ArenaBadInput, NonNumericValues) {
  ExpectError(Doc(Agent("[[1, 2, 0], [\"3\", 4, 0]]")), 0, "obstacles.dynamic[0].waypoints[1][0]",
              "expected a number");
  ExpectError(Doc("", "[]", "[{\"start\": [0, true, 0], \"goal\": [1, 1, 0]}]"), 0,
              "robots[0].start[1]", "expected a number");
  ExpectError(Replace(Doc(Agent()), "\"waypoint_mode\": 1", "\"waypoint_mode\": \"1\""), 0,
              "obstacles.dynamic[0].waypoint_mode", "expected 0 (loop) or 1 (random)");
  ExpectError(Replace(Doc(Agent()), "\"model\": \"actor1\"", "\"model\": 1"), 0,
              "obstacles.dynamic[0].model", "expected a string");
}

TEST_F(ArenaBadInput, UnsupportedContent) {
  ExpectError(Doc(Agent(), "[{\"name\": \"shelf0\", \"model\": \"shelf\", \"pos\": [1, 1, 0]}]"), 0,
              "obstacles.static", "not supported");
  ExpectError(Doc(Agent("[[1, 2, 0], [3, 4, 0], [5, 6, 0]]")), 0, "obstacles.dynamic[0].waypoints",
              "exactly 2 waypoints");
  ExpectError(Doc(Agent("[[1, 2, 0]]")), 0, "obstacles.dynamic[0].waypoints",
              "exactly 2 waypoints");
  ExpectError(Doc(Agent("[[1, 2, 0], [3, 4, 0]]", "[9, 9, 0]")), 0, "obstacles.dynamic[0].pos",
              "first waypoint");
  ExpectError(Doc("", "[]", "[]"), 0, "robots", "exactly one robot");
  ExpectError(Doc(Agent("[[1, 2, 0], [3, 4, 0]]", "[1, 2, 0]", ", \"vmax\": 2")), 0,
              "obstacles.dynamic[0].vmax", "unknown key");
}

TEST_F(ArenaBadInput, MissingFiles) {
  const std::string path = dir_ + "/good.json";
  std::ofstream(path) << Doc(Agent());
  EXPECT_THROW(ImportArenaScenario(path, dir_ + "/no_map.yaml"), InputError);
  EXPECT_THROW(ImportArenaScenario(dir_ + "/nothing.json", map_), InputError);
}

}  // namespace
}  // namespace dgap::sim
