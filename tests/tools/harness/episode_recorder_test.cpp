// SPDX-License-Identifier: MIT
#include "dgap/tools/episode_recorder.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "dgap/sim/scenario.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/tools/adapters/path_follower.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

sim::Scenario ShortScenario(const std::string& relative, double timeout) {
  sim::Scenario s = sim::LoadScenario(test::SourcePath(relative));
  s.timeout = timeout;
  return s;
}

/// A controller that never moves the robot.
class StandStill final : public Controller {
 public:
  sim::VelocityCommand Control(const Observation& /*obs*/) override { return {}; }
  std::string_view name() const override { return "stand"; }
};

/// Turns while driving and "plans" one fixed gap in R at each plan call, remembering the robot
/// pose of the scan it planned on, as a real planner would see it.
class TurningFakePlanner final : public Controller {
 public:
  TurningFakePlanner() {
    gaps_[0].left.p_R = {1.0, 0.0};
    gaps_[0].right.p_R = {0.0, 1.0};
    plan_.debug.simplified_gaps = gaps_;
  }
  void OnScan(const Observation& obs) override {
    scan_time_ = obs.time;
    scan_pose_ = {obs.robot->p_W, obs.robot->yaw};
  }
  tools::PlanOutcome Plan(const Observation& /*obs*/) override {
    plan_.scan_time = scan_time_;
    plan_.status = dgap::PlanStatus::kGoToGoal;
    planned_pose_ = scan_pose_;
    has_plan_ = true;
    return tools::PlanOutcome::kOk;
  }
  sim::VelocityCommand Control(const Observation& /*obs*/) override { return {{0.3, 0.2}, 0.8}; }
  std::string_view name() const override { return "fake"; }
  const dgap::PlanResult* last_plan() const override { return has_plan_ ? &plan_ : nullptr; }

  const Pose2& planned_pose() const { return planned_pose_; }

 private:
  std::array<dgap::Gap, 1> gaps_{};
  dgap::PlanResult plan_;
  bool has_plan_{false};
  double scan_time_{0.0};
  Pose2 scan_pose_, planned_pose_;
};

TEST(EpisodeRecorderTest, PlannerDebugUsesTheRobotPoseOfThePlannedScan) {
  const sim::Scenario scenario = ShortScenario("scenarios/empty/empty_00.yaml", 3.0);
  const sim::StaticMap map = sim::LoadWorld(scenario.world);
  TurningFakePlanner controller;
  int checked = 0;
  EpisodeRecorder recorder(
      map, scenario, sim::SimConfig{}, EpisodeConfig{}, 10.0,
      [&](const render::FrameRecord& frame, std::int64_t index) {
        if (index == 0) {
          EXPECT_FALSE(frame.has_planner_debug);
          EXPECT_EQ(frame.status, "start   collisions = 0");
          return;
        }
        ASSERT_TRUE(frame.has_planner_debug) << index;
        ASSERT_EQ(frame.planner.gaps.size(), 1u);
        const Pose2& X_WR = controller.planned_pose();
        EXPECT_LT((frame.planner.gaps[0].sides.left_W - X_WR.ToWorld({1.0, 0.0})).norm(), 1e-12)
            << index;
        EXPECT_EQ(frame.status, "go to goal   collisions = 0");
        ++checked;
      });
  RunEpisode(map, scenario, sim::SimConfig{}, EpisodeConfig{}, controller,
             recorder.Observer(controller));
  EXPECT_EQ(checked, 30);
}

TEST(EpisodeRecorderTest, OneFramePerPeriodIncludingTheInitialState) {
  const sim::Scenario scenario = ShortScenario("scenarios/empty/empty_00.yaml", 2.0);
  const sim::StaticMap map = sim::LoadWorld(scenario.world);
  std::vector<double> times;
  std::vector<std::int64_t> indices;
  EpisodeRecorder recorder(map, scenario, sim::SimConfig{}, EpisodeConfig{}, 10.0,
                           [&](const render::FrameRecord& frame, std::int64_t index) {
                             times.push_back(frame.time);
                             indices.push_back(index);
                           });
  PathFollower follower;
  const EpisodeResult result = RunEpisode(map, scenario, sim::SimConfig{}, EpisodeConfig{},
                                          follower, recorder.Observer(follower));
  ASSERT_DOUBLE_EQ(result.duration, 2.0);
  // floor(2.0 s × 10 Hz) + 1: t = 0, 0.1, …, 2.0.
  ASSERT_EQ(times.size(), 21u);
  EXPECT_EQ(recorder.frame_count(), 21);
  for (std::size_t i = 0; i < times.size(); ++i) {
    EXPECT_NEAR(times[i], 0.1 * static_cast<double>(i), 1e-9) << i;
    EXPECT_EQ(indices[i], static_cast<std::int64_t>(i));
  }
  EXPECT_EQ(recorder.episode().robot_track.points.size(), 21u);
  EXPECT_EQ(recorder.episode().pedestrian_tracks.size(), scenario.agents.size());
}

TEST(EpisodeRecorderTest, InitialFrameShowsTheStartAndLaserReturnsOnWallsOrPedestrians) {
  const sim::Scenario scenario = ShortScenario("scenarios/hospital/hospital_00.yaml", 0.1);
  const sim::StaticMap map = sim::LoadWorld(scenario.world);
  const sim::SimConfig sim_config;
  render::FrameRecord first;
  EpisodeRecorder recorder(map, scenario, sim_config, EpisodeConfig{}, 10.0,
                           [&](const render::FrameRecord& frame, std::int64_t index) {
                             if (index == 0) first = frame;
                           });
  // Box2D keeps positions in single precision.
  EXPECT_LT((first.robot.p_W - scenario.start).norm(), 1e-5);
  EXPECT_DOUBLE_EQ(first.robot.heading, scenario.start_yaw);
  EXPECT_DOUBLE_EQ(first.robot.radius, sim_config.robot.radius);
  ASSERT_EQ(first.laser.size(), static_cast<std::size_t>(sim_config.laser.beams));
  ASSERT_FALSE(first.global_path_W.empty());
  EXPECT_EQ(first.global_path_W.back(), scenario.goal);
  int hits = 0;
  for (const render::LaserReturn& ret : first.laser) {
    const double range = (ret.p_W - first.robot.p_W).norm();
    if (ret.hit == render::LaserHit::kNoHit) {
      EXPECT_NEAR(range, sim_config.laser.range_max, 1e-9);
      continue;
    }
    ++hits;
    double nearest = map.WallDistance(ret.p_W);
    for (const render::PedestrianState& ped : first.pedestrians) {
      nearest = std::min(nearest, std::abs((ret.p_W - ped.p_W).norm() - ped.radius));
    }
    EXPECT_LT(nearest, 1e-6) << "return at " << ret.p_W.transpose() << " hits nothing";
  }
  EXPECT_GT(hits, 0);
}

TEST(EpisodeRecorderTest, RecordsEveryCollisionWhereTheRobotWas) {
  // A pedestrian walks straight through a robot that stands still (pedestrians ignore the robot
  // by default), so the robot is touched at least once.
  sim::Scenario scenario = ShortScenario("scenarios/empty/empty_00.yaml", 12.0);
  scenario.agents = {sim::AgentSpec{
      {scenario.start + Eigen::Vector2d(0.0, -2.5), scenario.start + Eigen::Vector2d(0.0, 2.5)}}};
  const sim::StaticMap map = sim::LoadWorld(scenario.world);
  EpisodeRecorder recorder(map, scenario, sim::SimConfig{}, EpisodeConfig{}, 10.0,
                           [](const render::FrameRecord&, std::int64_t) {});
  StandStill controller;
  const EpisodeResult result = RunEpisode(map, scenario, sim::SimConfig{}, EpisodeConfig{},
                                          controller, recorder.Observer(controller));
  recorder.Finish(result);
  ASSERT_GT(result.collisions, 0);
  const auto& collisions = recorder.episode().collisions;
  ASSERT_EQ(collisions.size(), static_cast<std::size_t>(result.collisions));
  EXPECT_LT((collisions.front().p_W - scenario.start).norm(), 0.05);
  EXPECT_GT(collisions.front().time, 0.0);
  EXPECT_EQ(recorder.episode().outcome, "timeout");
}

TEST(EpisodeRecorderTest, MapRecordFramesTheWallsAndCopiesThemAndTheGrid) {
  const sim::StaticMap map = sim::LoadWorld(test::SourcePath("worlds/hospital.yaml"));
  const render::MapRecord record = MakeMapRecord(map);
  EXPECT_TRUE((record.min_W.array() >= map.min.array()).all());
  EXPECT_TRUE((record.max_W.array() <= map.max.array()).all());
  for (const sim::Segment& wall : map.walls) {
    for (const Eigen::Vector2d& p : {wall.a, wall.b}) {
      EXPECT_TRUE((p.array() >= record.min_W.array()).all() &&
                  (p.array() <= record.max_W.array()).all());
    }
  }
  ASSERT_EQ(record.walls.size(), map.walls.size());
  EXPECT_EQ(record.walls.back().b_W, map.walls.back().b);
  EXPECT_EQ(record.occupancy.width, map.grid.width);
  EXPECT_EQ(record.occupancy.cells, map.grid.cells);
}

TEST(EpisodeRecorderTest, PlannerDebugIsTransformedFromTheScanFrameToTheWorld) {
  std::vector<dgap::Gap> gaps(2);
  gaps[0].left.p_R = {1.0, 0.0};
  gaps[0].right.p_R = {0.0, -1.0};
  gaps[0].radial = true;
  gaps[1].left.p_R = {2.0, 1.0};
  gaps[1].right.p_R = {2.0, -1.0};
  std::vector<dgap::GapPlan> plans(2);
  plans[1].feasibility.reject = dgap::RejectReason::kClosesBeforeIntercept;
  // Stride 4: the present and three predicted instants per gap.
  std::vector<dgap::PredictedGap> predicted(8);
  for (int j = 0; j < 8; ++j) predicted[j].p_left = {1.0 + 0.1 * j, 0.0};
  std::vector<dgap::Candidate> candidates(2);
  candidates[0].poses_R = {{0.0, {0.0, 0.0}, 0.0}, {0.5, {1.0, 0.0}, 0.0}};
  candidates[1].reject = dgap::RejectReason::kCollision;
  dgap::PlanResult plan;
  plan.status = dgap::PlanStatus::kFollowingGap;
  plan.trajectory_O = {{0.0, {2.0, 3.0}, 0.0}, {0.5, {2.0, 3.5}, 0.0}};
  plan.debug.simplified_gaps = gaps;
  plan.debug.gaps = plans;
  plan.debug.predicted = predicted;
  plan.debug.predicted_stride = 4;
  plan.debug.candidates = candidates;
  const std::vector<Eigen::Vector2d> mpc = {{2.0, 3.0}, {2.1, 3.2}};

  // R is at (2, 3) facing +y: x_R → +y_W, y_R → −x_W.
  const Pose2 X_WR{{2.0, 3.0}, std::numbers::pi / 2.0};
  render::PlannerDebugRecord record;
  MakePlannerDebugRecord(plan, X_WR, mpc, &record);

  ASSERT_EQ(record.gaps.size(), 2u);
  EXPECT_TRUE(record.gaps[0].sides.left_W.isApprox(Eigen::Vector2d(2.0, 4.0)));
  EXPECT_TRUE(record.gaps[0].sides.right_W.isApprox(Eigen::Vector2d(3.0, 3.0)));
  EXPECT_EQ(record.gaps[0].label, "radial");
  EXPECT_EQ(record.gaps[1].label, "swept closes");  // rejected gaps say why
  EXPECT_EQ(record.gaps[0].feasibility, render::GapFeasibility::kFeasible);
  EXPECT_EQ(record.gaps[1].feasibility, render::GapFeasibility::kInfeasible);
  ASSERT_EQ(record.gaps[0].propagated.size(), 3u);
  // Last propagated instant of gap 0 is predicted[3]: left end (1.3, 0) in R.
  EXPECT_TRUE(record.gaps[0].propagated.back().left_W.isApprox(Eigen::Vector2d(2.0, 4.3)));
  ASSERT_EQ(record.candidates.size(), 2u);
  EXPECT_EQ(record.candidates[0].status, render::CandidateStatus::kKept);
  EXPECT_EQ(record.candidates[1].status, render::CandidateStatus::kRejected);
  ASSERT_EQ(record.candidates[0].path_W.size(), 2u);
  EXPECT_TRUE(record.candidates[0].path_W[1].isApprox(Eigen::Vector2d(2.0, 4.0)));
  ASSERT_EQ(record.selected_W.size(), 2u);
  EXPECT_EQ(record.selected_W[1], Eigen::Vector2d(2.0, 3.5));  // trajectory_O is already in W
  EXPECT_EQ(record.mpc_prediction_W, mpc);
}

}  // namespace
}  // namespace dgap::tools
