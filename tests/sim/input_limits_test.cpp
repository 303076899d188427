// SPDX-License-Identifier: MIT
#include "dgap/sim/input_limits.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/scenario.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/sim/yaml_reader.hpp"
#include "support/test_paths.hpp"

namespace dgap::sim {
namespace {

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The shortest text that reads back as `value` (as the README writes it).
std::string FormatValue(double value) {
  char buffer[32];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed);
  return {buffer, result.ptr};
}

TEST(InputLimitsTest, TheReadmeStatesEveryLimitOfTheTable) {
  const std::string readme = ReadText(test::SourcePath("README.md"));
  std::set<std::string> names;
  for (const limits::InputLimit& limit : limits::InputLimitTable()) {
    EXPECT_TRUE(names.insert(limit.name).second) << limit.name;
    const std::string row = "| `" + std::string(limit.name) + "` | " + FormatValue(limit.value);
    EXPECT_NE(readme.find(row), std::string::npos) << "README lacks the row " << row;
  }
}

/// An Arena scenario with `agents` shuttling pedestrians.
std::string ArenaWithAgents(std::size_t agents) {
  std::string text =
      R"({"robots": [{"start": [1, 1], "goal": [2, 2]}], "obstacles": {"dynamic": [)";
  for (std::size_t i = 0; i < agents; ++i) {
    text += std::string(i == 0 ? "" : ",") + R"({"waypoints": [[1, 2], [2, 1]]})";
  }
  return text + "]}}\n";
}

TEST(InputLimitsTest, ArenaJsonHasTheAgentLimitOfYaml) {
  const std::string dir = test::TempDir("input_limits");
  const std::string map = dir + "/limits_map.yaml";
  std::ofstream(map) << "image: m.pgm\n";
  const std::string ok = dir + "/limits_ok.json";
  std::ofstream(ok) << ArenaWithAgents(limits::kMaxAgents);
  EXPECT_EQ(ImportArenaScenario(ok, map).agents.size(), limits::kMaxAgents);
  const std::string over = dir + "/limits_over.json";
  std::ofstream(over) << ArenaWithAgents(limits::kMaxAgents + 1);
  try {
    ImportArenaScenario(over, map);
    FAIL() << "1001 agents accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "obstacles.dynamic");
    EXPECT_NE(e.message().find("at most 1000 agents"), std::string::npos) << e.what();
  }
}

TEST(InputLimitsTest, TheCostGuardWarnsThenRefusesUnlessAllowed) {
  Scenario committed;
  committed.source = "s.yaml";
  committed.agents.resize(15);
  committed.timeout = 300.0;
  EXPECT_DOUBLE_EQ(EpisodeCost(committed, 0.005), 1.0);
  EXPECT_EQ(CheckEpisodeCost(committed, 0.005, false), "");
  Scenario day = committed;
  day.timeout = 86400.0;  // 288 committed episodes: warned about, run
  EXPECT_NE(CheckEpisodeCost(day, 0.005, false).find("may take minutes"), std::string::npos);
  try {
    CheckEpisodeCost(committed, 1e-6, false);  // 5000 committed episodes
    FAIL() << "refusal expected";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "physics_dt");  // what the caller's Overrides::Guard relocates
    EXPECT_NE(e.message().find("predicted work 5e+03 committed episodes"), std::string::npos)
        << e.what();
    EXPECT_NE(e.message().find("--allow-long"), std::string::npos);
  }
  EXPECT_NE(CheckEpisodeCost(committed, 1e-6, true), "");
  Scenario crowd = day;
  crowd.agents.resize(1000);
  EXPECT_THROW(CheckEpisodeCost(crowd, 0.005, false), InputError);
}

TEST(InputLimitsTest, YamlNodesAreCountedBeforeAnyIsBuilt) {
  std::string text = "[";
  for (std::size_t i = 0; i <= limits::kMaxYamlNodes; ++i) text += "0,";
  text += "0]\n";
  try {
    LoadYamlString(text, "nodes.yaml");
    FAIL() << "more nodes than the limit accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("more than 500000 YAML nodes"), std::string::npos) << e.what();
  }
}

TEST(InputLimitsTest, AWorldHasAtMostTheWallSegmentsOfAMap) {
  const std::string path = test::TempDir("input_limits_world") + "/poly.yaml";
  std::string text = "bounds: {min: [0, 0], max: [10, 10]}\nwalls:\n  - polyline: [";
  for (std::size_t i = 0; i < limits::kMaxWallSegments + 2; ++i) {
    text += std::string(i == 0 ? "" : ", ") + (i % 2 == 0 ? "[1, 1]" : "[2, 2]");
  }
  std::ofstream(path) << text << "]\n";
  try {
    LoadWorld(path);
    FAIL() << "100001 edges accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "walls[0].polyline");
    EXPECT_NE(e.message().find("at most 100000 wall edges"), std::string::npos) << e.what();
  }
}

TEST(InputLimitsTest, FifosAndFoldersAreNotRegularFiles) {
  const std::string dir = test::TempDir("input_limits_fifo");
  const std::string fifo = dir + "/scenario.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& path : {fifo, dir}) {
    try {
      LoadScenario(path);
      FAIL() << path;
    } catch (const InputError& e) {
      EXPECT_NE(e.message().find("not a regular file"), std::string::npos) << e.what();
    }
  }
  try {
    ImportArenaScenario(dir + "/scenario.yaml", dir);
    FAIL() << "a FIFO read as Arena JSON";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("a FIFO or device"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dgap::sim
