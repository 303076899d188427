// SPDX-License-Identifier: MIT
#include "dgap/gap_feasibility.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace dgap {
namespace {

// Pursuit simulated step by step: keep the line of sight's direction fixed by matching the
// target's velocity across it, and close at the remaining speed along it.
double SimulatedInterceptTime(Eigen::Vector2d target, const Eigen::Vector2d& v, double speed) {
  Eigen::Vector2d robot = Eigen::Vector2d::Zero();
  const double h = 1e-4;
  for (double t = 0.0; t < 100.0; t += h) {
    const Eigen::Vector2d los = target - robot;
    if (los.norm() < 1e-3) return t;
    const Eigen::Vector2d e = los.normalized();
    const Eigen::Vector2d across = v - v.dot(e) * e;
    const double along = std::sqrt(std::max(0.0, speed * speed - across.squaredNorm()));
    robot += (across + along * e) * h;
    target += v * h;
  }
  return -1.0;
}

TEST(ParallelNavigationTest, InterceptMeetsTheTargetAndMatchesSimulatedPursuit) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int feasible = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Vector2d p(2.0 * u(rng), 2.0 * u(rng));
    const Eigen::Vector2d v(0.7 * u(rng), 0.7 * u(rng));
    const Intercept ic = ParallelNavigation(p, v, 1.0);
    if (!ic.feasible) continue;
    ++feasible;
    const Eigen::Vector2d robot =
        ic.time * Eigen::Vector2d(std::cos(ic.heading), std::sin(ic.heading));
    EXPECT_LT((robot - (p + v * ic.time)).norm(), 1e-9);
    EXPECT_NEAR(SimulatedInterceptTime(p, v, 1.0), ic.time, 2e-3 + 1e-3 * ic.time);
  }
  EXPECT_GT(feasible, 30);
}

TEST(ParallelNavigationTest, StaticTargetIsReachedStraight) {
  const Intercept ic = ParallelNavigation({3.0, 4.0}, {0.0, 0.0}, 2.0);
  ASSERT_TRUE(ic.feasible);
  EXPECT_DOUBLE_EQ(ic.time, 2.5);
  EXPECT_DOUBLE_EQ(ic.heading, std::atan2(4.0, 3.0));
}

TEST(ParallelNavigationTest, FasterTargetRunningAwayIsInfeasible) {
  EXPECT_FALSE(ParallelNavigation({1.0, 0.0}, {1.5, 0.0}, 1.0).feasible);
  EXPECT_FALSE(ParallelNavigation({1.0, 0.0}, {0.0, 2.0}, 1.0).feasible);
  EXPECT_TRUE(ParallelNavigation({1.0, 0.0}, {-1.5, 0.0}, 1.0).feasible);
}

TEST(SpeedLimitTest, BoxAllowsMoreAlongItsDiagonalsThanTheNorm) {
  const SpeedLimit norm{SpeedLimitShape::kNorm, 1.0, 0.0};
  const SpeedLimit box{SpeedLimitShape::kBox, 1.0, 0.0};
  EXPECT_DOUBLE_EQ(norm.Along(0.7), 1.0);
  EXPECT_NEAR(box.Along(0.0), 1.0, 1e-12);
  EXPECT_NEAR(box.Along(std::atan2(1.0, 1.0)), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(box.Along(std::atan2(-1.0, 2.0)), std::hypot(1.0, 0.5), 1e-12);
  // The box's axes turned by 45°: its diagonal is the planning frame's x axis.
  const SpeedLimit turned{SpeedLimitShape::kBox, 1.0, -std::atan2(1.0, 1.0)};
  EXPECT_NEAR(turned.Along(0.0), std::sqrt(2.0), 1e-12);
}

TEST(GapFeasibilityTest, BoxLimitedPursuitRunsAtTheSpeedItsHeadingAllows) {
  PlannerConfig c;
  ManipulatedGap m;
  m.p_goal = {3.0, 3.0};  // static, on the box's diagonal
  m.p_left_end = {2.0, 4.0};
  m.p_right_end = {4.0, 2.0};
  const GapLifespan open{5.0, GapEnd::kTimedOut};
  const GapFeasibility norm = CheckFeasibility(c, m, open, nullptr);
  EXPECT_DOUBLE_EQ(norm.intercept.speed, 1.0);
  const GapFeasibility box =
      CheckFeasibility(c, m, open, nullptr, SpeedLimit{SpeedLimitShape::kBox, 1.0, 0.0});
  ASSERT_EQ(box.reject, RejectReason::kNone);
  EXPECT_NEAR(box.intercept.speed, std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(box.intercept.time, 3.0, 1e-9);  // 3√2 m at √2 m/s
  // A moving goal: the pursuit at the faster speed still meets it, and its velocity stays
  // inside the box.
  m.v_goal = m.v_left = m.v_right = {0.0, 0.5};
  const GapFeasibility moving =
      CheckFeasibility(c, m, open, nullptr, SpeedLimit{SpeedLimitShape::kBox, 1.0, 0.0});
  ASSERT_EQ(moving.reject, RejectReason::kNone);
  const Eigen::Vector2d u =
      moving.intercept.speed *
      Eigen::Vector2d(std::cos(moving.intercept.heading), std::sin(moving.intercept.heading));
  EXPECT_LE(u.cwiseAbs().maxCoeff(), 1.0 + 1e-9);
  EXPECT_GT(moving.intercept.speed, 1.0);
  const Eigen::Vector2d meet = m.p_goal + m.v_goal * moving.intercept.time;
  EXPECT_NEAR((u * moving.intercept.time - meet).norm(), 0.0, 1e-9);
}

TEST(GapFeasibilityTest, GapClosingBeforeTheInterceptIsRejected) {
  PlannerConfig c;
  ManipulatedGap m;
  m.p_goal = {3.0, 0.0};
  m.p_left_end = {3.0, 1.0};
  m.p_right_end = {3.0, -1.0};
  const GapLifespan closing{1.0, GapEnd::kClosed};
  EXPECT_EQ(CheckFeasibility(c, m, closing, nullptr).reject, RejectReason::kClosesBeforeIntercept);
  const GapLifespan open{5.0, GapEnd::kTimedOut};
  const GapFeasibility f = CheckFeasibility(c, m, open, nullptr);
  EXPECT_EQ(f.reject, RejectReason::kNone);
  EXPECT_NEAR(f.terminal_goal.x(), 3.0, 1e-12);
}

TEST(GapFeasibilityTest, GapEndMovingAcrossThePursuitLineIsRejected) {
  // The right end at (1, −1) walks up at 1 m/s and reaches (1, 0) at t = 1 s, exactly when
  // the robot (1 m/s along x toward a static goal) gets there.
  PlannerConfig c;
  ManipulatedGap m;
  m.p_goal = {3.0, 0.0};
  m.p_left_end = {3.0, 1.0};
  m.p_right_end = {1.0, -1.0};
  m.v_right = {0.0, 1.0};
  const GapLifespan open{5.0, GapEnd::kTimedOut};
  EXPECT_EQ(CheckFeasibility(c, m, open, nullptr).reject, RejectReason::kEndsInTheWay);
  m.v_right = {0.0, -1.0};  // walking away instead
  EXPECT_EQ(CheckFeasibility(c, m, open, nullptr).reject, RejectReason::kNone);
}

TEST(GapFeasibilityTest, GapEndIsCheckedUpToTheInterceptEvenWhenTheGapOverlapsEarlier) {
  // An overlapped gap's lifespan (0.5 s here) ends before the robot meets the end at t = 1 s;
  // the end is still in the way (Experiment 1 at 0.5 m/s collided on exactly these).
  PlannerConfig c;
  ManipulatedGap m;
  m.p_goal = {3.0, 0.0};
  m.p_left_end = {3.0, 1.0};
  m.p_right_end = {1.0, -1.0};
  m.v_right = {0.0, 1.0};
  const GapLifespan overlapped{0.5, GapEnd::kOverlapped};
  EXPECT_EQ(CheckFeasibility(c, m, overlapped, nullptr).reject, RejectReason::kEndsInTheWay);
}

}  // namespace
}  // namespace dgap
