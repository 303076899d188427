// SPDX-License-Identifier: MIT
// The classical baselines ("mpc", "teb") as controllers in full episodes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/scenario.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/sim/yaml_reader.hpp"
#include "dgap/tools/controllers.hpp"
#include "dgap/tools/episode.hpp"
#include "dgap/tools/mpc_local_controller.hpp"
#include "dgap/tools/teb_controller.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

struct EpisodeRun {
  EpisodeResult result;
  int nonfinite{0};
  double min_block_clearance{std::numeric_limits<double>::infinity()};
};

// Distance from p to the axis-aligned box [min, max] (0 inside).
double BoxDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& min,
                   const Eigen::Vector2d& max) {
  return (p - p.cwiseMax(min).cwiseMin(max)).norm();
}

const Eigen::Vector2d kBlockMin{9.0, 0.5}, kBlockMax{10.0, 2.0};

EpisodeRun RunController(const std::string& name, const sim::StaticMap& map,
                         const sim::Scenario& scenario) {
  const sim::SimConfig sim_config;
  std::unique_ptr<Controller> controller = MakeController(name, scenario, sim_config);
  EpisodeRun run;
  run.result = RunEpisode(map, scenario, sim_config, EpisodeConfig{}, *controller,
                          [&](const sim::World& world, const Observation&) {
                            const sim::RobotState& robot = world.robot();
                            if (!robot.v_W.allFinite()) ++run.nonfinite;
                            run.min_block_clearance =
                                std::min(run.min_block_clearance,
                                         BoxDistance(robot.p_W, kBlockMin, kBlockMax));
                          });
  return run;
}

/// A 20 m × 3 m corridor with a 1.5 m block against its south wall half-way along.
sim::StaticMap CorridorWithBlock() {
  const std::string path = test::TempDir("classic_controllers_test") + "/corridor.yaml";
  std::ofstream(path) << "name: corridor\n"
                         "bounds: {min: [0.0, 0.0], max: [20.0, 4.0]}\n"
                         "resolution: 0.05\n"
                         "walls:\n"
                         "  - rect: {min: [0.0, 0.0], max: [20.0, 0.5]}\n"
                         "  - rect: {min: [0.0, 3.5], max: [20.0, 4.0]}\n"
                         "  - rect: {min: [0.0, 0.5], max: [0.5, 3.5]}\n"
                         "  - rect: {min: [9.0, 0.5], max: [10.0, 2.0]}\n"
                         "free_hints: [[2.0, 2.0]]\n";
  return sim::LoadWorld(path);
}

sim::Scenario CorridorScenario() {
  sim::Scenario s;
  s.name = "corridor_block";
  s.start = {2.0, 1.2};
  s.goal = {18.0, 1.2};
  s.timeout = 60.0;
  return s;
}

sim::Scenario EmptyRoomScenario() {
  sim::Scenario s = sim::LoadScenario(test::SourcePath("scenarios/empty/empty_00.yaml"));
  s.agents.clear();
  s.timeout = 60.0;
  return s;
}

class ClassicControllerTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ClassicControllerTest, ReachesTheGoalInAnEmptyRoom) {
  const sim::Scenario s = EmptyRoomScenario();
  const EpisodeRun run = RunController(GetParam(), sim::LoadWorld(s.world), s);
  EXPECT_EQ(run.result.outcome, Outcome::kSuccess);
  EXPECT_EQ(run.result.collisions, 0);
  EXPECT_GT(run.result.mean_speed, 0.5);
  EXPECT_EQ(run.nonfinite, 0);
}

TEST_P(ClassicControllerTest, PassesABlockInACorridorKeepingItsDistance) {
  const EpisodeRun run = RunController(GetParam(), CorridorWithBlock(), CorridorScenario());
  EXPECT_EQ(run.result.outcome, Outcome::kSuccess);
  EXPECT_EQ(run.result.collisions, 0);
  EXPECT_EQ(run.nonfinite, 0);
  // Both keep robot_radius + 0.3 m by default (TEB softly, hence the margin).
  EXPECT_GT(run.min_block_clearance, sim::RobotConfig{}.radius + 0.2);
}

TEST_P(ClassicControllerTest, ReportsStatusCountsTimingsAndConfig) {
  sim::Scenario s = EmptyRoomScenario();
  s.timeout = 5.0;
  const EpisodeRun run = RunController(GetParam(), sim::LoadWorld(s.world), s);
  const EpisodeResult& r = run.result;
  const std::string section = GetParam() == "mpc" ? "mpc_local" : "teb";
  int solves = 0;
  for (const auto& [name, count] : r.counters) {
    if (name.starts_with(section + "_status.")) solves += count;
  }
  EXPECT_EQ(solves, r.plan_calls);
  EXPECT_GT(r.counters.at(section + "_status.solved"), 0);
  ASSERT_TRUE(r.controller_config.contains(section));
  EXPECT_DOUBLE_EQ(r.controller_config[section]["robot_radius"].get<double>(),
                   sim::RobotConfig{}.radius);
  EXPECT_EQ(r.controller_timings.size(), 1u);
  EXPECT_EQ(r.controller_timings.begin()->second.count, r.plan_calls);
}

// A solver that cannot succeed: the controller reports the status and brakes; the episode
// runs to its end without an exception or a non-finite command. Only the MPC planner (on Ipopt
// alone, `active_set_changes: 0`) has an iteration budget that can fail; TEB's only failing
// budget is CPU time, which would make the test depend on the machine's speed (it failed once
// under load), so TEB's braking fallback is tested at the planner level.
TEST(ClassicControllerFailureTest, SolverFailureIsCountedAndBrakes) {
  sim::Scenario s = EmptyRoomScenario();
  s.timeout = 3.0;
  s.planner = sim::LoadYamlString("mpc_local: {max_iter: 0, active_set_changes: 0}\n", "overrides");
  const EpisodeRun run = RunController("mpc", sim::LoadWorld(s.world), s);
  const std::string counter = "mpc_local_status.max_iter";
  EXPECT_EQ(run.result.counters.at(counter), run.result.plan_calls);
  EXPECT_EQ(run.result.plan_fallbacks, run.result.plan_calls);
  EXPECT_EQ(run.nonfinite, 0);
  EXPECT_LT(run.result.path_length, 0.01);  // never got going
}

INSTANTIATE_TEST_SUITE_P(Baselines, ClassicControllerTest, ::testing::Values("mpc", "teb"));

TEST(ClassicControllerOverridesTest, OwnSectionIsStrictOthersAreIgnored) {
  const YAML::Node node = sim::LoadYamlString(
      "mpc_local: {grid_size_ref: 12, min_obstacle_dist: 0.4}\n"
      "teb: {dt_ref: 0.25, weight_obstacle: 80}\n"
      "dgap: {robot: {inf_ratio: 1.3}}\n",
      "overrides");
  baselines::MpcLocalConfig mpc = DefaultMpcLocalConfig(sim::SimConfig{});
  ApplyMpcLocalOverrides(node, "overrides", &mpc);
  EXPECT_EQ(mpc.grid_size_ref, 12);
  EXPECT_EQ(mpc.min_obstacle_dist, 0.4);
  baselines::TebConfig teb = DefaultTebConfig(sim::SimConfig{});
  ApplyTebOverrides(node, "overrides", &teb);
  EXPECT_EQ(teb.dt_ref, 0.25);
  EXPECT_EQ(teb.weight_obstacle, 80.0);
  EXPECT_EQ(teb.max_global_plan_lookahead_dist, sim::LaserConfig{}.range_max);

  const YAML::Node bad_mpc = sim::LoadYamlString("mpc_local: {grid_size: 12}\n", "bad.yaml");
  try {
    ApplyMpcLocalOverrides(bad_mpc, "bad.yaml", &mpc);
    FAIL() << "unknown key accepted";
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("grid_size"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
  }
  EXPECT_THROW(
      ApplyTebOverrides(sim::LoadYamlString("teb: {dt_ref: fast}\n", "bad.yaml"), "bad.yaml", &teb),
      sim::InputError);
  sim::Scenario invalid;
  invalid.planner = sim::LoadYamlString("teb: {dt_ref: -1.0}\n", "overrides");
  EXPECT_THROW(MakeController("teb", invalid, sim::SimConfig{}), sim::InputError);
}

}  // namespace
}  // namespace dgap::tools
