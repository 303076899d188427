// SPDX-License-Identifier: MIT
#include "dgap/baselines/teb_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "support/baseline_scenes.hpp"

namespace dgap::baselines {
namespace {

constexpr double kPlanPeriod = 0.2;     // [s], the episode runner's 5 Hz
constexpr double kControlPeriod = 0.1;  // [s], 10 Hz

struct LoopOutcome {
  bool reached{false};
  double min_clearance{std::numeric_limits<double>::infinity()};
  int plans{0};
  int unusable{0};
  double max_speed_axis{0.0};
};

// Closed loop with a robot that follows each command exactly: plan at 5 Hz, command at 10 Hz.
LoopOutcome RunLoop(TebPlanner& planner, const std::vector<Eigen::Vector2d>& path,
                    const std::vector<Eigen::Vector2d>& points, Eigen::Vector2d p, double t_max) {
  LoopOutcome out;
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  const TebResult* result = nullptr;
  double t_plan = 0.0;
  int step = 0;
  for (double t = 0.0; t < t_max; t = ++step * kControlPeriod) {
    if (step % 2 == 0) {
      result = &planner.Plan(TebInputs{.p = p, .v = v, .path = path, .obstacles = points});
      t_plan = t;
      ++out.plans;
      if (!TebBandUsable(result->status)) ++out.unusable;
    }
    v = result->VelocityAt(t - t_plan, planner.config().max_vel_x);
    EXPECT_TRUE(v.allFinite());
    out.max_speed_axis = std::max(out.max_speed_axis, v.cwiseAbs().maxCoeff());
    p += kControlPeriod * v;
    if (!points.empty()) {
      out.min_clearance = std::min(out.min_clearance, test::NearestDistance(p, points));
    }
    if ((p - path.back()).norm() < 0.2) {
      out.reached = true;
      break;
    }
  }
  return out;
}

TEST(TebPlannerTest, ReachesTheGoalInAnEmptyWorld) {
  TebPlanner planner(TebConfig{});
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {6.0, 3.0}, {10.0, 3.0}};
  const LoopOutcome out = RunLoop(planner, path, {}, {0.0, 0.0}, 40.0);
  EXPECT_TRUE(out.reached);
  EXPECT_EQ(out.unusable, 0);
  EXPECT_LE(out.max_speed_axis, planner.config().max_vel_x + 1e-9);
}

TEST(TebPlannerTest, PassesABlockInACorridorKeepingTheMinimumDistance) {
  const TebConfig config;
  TebPlanner planner(config);
  const test::CorridorScene scene;
  const LoopOutcome out = RunLoop(planner, scene.path, scene.points, scene.start, 60.0);
  EXPECT_TRUE(out.reached);
  EXPECT_EQ(out.unusable, 0);
  // Obstacle distance is a soft penalty starting at min_obstacle_dist + penalty_epsilon, so
  // the band may dip a little below min_obstacle_dist; it must stay well clear of contact.
  EXPECT_GT(out.min_clearance, config.robot_radius + config.min_obstacle_dist - 0.1);
}

TEST(TebPlannerTest, BandKeepsTheSpeedLimitAndResizesTowardDtRef) {
  const TebConfig config;
  TebPlanner planner(config);
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {20.0, 0.0}};
  const TebResult& r =
      planner.Plan(TebInputs{.p = {0.0, 0.0}, .v = {1.0, 0.0}, .path = path, .obstacles = {}});
  ASSERT_TRUE(TebBandUsable(r.status)) << ToString(r.status);
  ASSERT_EQ(r.poses.size(), r.time_diffs.size() + 1);
  EXPECT_EQ(r.poses.front(), Eigen::Vector2d(0.0, 0.0));
  EXPECT_NEAR(r.poses.back().x(), config.max_global_plan_lookahead_dist, 1e-9);
  for (std::size_t i = 0; i < r.time_diffs.size(); ++i) {
    const Eigen::Vector2d d = r.poses[i + 1] - r.poses[i];
    EXPECT_LE(d.cwiseAbs().maxCoeff(), config.max_vel_x * r.time_diffs[i] + 1e-6) << i;
    EXPECT_LE(r.time_diffs[i], config.dt_ref + config.dt_hysteresis + 1e-9) << i;
  }
  // Time-optimal along a straight line: about lookahead / max speed.
  const double total = std::accumulate(r.time_diffs.begin(), r.time_diffs.end(), 0.0);
  EXPECT_NEAR(total, config.max_global_plan_lookahead_dist / config.max_vel_x, 0.3);
}

TEST(TebPlannerTest, CpuBudgetExhaustedIsAStatusAndBrakes) {
  TebConfig config;
  config.max_cpu_time = 1e-9;
  TebPlanner planner(config);
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {10.0, 0.0}};
  const TebResult& r =
      planner.Plan(TebInputs{.p = {0.0, 0.0}, .v = {0.8, 0.0}, .path = path, .obstacles = {}});
  EXPECT_EQ(r.status, SolveStatus::kCpuTime);
  EXPECT_FALSE(TebBandUsable(r.status));
  const Eigen::Vector2d v = r.VelocityAt(0.0, config.max_vel_x);
  EXPECT_LT(v.norm(), 0.8);  // braking along the current velocity
  EXPECT_GE(v.x(), 0.0);
}

TEST(TebPlannerTest, OneInnerIterationStillLeavesAFeasibleBand) {
  TebConfig config;
  config.no_inner_iterations = 1;
  TebPlanner planner(config);
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {10.0, 0.0}};
  const TebResult& r =
      planner.Plan(TebInputs{.p = {0.0, 0.0}, .v = {0.0, 0.0}, .path = path, .obstacles = {}});
  EXPECT_EQ(r.status, SolveStatus::kMaxIter);
  for (std::size_t i = 0; i < r.time_diffs.size(); ++i) {
    const Eigen::Vector2d d = r.poses[i + 1] - r.poses[i];
    EXPECT_LE(d.cwiseAbs().maxCoeff(), config.max_vel_x * r.time_diffs[i] + 1e-6) << i;
  }
}

TEST(TebPlannerTest, NonFiniteInputIsRejectedWithoutSolving) {
  TebPlanner planner(TebConfig{});
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {10.0, 0.0}};
  const TebResult& r = planner.Plan(
      TebInputs{.p = {0.0, 0.0}, .v = {std::nan(""), 0.0}, .path = path, .obstacles = {}});
  EXPECT_EQ(r.status, SolveStatus::kInvalidInput);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.VelocityAt(0.0, 1.0), Eigen::Vector2d::Zero());
}

TEST(TebPlannerTest, ValidateNamesEveryViolation) {
  TebConfig config;
  config.dt_hysteresis = 0.5;  // not below dt_ref
  config.min_samples = 2;
  config.no_outer_iterations = 0;
  const std::vector<std::string> errors = Validate(config);
  EXPECT_EQ(errors.size(), 3u);
  EXPECT_NE(errors.front().find("teb.dt_hysteresis"), std::string::npos);
  EXPECT_THROW(TebPlanner{config}, std::invalid_argument);
  EXPECT_TRUE(Validate(TebConfig{}).empty());
}

}  // namespace
}  // namespace dgap::baselines
