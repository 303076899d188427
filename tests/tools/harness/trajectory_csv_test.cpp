// SPDX-License-Identifier: MIT
#include "dgap/tools/trajectory_csv.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/scenario.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/tools/controllers.hpp"
#include "support/bench_test_support.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

struct CsvRun {
  EpisodeResult result;
  std::vector<std::string> lines;
};

CsvRun RunWithCsv(const std::string& planner, const std::string& path) {
  sim::Scenario s = sim::LoadScenario(test::SourcePath("scenarios/empty/empty_00.yaml"));
  s.timeout = 4.0;
  const sim::StaticMap map = sim::LoadWorld(s.world);
  const sim::SimConfig sim_config;
  std::unique_ptr<Controller> controller = MakeController(planner, s, sim_config);
  TrajectoryCsv csv(path);
  CommandTap tap(*controller);
  CsvRun run{RunEpisode(map, s, sim_config, EpisodeConfig{}, tap, csv.Observer(tap)), {}};
  csv.Finish();
  run.lines = Lines(test::ReadText(path));
  return run;
}

TEST(TrajectoryCsv, ARowPerPhysicsStepWithEveryColumnAndTheSameEpisode) {
  const std::string dir = test::TempDir("trajectory_csv");
  const CsvRun run = RunWithCsv("dgap", dir + "/t.csv");
  ASSERT_FALSE(run.lines.empty());
  EXPECT_EQ(run.lines[0], kTrajectoryCsvHeader);
  const sim::SimConfig sim_config;
  const auto steps =
      static_cast<std::size_t>(std::llround(run.result.duration / sim_config.physics_dt));
  EXPECT_EQ(run.lines.size(), steps + 1);
  const std::vector<std::string> first = Cells(run.lines[1]);
  ASSERT_EQ(first.size(), 8u);
  EXPECT_DOUBLE_EQ(std::stod(first[0]), sim_config.physics_dt);
  const std::vector<std::string> last = Cells(run.lines.back());
  ASSERT_EQ(last.size(), 8u);
  EXPECT_NEAR(std::stod(last[0]), run.result.duration, 1e-3);
  EXPECT_FALSE(last[6].empty()) << "empty_00 has pedestrians";
  EXPECT_THAT(last[7], ::testing::AnyOf("ok", "no_trajectory", "fallback"));
  EXPECT_GT(std::stod(last[5]), 0.0) << "the robot is commanded to move";
  EXPECT_FALSE(fs::exists(dir + "/t.csv.tmp"));

  // The tap changes nothing: the same trajectory hash as the episode without it.
  sim::Scenario s = sim::LoadScenario(test::SourcePath("scenarios/empty/empty_00.yaml"));
  s.timeout = 4.0;
  const sim::StaticMap map = sim::LoadWorld(s.world);
  std::unique_ptr<Controller> plain = MakeController("dgap", s, sim_config);
  EXPECT_EQ(RunEpisode(map, s, sim_config, EpisodeConfig{}, *plain).trajectory_hash,
            run.result.trajectory_hash);
}

TEST(TrajectoryCsv, PedestrianTracksHaveARowPerPedestrianPerSample) {
  const std::string dir = test::TempDir("trajectory_csv_tracks");
  const CsvRun run = RunWithCsv("path", dir + "/t.csv");
  EXPECT_EQ(PedestrianTracksPath(dir + "/t.csv"), dir + "/t_pedestrians.csv");
  WritePedestrianTracksCsv(PedestrianTracksPath(dir + "/t.csv"), run.result);
  const std::vector<std::string> lines = Lines(test::ReadText(dir + "/t_pedestrians.csv"));
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], kPedestrianTracksCsvHeader);
  const std::size_t pedestrians = run.result.pedestrian_tracks.size() / run.result.samples.size();
  EXPECT_EQ(pedestrians, 15u);  // empty_00's agents
  EXPECT_EQ(lines.size(), 1 + run.result.samples.size() * pedestrians);
  const std::vector<std::string> last = Cells(lines.back());
  ASSERT_EQ(last.size(), 6u);
  EXPECT_EQ(last[1], std::to_string(pedestrians - 1));
  const sim::PedestrianState& p = run.result.pedestrian_tracks.back();
  EXPECT_NEAR(std::stod(last[2]), p.p_W.x(), 1e-4);
  EXPECT_NEAR(std::stod(last[5]), p.v_W.y(), 1e-4);
}

TEST(TrajectoryCsv, AFileThatCannotBeCreatedIsAnInputError) {
  const std::string dir = test::TempDir("trajectory_csv_bad");
  try {
    TrajectoryCsv csv(dir + "/no/such/folder/t.csv");
    ADD_FAILURE() << "accepted a path in a missing folder";
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.key(), "--trajectory");
  }
}

TEST(TrajectoryCsv, AnEpisodeThatFailsLeavesNoFile) {
  const std::string dir = test::TempDir("trajectory_csv_abandon");
  { TrajectoryCsv csv(dir + "/t.csv"); }  // destroyed without Finish(), as on an exception
  EXPECT_FALSE(fs::exists(dir + "/t.csv"));
  EXPECT_FALSE(fs::exists(dir + "/t.csv.tmp"));
}

}  // namespace
}  // namespace dgap::tools
