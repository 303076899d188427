// SPDX-License-Identifier: MIT
#include "dgap/tools/episode_record.hpp"

#include <gtest/gtest.h>

#include <string>

#include "dgap/tools/provenance.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

TEST(EpisodeRecordTest, SimConfigIsWrittenWithItsValuesBySection) {
  sim::SimConfig c;
  c.physics_dt = 0.01;
  c.robot.radius = 0.3;
  c.laser.beams = 360;
  c.pedestrians.body = sim::PedestrianBody::kLegs;
  const nlohmann::json j = ToJson(c);
  EXPECT_EQ(j["physics_dt"], 0.01);
  EXPECT_EQ(j["robot"]["radius"], 0.3);
  EXPECT_EQ(j["laser"]["beams"], 360);
  EXPECT_EQ(j["laser"]["range_max"], c.laser.range_max);
  EXPECT_EQ(j["pedestrians"]["body"], "legs");
  EXPECT_EQ(ToJson(sim::SimConfig{})["pedestrians"]["body"], "disc");
}

TEST(EpisodeRecordTest, EpisodeConfigCarriesTheControllersRates) {
  EpisodeConfig config;
  config.goal_radius = 0.5;
  const nlohmann::json j = ToJson(config, ControllerRates{20.0, 4.0, 8.0});
  EXPECT_EQ(j["goal_radius"], 0.5);
  EXPECT_EQ(j["scan_rate"], 20.0);
  EXPECT_EQ(j["plan_rate"], 4.0);
  EXPECT_EQ(j["control_rate"], 8.0);
  EXPECT_EQ(j["sample_rate"], config.sample_rate);
}

TEST(EpisodeRecordTest, DefaultRunConfigIsTheDefaultsRecordConfig) {
  const nlohmann::json j = DefaultRunConfig();
  EXPECT_EQ(j["sim"], ToJson(sim::SimConfig{}));
  EXPECT_EQ(j["episode"], ToJson(EpisodeConfig{}, ControllerRates{}));
}

TEST(EpisodeRecordTest, TheRecordNamesWhatRanAndHashesItsInputs) {
  sim::Scenario scenario = sim::LoadScenario(test::SourcePath("scenarios/empty/empty_00.yaml"));
  EpisodeResult result;
  result.controller_config = {{"path", {{"speed", 1.0}}}};
  const nlohmann::json r =
      MakeEpisodeRecord(scenario, "path", sim::SimConfig{}, EpisodeConfig{}, result);
  EXPECT_EQ(r["scenario"], scenario.name);
  EXPECT_EQ(r["world"], "empty");
  EXPECT_EQ(r["planner"], "path");
  EXPECT_EQ(r["seed"], scenario.seed);
  EXPECT_EQ(r["provenance"]["scenario_hash"], FileHash(scenario.source));
  EXPECT_EQ(r["provenance"]["world_hash"], FileHash(scenario.world));
  EXPECT_EQ(r["provenance"]["build"], BuildProvenance());
  EXPECT_EQ(r["config"]["controller"], result.controller_config);
  EXPECT_EQ(r["config"]["sim"], ToJson(sim::SimConfig{}));
  EXPECT_EQ(r["provenance"]["config_hash"], TextHash(r["config"].dump()));
  EXPECT_TRUE(r.contains("outcome"));
}

}  // namespace
}  // namespace dgap::tools
