// SPDX-License-Identifier: MIT
#include "dgap/tools/adapters/dwa_controller.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/scenario.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/sim/yaml_reader.hpp"
#include "dgap/tools/controllers.hpp"
#include "dgap/tools/episode.hpp"
#include "support/classic_controller_scenes.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

EpisodeResult RunDwa(const sim::StaticMap& map, const sim::Scenario& scenario) {
  const sim::SimConfig sim_config;
  std::unique_ptr<Controller> controller = MakeController("dwa", scenario, sim_config);
  EXPECT_EQ(controller->name(), "dwa");
  return RunEpisode(map, scenario, sim_config, EpisodeConfig{}, *controller);
}

using test::CorridorWithBlock;

TEST(DwaControllerTest, ReachesTheGoalInAnEmptyRoom) {
  sim::Scenario s = sim::LoadScenario(test::SourcePath("scenarios/empty/empty_00.yaml"));
  s.agents.clear();
  s.timeout = 60.0;
  const EpisodeResult r = RunDwa(sim::LoadWorld(s.world), s);
  EXPECT_EQ(r.outcome, Outcome::kSuccess);
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GT(r.mean_speed, 0.5);
  EXPECT_EQ(r.counters.at("dwa_status.ok"), r.plan_calls);
}

TEST(DwaControllerTest, GoesAroundABlockInACorridor) {
  sim::Scenario s;
  s.name = "corridor_block";
  s.start = {2.0, 1.2};
  s.goal = {18.0, 1.2};
  s.timeout = 60.0;
  const EpisodeResult r = RunDwa(CorridorWithBlock(), s);
  EXPECT_EQ(r.outcome, Outcome::kSuccess);
  EXPECT_EQ(r.collisions, 0);
  bool passed_north = false;
  for (const TrajectorySample& sample : r.samples) {
    if (sample.robot.x() > 9.0 && sample.robot.x() < 10.0) {
      EXPECT_GT(sample.robot.y(), 2.0 + sim::RobotConfig{}.radius);
      passed_north = true;
    }
  }
  EXPECT_TRUE(passed_north);
  EXPECT_GT(r.counters.at("dwa_rejected.collision"), 0);  // the block was in the way
}

TEST(DwaControllerTest, ReportsEffectiveConfigAndStatusCounts) {
  sim::Scenario s = sim::LoadScenario(test::SourcePath("scenarios/hospital/hospital_00.yaml"));
  s.timeout = 5.0;
  s.planner_yaml = "dwa: {sim_time: 1.2, vx_samples: 7}\n";
  const EpisodeResult r = RunDwa(sim::LoadWorld(s.world), s);
  EXPECT_DOUBLE_EQ(r.controller_config["dwa"]["sim_time"].get<double>(), 1.2);
  EXPECT_EQ(r.controller_config["dwa"]["vx_samples"].get<int>(), 7);
  EXPECT_DOUBLE_EQ(r.controller_config["dwa"]["robot_radius"].get<double>(),
                   sim::RobotConfig{}.radius);
  int plans = 0;
  for (const auto& [name, count] : r.counters) {
    if (name.starts_with("dwa_status.")) plans += count;
  }
  EXPECT_EQ(plans, r.plan_calls);
  EXPECT_EQ(r.counters.at("dwa_status.no_valid_trajectory"), r.plan_no_trajectory);
}

TEST(DwaControllerTest, OverridesAreStrictInsideTheDwaSectionOnly) {
  DwaControllerConfig config = DefaultDwaConfig(sim::SimConfig{});
  ApplyDwaOverrides(sim::LoadYamlString("dwa: {occdist_scale: 0.05, local_costmap_size: 6.0}\n"
                                        "mpc: {anything: 1}\n",
                                        "overrides"),
                    "overrides", &config);
  EXPECT_EQ(config.dwa.occdist_scale, 0.05);
  EXPECT_EQ(config.dwa.local_costmap_size, 6.0);
  try {
    ApplyDwaOverrides(sim::LoadYamlString("dwa:\n  sim_tme: 2.0\n", "overrides.yaml"),
                      "overrides.yaml", &config);
    FAIL() << "unknown key accepted";
  } catch (const sim::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("overrides.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("sim_tme"), std::string::npos) << what;
  }
  EXPECT_THROW(
      ApplyDwaOverrides(sim::LoadYamlString("dwa: {vx_samples: many}\n", "o"), "o", &config),
      sim::InputError);
  sim::Scenario bad;
  bad.planner_yaml = "dwa: {sim_time: -1}\n";
  EXPECT_THROW(MakeController("dwa", bad, sim::SimConfig{}), sim::InputError);
}

}  // namespace
}  // namespace dgap::tools
