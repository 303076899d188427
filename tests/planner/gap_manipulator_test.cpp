// SPDX-License-Identifier: MIT
#include "dgap/gap_manipulator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dgap/angles.hpp"

namespace dgap {
namespace {

Gap MakeGap(Eigen::Vector2d pl, Eigen::Vector2d pr) {
  Gap g;
  g.left.p_R = pl;
  g.left.range = pl.norm();
  g.right.p_R = pr;
  g.right.range = pr.norm();
  return g;
}

TEST(GapManipulatorTest, InflationRotatesEachSideInwardByAsinOfRadiusOverRange) {
  PlannerConfig c;
  const Gap g = MakeGap({2.0, 1.0}, {2.0, -1.0});
  const ManipulatedGap m = ManipulateGap(c, g, {5.0, 0.0});
  ASSERT_EQ(m.reject, RejectReason::kNone);
  const double a = std::asin(0.225 / std::sqrt(5.0));
  EXPECT_NEAR(std::atan2(m.p_left.y(), m.p_left.x()), std::atan2(1.0, 2.0) - a, 1e-12);
  EXPECT_NEAR(std::atan2(m.p_right.y(), m.p_right.x()), -std::atan2(1.0, 2.0) + a, 1e-12);
  // The inflated edge stays r_infl away from the original end.
  const Eigen::Vector2d dir = m.p_left.normalized();
  const Eigen::Vector2d off = g.left.p_R - g.left.p_R.dot(dir) * dir;
  EXPECT_NEAR(off.norm(), 0.225, 1e-12);
  // The goal is the chord midpoint pushed outward by r_infl.
  EXPECT_NEAR(m.p_goal.y(), 0.0, 1e-12);
  EXPECT_NEAR(m.p_goal.x(), m.p_left.x() + 0.225, 1e-12);
}

TEST(GapManipulatorTest, GapNarrowerThanTheRobotIsDiscarded) {
  PlannerConfig c;
  EXPECT_EQ(ManipulateGap(c, MakeGap({2.0, 0.2}, {2.0, -0.2}), {5, 0}).reject,
            RejectReason::kTooNarrow);
  EXPECT_EQ(ManipulateGap(c, MakeGap({0.1, 0.1}, {2.0, -1.0}), {5, 0}).reject,
            RejectReason::kTooNarrow);
}

TEST(GapManipulatorTest, WideGapGoalFollowsTheWaypointBearing) {
  PlannerConfig c;
  // Free all around but a small sector in front: the goal aims behind, at the waypoint.
  const Gap g = MakeGap({2.0, -0.3}, {2.0, 0.3});
  const ManipulatedGap m = ManipulateGap(c, g, {-3.0, 0.0});
  ASSERT_EQ(m.reject, RejectReason::kNone);
  EXPECT_NEAR(std::abs(std::atan2(m.p_goal.y(), m.p_goal.x())), kPi, 1e-9);
}

}  // namespace
}  // namespace dgap
