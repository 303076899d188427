// SPDX-License-Identifier: MIT
// The whole dynamic gap closed loop without a simulator: plain scans and ego states in, a
// velocity command, status and typed statistics out.

#include "dgap/navigator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "support/config_checks.hpp"
#include "support/scan_fixtures.hpp"
#include "support/violation_messages.hpp"

namespace dgap {
namespace {

NavigatorInput Input(double time, const ScanView& scan, const std::vector<Eigen::Vector2d>& path) {
  NavigatorInput in;
  in.time = time;
  in.scan = scan;
  in.global_path_W = path;
  in.goal_W = path.back();
  return in;
}

TEST(NavigatorTest, TheMpcBarriersFollowThePlannersInflation) {
  NavigatorConfig config;
  EXPECT_EQ(Navigator(config).mpc_barrier_radius(), 0.225 * 1.2);  // the tuned 0.27 m
  config.planner.robot.inf_ratio = 1.5;
  config.mpc.inflation_margin = 1.1;
  EXPECT_DOUBLE_EQ(Navigator(config).mpc_barrier_radius(), 0.225 * 1.5 * 1.1);
}

TEST(NavigatorTest, DrivesTowardAGoalInFreeSpaceAndCountsWhatItDid) {
  NavigatorConfig config;
  const test::SyntheticScan synthetic(360, 5.0);
  const std::vector<double> ranges = synthetic.Cast();
  const std::vector<Eigen::Vector2d> path = {{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}};
  Navigator navigator(config);
  EXPECT_EQ(navigator.last_plan(), nullptr);
  const NavigatorInput in = Input(0.0, synthetic.View(ranges), path);
  navigator.OnScan(in);
  const NavigatorPlan plan = navigator.Plan(in);
  ASSERT_NE(navigator.last_plan(), nullptr);
  // The goal 2 m ahead in an empty scan: approached, whichever way the planner got there.
  EXPECT_TRUE(plan.status == PlanStatus::kGoToGoal || plan.goal_approach) << ToString(plan.status);
  const Eigen::Vector2d v = navigator.Control(in);
  EXPECT_GT(v.x(), 0.0);
  EXPECT_LE(v.cwiseAbs().maxCoeff(), config.projection.v_max + 1e-12);
  EXPECT_NE(navigator.last_source(), CommandSource::kRepulsion);
  const NavigatorStats& stats = navigator.stats();
  EXPECT_EQ(stats.perception_times.size(), 1u);
  EXPECT_EQ(stats.plan_status[static_cast<std::size_t>(plan.status)], 1);
  int solves = 0;
  for (int n : stats.mpc_status) solves += n;
  EXPECT_EQ(solves, 1);
  EXPECT_FALSE(navigator.mpc_prediction_W().empty());
}

// A doorway 1.6 m wide 3 m ahead: the pursuit ends just past it; the goal lies 8 m beyond. Without
// the extension the MPC's reference stops at the trajectory's end, so its predicted speed at the
// horizon's end is zero; with it the reference runs on.
TEST(NavigatorTest, TrajectoryExtensionKeepsTheReferenceMovingPastTheTrajectorysEnd) {
  test::SyntheticScan synthetic(360, 5.0);
  synthetic.Segment({3.0, -4.0}, {3.0, -0.8}).Segment({3.0, 0.8}, {3.0, 4.0});
  const std::vector<double> ranges = synthetic.Cast();
  const std::vector<Eigen::Vector2d> path = {{0.0, 0.0}, {11.0, 0.0}};
  auto horizon_end_speed = [&](double extension) {
    NavigatorConfig config;
    config.trajectory_extension = extension;
    Navigator navigator(config);
    const NavigatorInput in = Input(0.0, synthetic.View(ranges), path);
    navigator.OnScan(in);
    const NavigatorPlan plan = navigator.Plan(in);
    EXPECT_TRUE(plan.status == PlanStatus::kFollowingGap) << ToString(plan.status);
    navigator.Control(in);
    const auto& p = navigator.mpc_prediction_W();
    EXPECT_GE(p.size(), 3u);
    return (p[p.size() - 1] - p[p.size() - 2]).norm() / config.mpc.dt;
  };
  EXPECT_LT(horizon_end_speed(0.0), 0.05);
  EXPECT_GT(horizon_end_speed(5.0), 0.5);
}

TEST(NavigatorTest, NegativeTrajectoryExtensionIsRejectedByName) {
  NavigatorConfig config;
  config.trajectory_extension = -1.0;
  const Violations errors = Validate(config);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].key, "controller.trajectory_extension") << ToString(errors[0]);
}

// A pocket closed ahead and on both sides, open behind; the goal lies beyond its far wall.
// The robot does not move (nothing integrates its commands), so after recovery_stuck_time the
// recovery backs out: once, toward the open side.
TEST(NavigatorTest, BacksOutOfAPocketAfterStayingStuck) {
  test::SyntheticScan synthetic(360, 5.0);
  synthetic.Segment({0.6, -0.6}, {0.6, 0.6})
      .Segment({-0.5, 0.6}, {0.6, 0.6})
      .Segment({-0.5, -0.6}, {0.6, -0.6});
  const std::vector<double> ranges = synthetic.Cast();
  const std::vector<Eigen::Vector2d> path = {{0.0, 0.0}, {5.0, 0.0}};
  NavigatorConfig config;
  Navigator navigator(config);
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  double t = 0.0;
  auto step_until = [&](double end) {
    for (; t < end - 1e-9; t += 0.2) {
      const NavigatorInput in = Input(t, synthetic.View(ranges), path);
      navigator.OnScan(in);
      navigator.Plan(in);
      v = navigator.Control(in);
    }
  };
  step_until(config.recovery_stuck_time - 0.2);
  EXPECT_EQ(navigator.stats().recoveries, 0);
  step_until(config.recovery_stuck_time + 1.0);
  EXPECT_EQ(navigator.stats().recoveries, 1);
  EXPECT_LT(v.x(), -0.1);                    // out through the open side
  EXPECT_LT(std::abs(v.y()), 0.5 * -v.x());  // not into a side wall
  // The back-out runs for recovery_backout_time; the next one waits a whole stuck_time.
  step_until(2.0 * config.recovery_stuck_time);
  EXPECT_EQ(navigator.stats().recoveries, 1);
}

TEST(NavigatorTest, NoRecoveryWhenDisabled) {
  test::SyntheticScan synthetic(360, 5.0);
  synthetic.Segment({0.6, -0.6}, {0.6, 0.6});
  const std::vector<double> ranges = synthetic.Cast();
  const std::vector<Eigen::Vector2d> path = {{0.0, 0.0}, {5.0, 0.0}};
  NavigatorConfig config;
  config.recovery_stuck_time = 0.0;
  Navigator navigator(config);
  for (double t = 0.0; t < 30.0; t += 0.2) {
    const NavigatorInput in = Input(t, synthetic.View(ranges), path);
    navigator.OnScan(in);
    navigator.Plan(in);
    navigator.Control(in);
  }
  EXPECT_EQ(navigator.stats().recoveries, 0);
}

/// The navigator of a TurtleBot2-like unicycle (what the harness builds for --robot turtlebot2).
NavigatorConfig UnicycleConfig() {
  NavigatorConfig config;
  config.planner.robot.robot_radius = 0.15;
  config.planner.robot.inf_ratio = 1.25;
  config.planner.robot.max_vel_x = 0.4;
  config.planner.robot.max_vel_theta = 0.8;
  config.mpc.v_max = 0.4;
  config.projection.v_max = 0.4;
  return config;
}

TEST(NavigatorTest, AUnicycleIsCommandedAlongItsHeadingWithinItsLimits) {
  const test::SyntheticScan synthetic(360, 5.0);
  const std::vector<double> ranges = synthetic.Cast();
  // The goal to the left: the look-ahead point is sent left, so the robot turns left.
  const std::vector<Eigen::Vector2d> path = {{0.0, 0.0}, {0.0, 1.0}, {0.0, 2.0}};
  const NavigatorConfig config = UnicycleConfig();
  Navigator navigator(config);
  EXPECT_TRUE(navigator.unicycle());
  EXPECT_DOUBLE_EQ(navigator.look_ahead_distance(), 0.15 * 1.25);
  // The barriers keep the body's disc about the look-ahead point, r + l, clear.
  EXPECT_DOUBLE_EQ(navigator.mpc_barrier_radius(), config.mpc.inflation_margin * (0.15 + 0.1875));
  NavigatorInput in = Input(0.0, synthetic.View(ranges), path);
  in.yaw = 0.0;
  navigator.OnScan(in);
  navigator.Plan(in);
  const Eigen::Vector2d v = navigator.Control(in);
  EXPECT_NEAR(v.y(), 0.0, 1e-12);  // along the heading (+x)
  EXPECT_GE(v.x(), 0.0);
  EXPECT_LE(v.x(), 0.4);
  EXPECT_GT(navigator.yaw_rate_command(), 0.0);
  EXPECT_LE(navigator.yaw_rate_command(), 0.8);
}

TEST(NavigatorTest, AUnicycleFacingAwayTurnsInPlace) {
  const test::SyntheticScan synthetic(360, 5.0);
  const std::vector<double> ranges = synthetic.Cast();
  const std::vector<Eigen::Vector2d> path = {{0.0, 0.0}, {2.0, 0.0}};
  Navigator navigator(UnicycleConfig());
  NavigatorInput in = Input(0.0, synthetic.View(ranges), path);
  in.yaw = 3.0;  // nearly facing away from the goal (+x in W)
  navigator.OnScan(in);
  navigator.Plan(in);
  const Eigen::Vector2d v = navigator.Control(in);
  EXPECT_EQ(v, Eigen::Vector2d::Zero());
  EXPECT_NE(navigator.yaw_rate_command(), 0.0);
  EXPECT_EQ(navigator.stats().turn_in_place_commands, 1);
}

TEST(NavigatorTest, AHolonomicRobotHasNoYawRateCommand) {
  const test::SyntheticScan synthetic(360, 5.0);
  const std::vector<double> ranges = synthetic.Cast();
  const std::vector<Eigen::Vector2d> path = {{0.0, 0.0}, {0.0, 2.0}};
  Navigator navigator(NavigatorConfig{});
  const NavigatorInput in = Input(0.0, synthetic.View(ranges), path);
  navigator.OnScan(in);
  navigator.Plan(in);
  navigator.Control(in);
  EXPECT_FALSE(navigator.unicycle());
  EXPECT_EQ(navigator.look_ahead_distance(), 0.0);
  EXPECT_EQ(navigator.yaw_rate_command(), 0.0);
}

TEST(NavigatorTest, RepelsWhenItHasNoTrajectory) {
  NavigatorConfig config;
  const test::SyntheticScan synthetic(360, 5.0);
  const std::vector<double> ranges = synthetic.Cast();
  const std::vector<Eigen::Vector2d> path = {{0.0, 0.0}, {2.0, 0.0}};
  Navigator navigator(config);
  // Control before any plan: no trajectory, so the repulsion fallback (nothing to repel from).
  const Eigen::Vector2d v = navigator.Control(Input(0.0, synthetic.View(ranges), path));
  EXPECT_EQ(navigator.last_source(), CommandSource::kRepulsion);
  EXPECT_EQ(navigator.stats().repulsion_commands, 1);
  EXPECT_EQ(v, Eigen::Vector2d::Zero());
}

TEST(NavigatorTest, ValidateNamesEveryViolationWithItsKeyPath) {
  NavigatorConfig config;
  config.projection.r_zero = -1.0;
  config.mpc_every = 0;
  config.planner.robot.robot_radius = -1.0;
  const std::vector<std::string> errors = dgap::test::Messages(Validate(config));
  auto has = [&](const std::string& text) {
    for (const auto& e : errors) {
      if (e.find(text) != std::string::npos) return true;
    }
    return false;
  };
  EXPECT_TRUE(has("projection.r_zero: must be > r_unity (got -1)"));
  EXPECT_TRUE(has("controller.mpc_every: must be >= 1 (got 0)"));
  EXPECT_TRUE(has("dgap.robot.robot_radius: must be > 0 (got -1)"));
  EXPECT_THROW(Navigator{config}, std::invalid_argument);
}

TEST(NavigatorConfigTest, EveryVisitedKeyIsValidatedAndEachBadKeyIsOneViolation) {
  dgap::test::ExpectEveryFieldValidated(
      NavigatorConfig{}, [](const NavigatorConfig& c) { return Validate(c); }, "controller.");
}

}  // namespace
}  // namespace dgap
