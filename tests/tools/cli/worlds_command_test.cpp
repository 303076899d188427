// SPDX-License-Identifier: MIT
// `dgap worlds export`: the exported map and scenario copies load, and bad input names its key.

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/scenario.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/tools/commands.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

namespace fs = std::filesystem;

void RunDgap(std::vector<std::string> args) {
  CLI::App app;
  AddWorldsCommand(app);
  std::reverse(args.begin(), args.end());
  app.parse(args);
}

TEST(WorldsExport, WritesAMapAndScenariosThatRunOnIt) {
  const std::string out = test::TempDir("worlds_export");
  RunDgap({"worlds", "export", "hospital", "--resolution", "0.1", "--out", out, "--scenarios",
           test::SourcePath("scenarios/hospital")});
  const sim::StaticMap map = sim::LoadWorld(out + "/hospital_0.1m.yaml");
  EXPECT_EQ(map.name, "hospital_0.1m");
  EXPECT_DOUBLE_EQ(map.grid.resolution, 0.1);
  EXPECT_EQ(map.grid.width, 350);
  EXPECT_EQ(map.grid.height, 250);
  const sim::Scenario original =
      sim::LoadScenario(test::SourcePath("scenarios/hospital/hospital_07.yaml"));
  const sim::Scenario copy = sim::LoadScenario(out + "/hospital_0.1m/hospital_07.yaml");
  EXPECT_EQ(fs::canonical(copy.world), fs::canonical(out + "/hospital_0.1m.yaml"));
  EXPECT_EQ(copy.name, original.name);
  EXPECT_EQ(copy.seed, original.seed);
  EXPECT_EQ(copy.start, original.start);
  EXPECT_EQ(copy.goal, original.goal);
  ASSERT_EQ(copy.agents.size(), original.agents.size());
  EXPECT_EQ(copy.agents[3].waypoints, original.agents[3].waypoints);
}

TEST(WorldsExport, UnknownWorldNamesTheArgument) {
  const std::string out = test::TempDir("worlds_export_bad");
  try {
    RunDgap({"worlds", "export", "atlantis", "--out", out});
    FAIL() << "expected an InputError";
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.key(), "WORLD");
    EXPECT_NE(std::string(e.what()).find("atlantis"), std::string::npos);
  }
}

TEST(WorldsExport, NonPositiveResolutionNamesTheOption) {
  const std::string out = test::TempDir("worlds_export_res");
  try {
    RunDgap({"worlds", "export", "empty", "--resolution", "-0.1", "--out", out});
    FAIL() << "expected an InputError";
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.key(), "--resolution");
  }
}

}  // namespace
}  // namespace dgap::tools
