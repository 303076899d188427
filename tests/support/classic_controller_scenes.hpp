// SPDX-License-Identifier: MIT
#pragma once

// Scenes the classical baseline controllers (TEB, MPC local planner) are driven through in their
// tests: an empty room and a corridor with a block, and an episode runner that records the
// robot's clearance from the block and any non-finite velocity.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <memory>
#include <string>

#include "dgap/sim/scenario.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/tools/controllers.hpp"
#include "dgap/tools/episode.hpp"
#include "support/test_paths.hpp"

namespace dgap::test {

struct EpisodeRun {
  tools::EpisodeResult result;
  int nonfinite{0};
  double min_block_clearance{std::numeric_limits<double>::infinity()};
};

// Distance from p to the axis-aligned box [min, max] (0 inside).
inline double BoxDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& min,
                          const Eigen::Vector2d& max) {
  return (p - p.cwiseMax(min).cwiseMin(max)).norm();
}

inline const Eigen::Vector2d kBlockMin{9.0, 0.5}, kBlockMax{10.0, 2.0};

inline EpisodeRun RunController(const std::string& name, const sim::StaticMap& map,
                                const sim::Scenario& scenario) {
  const sim::SimConfig sim_config;
  std::unique_ptr<tools::Controller> controller = tools::MakeController(name, scenario, sim_config);
  EpisodeRun run;
  run.result = tools::RunEpisode(map, scenario, sim_config, tools::EpisodeConfig{}, *controller,
                                 [&](const sim::World& world, const tools::Observation&) {
                                   const sim::RobotState& robot = world.robot();
                                   if (!robot.v_W.allFinite()) ++run.nonfinite;
                                   run.min_block_clearance =
                                       std::min(run.min_block_clearance,
                                                BoxDistance(robot.p_W, kBlockMin, kBlockMax));
                                 });
  return run;
}

enum class CorridorEnd { kOpen, kClosed };

/// A 20 m × 3 m corridor with a 1.5 m block against its south wall half-way along, open to the
/// east unless `end` closes it.
inline sim::StaticMap CorridorWithBlock(CorridorEnd end = CorridorEnd::kOpen) {
  const std::string path = TempDir("classic_controller_scenes") + "/corridor.yaml";
  const std::string east_wall =
      end == CorridorEnd::kClosed ? "  - rect: {min: [19.5, 0.5], max: [20.0, 3.5]}\n" : "";
  std::ofstream(path) << "name: corridor\n"
                         "bounds: {min: [0.0, 0.0], max: [20.0, 4.0]}\n"
                         "resolution: 0.05\n"
                         "walls:\n"
                         "  - rect: {min: [0.0, 0.0], max: [20.0, 0.5]}\n"
                         "  - rect: {min: [0.0, 3.5], max: [20.0, 4.0]}\n"
                         "  - rect: {min: [0.0, 0.5], max: [0.5, 3.5]}\n"
                         "  - rect: {min: [9.0, 0.5], max: [10.0, 2.0]}\n"
                      << east_wall << "free_hints: [[2.0, 2.0]]\n";
  return sim::LoadWorld(path);
}

inline sim::Scenario CorridorScenario() {
  sim::Scenario s;
  s.name = "corridor_block";
  s.start = {2.0, 1.2};
  s.goal = {18.0, 1.2};
  s.timeout = 60.0;
  return s;
}

inline sim::Scenario EmptyRoomScenario() {
  sim::Scenario s = sim::LoadScenario(SourcePath("scenarios/empty/empty_00.yaml"));
  s.agents.clear();
  s.timeout = 60.0;
  return s;
}

/// Controller `name` crosses the empty room without pedestrians at a good speed, and passes the
/// corridor's block keeping robot_radius + 0.3 m (kept softly by TEB, linearised by the MPC:
/// hence a 0.1 m margin), with no collision and no non-finite command.
inline void ExpectReachesTheGoalAndPassesTheBlock(const std::string& name) {
  const sim::Scenario room = EmptyRoomScenario();
  const EpisodeRun crossing = RunController(name, sim::LoadWorld(room.world), room);
  EXPECT_EQ(crossing.result.outcome, tools::Outcome::kSuccess);
  EXPECT_EQ(crossing.result.collisions + crossing.nonfinite, 0);
  EXPECT_GT(crossing.result.mean_speed, 0.5);
  const EpisodeRun passing = RunController(name, CorridorWithBlock(), CorridorScenario());
  EXPECT_EQ(passing.result.outcome, tools::Outcome::kSuccess);
  EXPECT_EQ(passing.result.collisions + passing.nonfinite, 0);
  EXPECT_GT(passing.min_block_clearance, sim::RobotConfig{}.radius + 0.2);
}

/// A short episode of controller `name` in the empty room, with the report every classical
/// controller writes checked: one "<section>_status.*" count per planning call (some solved),
/// its config under `section` with the simulated robot's radius, one `timing` sample per call.
inline tools::EpisodeResult ReportedEpisode(const std::string& name, const std::string& section,
                                            const std::string& timing) {
  sim::Scenario s = EmptyRoomScenario();
  s.timeout = 5.0;
  const tools::EpisodeResult r = RunController(name, sim::LoadWorld(s.world), s).result;
  int solves = 0;
  for (const auto& [counter, count] : r.counters) {
    if (counter.starts_with(section + "_status.")) solves += count;
  }
  EXPECT_EQ(solves, r.plan_calls);
  EXPECT_GT(r.counters.at(section + "_status.solved"), 0);
  EXPECT_TRUE(r.controller_config.contains(section));
  EXPECT_DOUBLE_EQ(r.controller_config[section].value("robot_radius", 0.0),
                   sim::RobotConfig{}.radius);
  EXPECT_EQ(r.controller_timings.count(timing), 1u);
  if (r.controller_timings.count(timing) == 1) {
    EXPECT_EQ(r.controller_timings.at(timing).count, r.plan_calls);
  }
  return r;
}

}  // namespace dgap::test
