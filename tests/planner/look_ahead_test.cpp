// SPDX-License-Identifier: MIT
#include "dgap/look_ahead.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace dgap {
namespace {

constexpr double kPi = std::numbers::pi;

UnicycleLimits Far() { return UnicycleLimits{10.0, -10.0, 100.0}; }

TEST(LookAheadTest, FeedbackLinearisationMovesThePointAtTheCommandedVelocity) {
  // ṗ_L = v·h + l·ω·n must equal u for any heading and any u inside the limits.
  const double l = 0.1875;
  for (const double yaw : {0.0, 0.7, -2.5, kPi}) {
    for (const Eigen::Vector2d& u :
         {Eigen::Vector2d(0.3, 0.1), Eigen::Vector2d(-0.2, 0.25), Eigen::Vector2d(0.0, -0.4)}) {
      const UnicycleCommand c = FeedbackLinearise(u, yaw, l, Far());
      const LookAheadPoint p = LookAheadOf(Eigen::Vector2d(1.0, 2.0), yaw, c.v, c.w, l);
      EXPECT_NEAR((p.v - u).norm(), 0.0, 1e-12) << yaw;
      EXPECT_NEAR((p.p - Eigen::Vector2d(1.0, 2.0)).norm(), l, 1e-12);
    }
  }
}

TEST(LookAheadTest, CommandsStayWithinTheLimits) {
  const UnicycleLimits limits{0.4, -0.1, 0.8};
  for (double a = -kPi; a < kPi; a += 0.1) {
    const Eigen::Vector2d u = 2.0 * Eigen::Vector2d(std::cos(a), std::sin(a));
    const UnicycleCommand c = FeedbackLinearise(u, 0.3, 0.2, limits);
    EXPECT_LE(c.v, 0.4);
    EXPECT_GE(c.v, -0.1);
    EXPECT_LE(std::abs(c.w), 0.8);
  }
}

TEST(LookAheadTest, AForwardOnlyRobotTurnsInPlaceTowardAVelocityBehindIt) {
  const UnicycleLimits forward_only{0.4, 0.0, 0.8};
  // Facing +x; u behind and slightly to the left: turn left, do not move.
  UnicycleCommand c = FeedbackLinearise(Eigen::Vector2d(-0.3, 0.01), 0.0, 0.2, forward_only);
  EXPECT_EQ(c.v, 0.0);
  EXPECT_EQ(c.w, 0.8);
  c = FeedbackLinearise(Eigen::Vector2d(-0.3, -0.01), 0.0, 0.2, forward_only);
  EXPECT_EQ(c.w, -0.8);
  // Straight behind (the linearisation's ω would be 0): still turns.
  c = FeedbackLinearise(Eigen::Vector2d(-0.3, 0.0), 0.0, 0.2, forward_only);
  EXPECT_NE(c.w, 0.0);
  // A robot that may reverse backs up instead.
  c = FeedbackLinearise(Eigen::Vector2d(-0.3, 0.0), 0.0, 0.2, UnicycleLimits{0.4, -0.2, 0.8});
  EXPECT_EQ(c.v, -0.2);
  EXPECT_EQ(c.w, 0.0);
}

TEST(LookAheadTest, TurnTimeIsTheShortestTurnOverTheRate) {
  EXPECT_DOUBLE_EQ(TurnTime(0.0, kPi / 2, 0.8), kPi / 2 / 0.8);
  EXPECT_NEAR(TurnTime(3.0, -3.0, 1.0), 2 * kPi - 6.0, 1e-12);  // across ±π
  EXPECT_EQ(TurnTime(0.0, 2.0, 0.0), 0.0);                      // holonomic: no turning
}

}  // namespace
}  // namespace dgap
