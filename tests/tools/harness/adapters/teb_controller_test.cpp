// SPDX-License-Identifier: MIT
#include "dgap/tools/adapters/teb_controller.hpp"

#include <gtest/gtest.h>

#include <string>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/yaml_reader.hpp"
#include "support/classic_controller_scenes.hpp"
#include "support/input_error_of.hpp"

namespace dgap::tools {
namespace {

TEST(TebControllerTest, ReachesTheGoalInAnEmptyRoomAndPassesABlockInACorridor) {
  test::ExpectReachesTheGoalAndPassesTheBlock("teb");
}

TEST(TebControllerTest, ReportsStatusCountsIterationsTimingsAndConfig) {
  const EpisodeResult r = test::ReportedEpisode("teb", "teb", "teb_plan");
  EXPECT_GE(r.counters.at("teb_iterations"), r.plan_calls);
  EXPECT_EQ(r.counters.at("nonfinite_commands"), 0);
  EXPECT_EQ(r.counters.at("teb_switches"), 0);  // one band: no homotopy class to switch to
}

TEST(TebControllerTest, DefaultsFollowTheSimulatedRobotAndLaser) {
  sim::SimConfig sim_config;
  sim_config.robot.radius = 0.3;
  sim_config.laser.range_max = 8.0;
  const baselines::TebConfig c = DefaultTebConfig(sim_config);
  EXPECT_EQ(c.robot_radius, 0.3);
  EXPECT_EQ(c.max_vel_x, sim_config.robot.max_speed);
  EXPECT_EQ(c.max_global_plan_lookahead_dist, 8.0);
  EXPECT_LE(c.acc_lim_x, sim_config.robot.max_accel);
}

TEST(TebControllerTest, ReadsItsOwnSectionOnlyAndStrictly) {
  baselines::TebConfig teb = DefaultTebConfig(sim::SimConfig{});
  ApplyTebOverrides(sim::LoadYamlString("mpc_local: {grid_size_ref: 12}\n"
                                        "teb: {dt_ref: 0.25, weight_obstacle: 80}\n"
                                        "dgap: {robot: {inf_ratio: 1.3}}\n",
                                        "overrides"),
                    "overrides", &teb);
  EXPECT_EQ(teb.dt_ref, 0.25);
  EXPECT_EQ(teb.weight_obstacle, 80.0);
  EXPECT_EQ(teb.max_global_plan_lookahead_dist, sim::LaserConfig{}.range_max);
  const std::string wrong_type = test::InputErrorOf([&] {
    ApplyTebOverrides(sim::LoadYamlString("teb: {dt_ref: fast}\n", "bad.yaml"), "bad.yaml", &teb);
  });
  EXPECT_NE(wrong_type.find("planner.teb.dt_ref: expected a number"), std::string::npos)
      << wrong_type;
  sim::Scenario invalid;
  invalid.planner_yaml = "teb: {dt_ref: -1.0}\n";
  const std::string violation =
      test::InputErrorOf([&] { MakeController("teb", invalid, sim::SimConfig{}); });
  EXPECT_NE(violation.find("planner.teb.dt_ref: must be > 0"), std::string::npos) << violation;
}

}  // namespace
}  // namespace dgap::tools
