// SPDX-License-Identifier: MIT
#include "dgap/tools/adapters/dgap_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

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

/// Runs the dgap controller from the registry and checks every command it sends is finite.
struct DgapRun {
  EpisodeResult result;
  int commands{0};
  int nonfinite{0};
};

DgapRun RunDgap(const sim::StaticMap& map, const sim::Scenario& scenario) {
  const sim::SimConfig sim_config;
  std::unique_ptr<Controller> controller = MakeController("dgap", scenario, sim_config);
  DgapRun run;
  run.result = RunEpisode(map, scenario, sim_config, EpisodeConfig{}, *controller,
                          [&](const sim::World& world, const Observation&) {
                            ++run.commands;
                            if (!world.robot().v_W.allFinite()) ++run.nonfinite;
                          });
  return run;
}

using test::CorridorEnd;
using test::CorridorWithBlock;

TEST(DgapControllerTest, ReachesTheGoalInAnEmptyRoom) {
  sim::Scenario s = sim::LoadScenario(test::SourcePath("scenarios/empty/empty_00.yaml"));
  s.agents.clear();
  s.timeout = 60.0;
  const DgapRun run = RunDgap(sim::LoadWorld(s.world), s);
  EXPECT_EQ(run.result.outcome, Outcome::kSuccess);
  EXPECT_EQ(run.result.collisions, 0);
  EXPECT_GT(run.result.mean_speed, 0.5);  // it drives, not creeps
  EXPECT_EQ(run.nonfinite, 0);
}

// Empty room, the robot drives 18 m east; four pedestrians walk west along and across its
// line, straight at it (pedestrians ignore the robot). With projection.moving_returns off the
// same episode ends in a collision (measured when this test was written).
TEST(DgapControllerTest, OncomingPedestriansDoNotHitTheRobot) {
  sim::Scenario s = sim::LoadScenario(test::SourcePath("scenarios/empty/empty_00.yaml"));
  s.start = {5.0, 11.0};
  s.goal = {23.0, 11.0};
  s.timeout = 90.0;
  s.agents = {{{{11.0, 11.0}, {1.0, 11.0}}},
              {{{14.0, 11.4}, {2.0, 10.6}}},
              {{{17.0, 10.6}, {3.0, 11.4}}},
              {{{12.0, 14.0}, {8.0, 8.0}}}};
  const DgapRun run = RunDgap(sim::LoadWorld(s.world), s);
  EXPECT_EQ(run.result.outcome, Outcome::kSuccess);
  EXPECT_EQ(run.result.collisions, 0);
  EXPECT_TRUE(run.result.collision_events.empty());
  EXPECT_GT(run.result.counters.at("safety_filter_moving_active"), 0);
  EXPECT_EQ(run.nonfinite, 0);
}

using test::CorridorScenario;

TEST(DgapControllerTest, GoesAroundABlockInACorridor) {
  const DgapRun run = RunDgap(CorridorWithBlock(CorridorEnd::kOpen), CorridorScenario());
  EXPECT_EQ(run.result.outcome, Outcome::kSuccess);
  EXPECT_EQ(run.result.collisions, 0);
  EXPECT_EQ(run.nonfinite, 0);
  // It passed the block on its north side, with at least the robot's radius to spare.
  bool passed_north = false;
  for (const TrajectorySample& sample : run.result.samples) {
    if (sample.robot.x() > 9.0 && sample.robot.x() < 10.0) {
      EXPECT_GT(sample.robot.y(), 2.0 + sim::RobotConfig{}.radius);
      passed_north = true;
    }
  }
  EXPECT_TRUE(passed_north);
}

// In front of the closed end every ray returns, no gap contains the goal and the planner
// stands still; the final approach drives the last metres.
TEST(DgapControllerTest, FinalApproachReachesAGoalInFrontOfAWall) {
  const DgapRun run = RunDgap(CorridorWithBlock(CorridorEnd::kClosed), CorridorScenario());
  EXPECT_EQ(run.result.outcome, Outcome::kSuccess);
  EXPECT_EQ(run.result.collisions, 0);
  EXPECT_GT(run.result.counters.at("goal_approaches"), 0);
  EXPECT_EQ(run.result.plan_fallbacks, run.result.counters.at("goal_approaches"));
}

TEST(DgapControllerTest, FillsCountersTimingsAndConfig) {
  sim::Scenario s = sim::LoadScenario(test::SourcePath("scenarios/hospital/hospital_00.yaml"));
  s.timeout = 10.0;
  s.planner_yaml = "controller: {mpc_every: 2}\n";
  const DgapRun run = RunDgap(sim::LoadWorld(s.world), s);
  const EpisodeResult& r = run.result;
  EXPECT_EQ(run.nonfinite, 0);
  int mpc_solves = 0;
  for (const auto& [name, count] : r.counters) {
    if (name.starts_with("mpc_status.")) mpc_solves += count;
  }
  const int controls = r.control_time.count;
  const int held = r.counters.at("mpc_held_commands");
  EXPECT_EQ(mpc_solves + held + r.counters.at("repulsion_commands"), controls);
  // The MPC runs on every second control step; the filter on every step.
  EXPECT_GT(held, 0);
  EXPECT_LE(held, mpc_solves);
  EXPECT_GE(held, mpc_solves - 1 - r.counters.at("repulsion_commands"));
  EXPECT_GT(r.counters.at("mpc_status.solved"), 0);
  int plans = 0;
  for (const auto& [name, count] : r.counters) {
    if (name.starts_with("plan_status.")) plans += count;
  }
  EXPECT_EQ(plans, r.plan_calls);
  ASSERT_TRUE(r.controller_timings.contains("mpc_solve"));
  const TimingStats& mpc = r.controller_timings.at("mpc_solve");
  EXPECT_EQ(mpc.count, mpc_solves);
  EXPECT_GT(mpc.max, 0.0);
  EXPECT_LE(mpc.median, mpc.p95);
  EXPECT_LE(mpc.p95, mpc.max);
  EXPECT_EQ(r.controller_timings.at("perception").count, 250);  // 10 s at 25 Hz
  EXPECT_DOUBLE_EQ(r.controller_config["mpc"]["dt"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(r.controller_config["dgap"]["robot.robot_radius"].get<double>(),
                   sim::RobotConfig{}.radius);
  const nlohmann::json json = ToJson(r);
  EXPECT_TRUE(json["counters"].contains("safety_filter_active"));
  EXPECT_TRUE(json["controller_timings"]["mpc_solve"].contains("p95"));
}

TEST(DgapControllerTest, MpcOnEveryControlStepByDefault) {
  sim::Scenario s = sim::LoadScenario(test::SourcePath("scenarios/hospital/hospital_00.yaml"));
  s.timeout = 5.0;
  const EpisodeResult r = RunDgap(sim::LoadWorld(s.world), s).result;
  EXPECT_EQ(r.counters.at("mpc_held_commands"), 0);
  EXPECT_EQ(r.controller_timings.at("mpc_solve").count + r.counters.at("repulsion_commands"),
            r.control_time.count);
}

TEST(DgapControllerTest, OverridesAreAppliedAndUnknownKeysRejected) {
  DgapControllerConfig config = DefaultDgapConfig(sim::SimConfig{});
  ApplyOverrides(sim::LoadYamlString("mpc: {q_position: 2.5}\n"
                                     "projection: {r_zero: 0.8}\n"
                                     "dgap: {robot: {inf_ratio: 1.3}}\n",
                                     "overrides"),
                 "overrides", &config);
  EXPECT_EQ(config.mpc.q_position, 2.5);
  EXPECT_EQ(config.projection.r_zero, 0.8);
  EXPECT_EQ(config.planner.robot.inf_ratio, 1.3);
  EXPECT_THROW(
      ApplyOverrides(sim::LoadYamlString("mpc: {q_pos: 2.5}\n", "overrides"), "overrides", &config),
      sim::InputError);
  EXPECT_THROW(ApplyOverrides(sim::LoadYamlString("dgap: {robot: {radius: 1}}\n", "overrides"),
                              "overrides", &config),
               sim::InputError);
  sim::Scenario bad;
  bad.planner_yaml = "projection: {r_zero: 0.1}\n";
  EXPECT_THROW(MakeController("dgap", bad, sim::SimConfig{}), sim::InputError);
  for (const char* rate : {"controller: {mpc_every: 0}\n", "controller: {mpc_every: 6}\n"}) {
    bad.planner_yaml = rate;
    EXPECT_THROW(MakeController("dgap", bad, sim::SimConfig{}), sim::InputError) << rate;
  }
}

TEST(DgapControllerTest, ViolationsNameTheirFullKeyPath) {
  sim::Scenario bad;
  bad.source = "bad.yaml";
  bad.planner_yaml = "projection: {r_zero: -1}\ndgap: {robot: {robot_radius: -1}}\n";
  try {
    MakeController("dgap", bad, sim::SimConfig{});
    FAIL() << "no InputError";
  } catch (const sim::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.yaml:2: "), std::string::npos)
        << what;  // the first violation's section
    EXPECT_NE(what.find("planner.projection.r_zero: must be > r_unity (got -1)"), std::string::npos)
        << what;
    EXPECT_NE(what.find("planner.dgap.robot.robot_radius: must be > 0 (got -1)"), std::string::npos)
        << what;
    EXPECT_EQ(what.find("projection.projection"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace dgap::tools
