// SPDX-License-Identifier: MIT
#include "dgap/tools/episode.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/scenario.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/tools/controllers.hpp"
#include "dgap/tools/path_follower.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

/// A committed scenario with a shortened timeout, so the test stays quick.
sim::Scenario ShortScenario(const std::string& relative, double timeout) {
  sim::Scenario s = sim::LoadScenario(test::SourcePath(relative));
  s.timeout = timeout;
  return s;
}

EpisodeResult RunPath(const sim::Scenario& scenario) {
  const sim::StaticMap map = sim::LoadWorld(scenario.world);
  PathFollower follower;
  return RunEpisode(map, scenario, sim::SimConfig{}, EpisodeConfig{}, follower);
}

std::string Hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

TEST(EpisodeTest, PathFollowerReachesGoalInEmptyRoomWithoutAgents) {
  sim::Scenario s = ShortScenario("scenarios/empty/empty_00.yaml", 120.0);
  s.agents.clear();
  const EpisodeResult r = RunPath(s);
  EXPECT_TRUE(r.reached_goal);
  EXPECT_EQ(r.outcome, Outcome::kSuccess);
  EXPECT_EQ(r.collisions, 0);
  // Straight-line distance is a lower bound on the path; at ≤ 1 m/s the time is too.
  const double straight = (s.goal - s.start).norm() - EpisodeConfig{}.goal_radius;
  EXPECT_GE(r.path_length, straight - 1e-6);
  EXPECT_GE(r.time_to_goal, straight / sim::RobotConfig{}.max_speed);
  EXPECT_LE(r.time_to_goal, 2.0 * straight);
  EXPECT_GT(r.mean_speed, 0.5);
  // The stage split covers the episode: every stage ran, and together they fit in the total.
  const StageSeconds& t = r.stage_seconds;
  for (const double stage : {t.setup, t.scan, t.perception, t.planning, t.control, t.physics}) {
    EXPECT_GT(stage, 0.0);
  }
  EXPECT_LE(t.setup + t.scan + t.perception + t.planning + t.control + t.physics, t.total);
}

TEST(EpisodeTest, CountsStandingTimeAndDirectionReversals) {
  // 10 Hz samples: 1 s standing, 2 s east, 1.5 s west (a reversal), 2 s north (a 90° turn is
  // none), then 0.5 s creeping east at 0.1 m/s (too slow to count).
  std::vector<TrajectorySample> samples;
  auto add = [&](int n, const Eigen::Vector2d& v) {
    for (int k = 0; k < n; ++k) {
      samples.push_back({0.1 * static_cast<double>(samples.size()), {0.0, 0.0}, v});
    }
  };
  add(10, {0.0, 0.0});
  add(20, {1.0, 0.0});
  add(15, {-0.8, 0.1});
  add(20, {0.0, 1.0});
  add(5, {0.1, 0.0});
  const MotionCounts counts = CountMotion(samples, 0.1);
  EXPECT_NEAR(counts.stand_still_time, 1.0, 1e-9);
  EXPECT_EQ(counts.direction_reversals, 1);
  // Dithering: east and west every 0.5 s for 4 s is a reversal every half second.
  samples.clear();
  for (int k = 0; k < 8; ++k)
    add(5, k % 2 == 0 ? Eigen::Vector2d(0.6, 0.0) : Eigen::Vector2d(-0.6, 0.0));
  EXPECT_EQ(CountMotion(samples, 0.1).direction_reversals, 7);
  EXPECT_EQ(CountMotion(samples, 0.1).stand_still_time, 0.0);
}

TEST(EpisodeTest, RecordsWhoHitWhom) {
  // The path follower drives east along y = 11 m; a pedestrian walks west along the same line.
  sim::Scenario s = ShortScenario("scenarios/empty/empty_00.yaml", 40.0);
  s.start = {5.0, 11.0};
  s.goal = {23.0, 11.0};
  s.agents = {{{{14.0, 11.0}, {1.0, 11.0}}}};
  const EpisodeResult r = RunPath(s);
  ASSERT_GE(r.collisions, 1);
  ASSERT_EQ(static_cast<int>(r.collision_events.size()), r.collisions);
  const CollisionEvent& first = r.collision_events.front();
  EXPECT_TRUE(first.pedestrian);
  EXPECT_GT(first.robot_closing, 0.0);       // the robot drove into it ...
  EXPECT_GT(first.pedestrian_closing, 0.0);  // ... and it walked into the robot
  EXPECT_NEAR(first.p_W.y(), 11.0, 0.5);
  EXPECT_GT(first.time, 0.0);
  const nlohmann::json j = ToJson(r);
  ASSERT_EQ(j.at("collision_events").size(), r.collision_events.size());
  EXPECT_EQ(j.at("collision_events")[0].at("with"), "pedestrian");
  EXPECT_DOUBLE_EQ(j.at("collision_events")[0].at("time").get<double>(), first.time);
}

TEST(EpisodeTest, TimeoutComesFirst) {
  const EpisodeResult r = RunPath(ShortScenario("scenarios/hospital/hospital_00.yaml", 5.0));
  EXPECT_FALSE(r.reached_goal);
  EXPECT_EQ(r.outcome, Outcome::kTimeout);
  EXPECT_NEAR(r.duration, 5.0, 1e-9);
  EXPECT_EQ(r.plan_calls, 25);  // 5 s at 5 Hz
}

TEST(EpisodeTest, TwoRunsInOneProcessAgreeBitForBit) {
  const sim::Scenario s = ShortScenario("scenarios/factory/factory_03.yaml", 30.0);
  const EpisodeResult a = RunPath(s);
  const EpisodeResult b = RunPath(s);
  EXPECT_EQ(a.trajectory_hash, b.trajectory_hash);
  EXPECT_EQ(a.collisions, b.collisions);
  EXPECT_EQ(a.path_length, b.path_length);
  EXPECT_EQ(a.min_pedestrian_distance, b.min_pedestrian_distance);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    ASSERT_EQ(a.samples[i].robot.x(), b.samples[i].robot.x()) << i;
    ASSERT_EQ(a.samples[i].robot.y(), b.samples[i].robot.y()) << i;
  }
}

TEST(EpisodeTest, SeedChangesThePedestrians) {
  sim::Scenario s = ShortScenario("scenarios/empty/empty_01.yaml", 20.0);
  const EpisodeResult a = RunPath(s);
  s.seed += 1;
  const EpisodeResult b = RunPath(s);
  EXPECT_NE(a.trajectory_hash, b.trajectory_hash);
}

// Golden hashes of three short episodes. A change here means the simulation changed: update
// the values deliberately, in the same commit, and say why.
TEST(EpisodeTest, GoldenTrajectoryHashes) {
  struct Case {
    const char* scenario;
    const char* hash;
  };
  const Case cases[] = {
      {"scenarios/empty/empty_00.yaml", "f46646414469d910"},
      {"scenarios/factory/factory_00.yaml", "e56e17ed433d7dfb"},
      {"scenarios/hospital/hospital_00.yaml", "f455d998b209570c"},
  };
  for (const Case& c : cases) {
    const EpisodeResult r = RunPath(ShortScenario(c.scenario, 20.0));
    EXPECT_EQ(Hex(r.trajectory_hash), c.hash) << c.scenario;
  }
}

// Every planner replays bit for bit: two runs of the same episode, each with a fresh controller
// (dynamic gap's MPC included: its CPU-time budget must never bind), give one trajectory hash.
TEST(EpisodeTest, EveryPlannerReplaysBitForBit) {
  const sim::Scenario s = ShortScenario("scenarios/factory/factory_00.yaml", 8.0);
  const sim::StaticMap map = sim::LoadWorld(s.world);
  for (const std::string& name : ControllerNames()) {
    std::uint64_t hashes[2] = {0, 0};
    for (std::uint64_t& h : hashes) {
      const auto controller = MakeController(name, s, sim::SimConfig{});
      h = RunEpisode(map, s, sim::SimConfig{}, EpisodeConfig{}, *controller).trajectory_hash;
    }
    EXPECT_EQ(hashes[0], hashes[1]) << name;
  }
}

// AdvanceToControl stops before a control call with that step's scan and plan done; stepping
// on from there makes the same calls in the same order as Step alone, so the same episode.
TEST(EpisodeTest, AdvanceToControlKeepsTheEpisode) {
  const sim::Scenario s = ShortScenario("scenarios/hospital/hospital_00.yaml", 6.0);
  const sim::StaticMap map = sim::LoadWorld(s.world);
  const auto reference = MakeController("dgap", s, sim::SimConfig{});
  const std::uint64_t expected =
      RunEpisode(map, s, sim::SimConfig{}, EpisodeConfig{}, *reference).trajectory_hash;
  const auto controller = MakeController("dgap", s, sim::SimConfig{});
  EpisodeScheduler scheduler(map, s, sim::SimConfig{}, EpisodeConfig{}, *controller);
  int controls = 0;
  while (scheduler.AdvanceToControl()) {
    const double scan_time = scheduler.observation().time;
    EXPECT_DOUBLE_EQ(scan_time, scheduler.world().time());
    ++controls;
    scheduler.Step();
  }
  EXPECT_EQ(controls, 60);
  EXPECT_EQ(scheduler.Finish().trajectory_hash, expected);
}

/// A controller declaring rates the 5 ms physics step cannot schedule.
class BadRatesController final : public Controller {
 public:
  ControllerRates rates() const override { return {30.0, 0.0, 10.0}; }
  sim::VelocityCommand Control(const Observation&) override { return {}; }
  std::string_view name() const override { return "bad_rates"; }
};

TEST(EpisodeTest, RejectsRatesThatAreNotWholeSteps) {
  // (Validate(ControllerRates) itself: controller_test.cpp.)
  EpisodeConfig config;
  config.sample_rate = 30.0;
  ASSERT_EQ(Validate(config, 0.005).size(), 1u);

  const sim::Scenario s = ShortScenario("scenarios/empty/empty_00.yaml", 1.0);
  const sim::StaticMap map = sim::LoadWorld(s.world);
  BadRatesController bad;
  EXPECT_THROW(RunEpisode(map, s, sim::SimConfig{}, EpisodeConfig{}, bad), sim::InputError);
  PathFollower follower;
  EXPECT_THROW(RunEpisode(map, s, sim::SimConfig{}, config, follower), sim::InputError);
}

TEST(EpisodeTest, SummariseGivesMeanP95Max) {
  std::vector<double> v;
  for (int i = 1; i <= 100; ++i) v.push_back(i);
  const TimingStats s = Summarise(v);
  EXPECT_DOUBLE_EQ(s.mean, 50.5);
  EXPECT_DOUBLE_EQ(s.p95, 95.0);
  EXPECT_DOUBLE_EQ(s.max, 100.0);
  EXPECT_EQ(s.count, 100);
}

}  // namespace
}  // namespace dgap::tools
