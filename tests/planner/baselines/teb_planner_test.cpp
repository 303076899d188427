// SPDX-License-Identifier: MIT
#include "dgap/baselines/teb_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "../../../planner/src/baselines/teb_band.hpp"
#include "support/baseline_scenes.hpp"
#include "support/violation_messages.hpp"
#include "support/config_checks.hpp"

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

TEST(TebPlannerTest, TheIterationBudgetIsDeterministicAndLeavesAUsableBand) {
  // The work of a call is bounded by iteration counts, not by a clock: with one inner and
  // one outer iteration the band is still followed (kMaxIter), and two planners given the
  // same inputs return the same band bit for bit.
  TebConfig config;
  config.enable_homotopy_class_planning = true;
  config.no_inner_iterations = 1;
  config.no_outer_iterations = 1;
  TebPlanner a(config), b(config);
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {10.0, 0.0}};
  const std::vector<Eigen::Vector2d> points{{2.0, 0.1}, {2.05, 0.15}, {4.0, -0.5}};
  const TebInputs in{.p = {0.0, 0.0}, .v = {0.0, 0.0}, .path = path, .obstacles = points};
  const TebResult& ra = a.Plan(in);
  const TebResult& rb = b.Plan(in);
  EXPECT_EQ(ra.status, SolveStatus::kMaxIter);
  EXPECT_TRUE(TebBandUsable(ra.status));
  EXPECT_GE(ra.classes, 1);
  EXPECT_LE(ra.iterations, ra.classes + config.max_number_classes);
  EXPECT_GE(ra.iterations, 1);  // one per band optimised, each inner budget used up
  ASSERT_EQ(ra.poses.size(), rb.poses.size());
  for (std::size_t i = 0; i < ra.poses.size(); ++i) EXPECT_EQ(ra.poses[i], rb.poses[i]) << i;
  EXPECT_EQ(ra.time_diffs, rb.time_diffs);
}

TEST(TebPlannerTest, OneInnerIterationStillLeavesAFiniteBand) {
  TebConfig config;
  config.no_inner_iterations = 1;
  TebPlanner planner(config);
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {10.0, 0.0}};
  const TebResult& r =
      planner.Plan(TebInputs{.p = {0.0, 0.0}, .v = {0.0, 0.0}, .path = path, .obstacles = {}});
  EXPECT_EQ(r.status, SolveStatus::kMaxIter);
  for (std::size_t i = 0; i < r.time_diffs.size(); ++i) {
    EXPECT_TRUE(r.poses[i + 1].allFinite());
    EXPECT_GE(r.time_diffs[i], 0.01) << i;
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
  config.max_number_classes = 0;
  config.selection_cost_hysteresis = -1.0;
  config.roadmap_graph_no_samples = 100;
  const std::vector<std::string> errors = dgap::test::Messages(Validate(config));
  ASSERT_EQ(errors.size(), 6u);
  EXPECT_NE(errors[3].find("max_number_classes"), std::string::npos);
  EXPECT_NE(errors[4].find("selection_cost_hysteresis"), std::string::npos);
  EXPECT_NE(errors[5].find("roadmap_graph_no_samples"), std::string::npos);
  EXPECT_NE(errors.front().find("dt_hysteresis"), std::string::npos);
  EXPECT_THROW(TebPlanner{config}, std::invalid_argument);
  EXPECT_TRUE(Validate(TebConfig{}).empty());
}

// The band the Ipopt implementation (hard per-axis speed limit) converged to on this case at
// 59be65e (6 outer × 100 inner iterations): it passes the point obstacle at exactly
// robot_radius + min_obstacle_dist + penalty_epsilon and takes 4.131 s.
TEST(TebPlannerTest, CeresBandConvergesToTheIpoptBandOnASimpleCase) {
  TebConfig config;
  config.acc_lim_x = 2.0;  // the defaults then
  config.enable_homotopy_class_planning = false;
  config.no_outer_iterations = 6;
  config.no_inner_iterations = 100;
  TebPlanner planner(config);
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {4.0, 0.0}};
  const std::vector<Eigen::Vector2d> obstacles{{2.0, -0.35}};
  const TebResult& r = planner.Plan(
      TebInputs{.p = {0.0, 0.0}, .v = {0.5, 0.0}, .path = path, .obstacles = obstacles});
  ASSERT_TRUE(TebBandUsable(r.status)) << ToString(r.status);
  // Speed is a soft penalty from max_vel_x − penalty_epsilon here, a hard bound before: the
  // band may be up to ~10 % slower.
  const double total = std::accumulate(r.time_diffs.begin(), r.time_diffs.end(), 0.0);
  EXPECT_GT(total, 4.131 - 0.05);
  EXPECT_LT(total, 4.131 * 1.12);
  EXPECT_NEAR(static_cast<double>(r.poses.size()), 17.0, 2.0);
  // Same shape: the Ipopt band's lateral offset at x, piecewise linear through its poses.
  const std::vector<Eigen::Vector2d> reference{{0.0, 0.0},       {1.0350, 0.1404}, {1.8072, 0.2445},
                                               {2.0646, 0.2717}, {2.3220, 0.2379}, {3.0942, 0.1367},
                                               {3.8674, 0.0352}, {4.0, 0.0}};
  auto lateral = [&](double x) {
    for (std::size_t i = 0; i + 1 < reference.size(); ++i) {
      if (x <= reference[i + 1].x()) {
        const double t = (x - reference[i].x()) / (reference[i + 1].x() - reference[i].x());
        return reference[i].y() + t * (reference[i + 1].y() - reference[i].y());
      }
    }
    return 0.0;
  };
  const double clearance = config.robot_radius + config.min_obstacle_dist + config.penalty_epsilon;
  double nearest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : r.poses) {
    EXPECT_NEAR(p.y(), lateral(p.x()), 0.05) << p.transpose();
    nearest = std::min(nearest, (p - obstacles[0]).norm());
  }
  EXPECT_NEAR(nearest, clearance, 0.03);
}

TEST(TebPlannerTest, ResizingKeepsTheIntervalsNearDtRefAsTheBandGrows) {
  TebConfig config;
  config.enable_homotopy_class_planning = false;
  TebPlanner planner(config);
  const std::vector<Eigen::Vector2d> short_path{{0.0, 0.0}, {2.6, 0.0}};
  const TebResult& first = planner.Plan(
      TebInputs{.p = {0.0, 0.0}, .v = {0.0, 0.0}, .path = short_path, .obstacles = {}});
  const std::size_t poses_before = first.poses.size();
  // The local goal moves 0.9 m on (below force_reinit_new_goal_dist): the band is warm
  // started and stretched, then resized by inserting poses.
  const std::vector<Eigen::Vector2d> longer{{0.0, 0.0}, {3.5, 0.0}};
  const TebResult& r =
      planner.Plan(TebInputs{.p = {0.0, 0.0}, .v = {0.0, 0.0}, .path = longer, .obstacles = {}});
  ASSERT_TRUE(TebBandUsable(r.status));
  EXPECT_FALSE(r.reinitialised);
  EXPECT_GT(r.poses.size(), poses_before);
  for (std::size_t i = 0; i < r.time_diffs.size(); ++i) {
    EXPECT_LE(r.time_diffs[i], config.dt_ref + config.dt_hysteresis + 1e-9) << i;
  }
  const std::size_t poses_grown = r.poses.size();
  // And shrinks again (merging intervals) when the goal comes back.
  const std::vector<Eigen::Vector2d> shorter{{0.0, 0.0}, {2.0, 0.0}};
  const TebResult& back =
      planner.Plan(TebInputs{.p = {0.0, 0.0}, .v = {0.0, 0.0}, .path = shorter, .obstacles = {}});
  EXPECT_LT(back.poses.size(), poses_grown);
  for (std::size_t i = 0; i + 1 < back.time_diffs.size(); ++i) {
    EXPECT_GE(back.time_diffs[i], config.dt_ref - config.dt_hysteresis - 1e-9) << i;
  }
}

/// Scan-ordered points on a circle (one obstacle cluster).
std::vector<Eigen::Vector2d> Disc(const Eigen::Vector2d& centre, double radius) {
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < 24; ++k) {
    const double a = 2.0 * M_PI * k / 24.0;
    points.push_back(centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return points;
}

/// Lateral offset of the band's pose nearest to x.
double SideAt(const TebResult& r, double x) {
  const auto it = std::min_element(
      r.poses.begin(), r.poses.end(),
      [&](const auto& a, const auto& b) { return std::abs(a.x() - x) < std::abs(b.x() - x); });
  return it->y();
}

TEST(TebPlannerTest, FindsTwoHomotopyClassesAroundASingleObstacle) {
  TebConfig config;
  config.enable_homotopy_class_planning = true;
  TebPlanner planner(config);
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {6.0, 0.0}};
  const std::vector<Eigen::Vector2d> points = Disc({3.0, 0.0}, 0.3);
  const TebResult& r =
      planner.Plan(TebInputs{.p = {0.0, 0.0}, .v = {0.0, 0.0}, .path = path, .obstacles = points});
  ASSERT_TRUE(TebBandUsable(r.status));
  EXPECT_EQ(r.classes, 2);  // left and right of it: nothing else to wind around
  EXPECT_GT(std::abs(SideAt(r, 3.0)), 0.5);

  config.enable_homotopy_class_planning = false;
  TebPlanner single(config);
  EXPECT_EQ(
      single.Plan(TebInputs{.p = {0.0, 0.0}, .v = {0.0, 0.0}, .path = path, .obstacles = points})
          .classes,
      1);
}

TEST(TebPlannerTest, SelectionHysteresisHoldsTheClassUnlessTheOtherIsCheaperByTheMargin) {
  TebConfig config;
  config.enable_homotopy_class_planning = true;
  config.selection_prefer_initial_plan = 1.0;
  config.selection_cost_hysteresis = 0.8;
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {6.0, 0.0}};
  auto plan = [&](TebPlanner& planner, double obstacle_y) {
    const std::vector<Eigen::Vector2d> points = Disc({3.0, obstacle_y}, 0.3);
    return planner.Plan(
        TebInputs{.p = {0.0, 0.0}, .v = {0.0, 0.0}, .path = path, .obstacles = points});
  };
  // The obstacle a little below the path: passing above is cheaper.
  TebPlanner planner(config);
  TebResult r = plan(planner, -0.2);
  ASSERT_TRUE(TebBandUsable(r.status));
  ASSERT_EQ(r.classes, 2);
  ASSERT_GT(SideAt(r, 3.0), 0.0);
  // A little above it: passing below is now cheaper, but not by 20 %: the class holds.
  r = plan(planner, 0.3);
  EXPECT_EQ(r.classes, 2);
  EXPECT_FALSE(r.switched);
  EXPECT_GT(SideAt(r, 3.0), 0.0);
  // Far above: below is cheaper by more than the margin, the planner changes class (the
  // band followed may itself be pushed across by the optimiser).
  r = plan(planner, 1.5);
  EXPECT_LT(SideAt(r, 3.0), 1.5 - 0.5);

  // Without hysteresis the small change already switches.
  config.selection_cost_hysteresis = 1.0;
  TebPlanner eager(config);
  ASSERT_GT(SideAt(plan(eager, -0.2), 3.0), 0.0);
  r = plan(eager, 0.3);
  EXPECT_TRUE(r.switched);
  EXPECT_LT(SideAt(r, 3.0), 0.0);
}

TEST(TebPlannerTest, GridAssociationEqualsTheScanOfEveryPoint) {
  // Points spread wide (so the grid's cells widen beyond the cutoff), some on exact cell
  // borders, a dense wall, duplicates and non-finite ones; poses inside, at the edge of and
  // beyond the points.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-30.0, 30.0);
  for (const double cutoff : {0.5, 2.0, 7.0}) {
    TebConfig config;
    config.obstacle_cutoff_dist = cutoff;
    std::vector<Eigen::Vector2d> points;
    for (int i = 0; i < 600; ++i) points.emplace_back(u(rng), 0.2 * u(rng));
    for (int i = 0; i < 20; ++i) points.emplace_back(2.0 * i, 0.0);
    // A wall scanned at 1 cm: a pose's nearest points crowd each other (obstacle_spacing).
    for (int i = 0; i < 300; ++i) points.emplace_back(-10.0 + 0.01 * i, 0.5);
    points.push_back(points[5]);
    points.emplace_back(std::nan(""), 1.0);
    points.emplace_back(std::numeric_limits<double>::infinity(), 0.0);
    TebBand a(config), b(config);
    for (int i = 0; i < config.max_samples; ++i) a.poses.emplace_back(-40.0 + 1.4 * i, 0.1 * i);
    b.poses = a.poses;
    TebPointGrid grid;
    grid.Build(points, cutoff);
    std::vector<Eigen::Vector2d> scratch;
    scratch.reserve(2048);
    std::vector<int> indices;
    indices.reserve(2048);
    std::vector<std::pair<double, int>> candidates;
    candidates.reserve(2048);
    a.Associate(points, config, &scratch);
    b.Associate(points, grid, config, &indices, &candidates);
    int associated = 0;
    for (int i = 0; i < config.max_samples; ++i) {
      ASSERT_EQ(a.obstacle_count[i], b.obstacle_count[i]) << cutoff << " " << i;
      associated += a.obstacle_count[i];
      for (int j = 0; j < a.obstacle_count[i]; ++j) {
        const std::size_t at = static_cast<std::size_t>(i * config.obstacles_per_pose + j);
        EXPECT_EQ(a.obstacles[at], b.obstacles[at]);
      }
    }
    EXPECT_GT(associated, 20);
  }
}

TEST(TebConfigTest, EveryVisitedKeyIsValidatedAndEachBadKeyIsOneViolation) {
  dgap::test::ExpectEveryFieldValidated(TebConfig{}, [](const TebConfig& c) { return Validate(c); });
}

}  // namespace
}  // namespace dgap::baselines
