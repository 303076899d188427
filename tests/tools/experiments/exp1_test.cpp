// SPDX-License-Identifier: MIT
#include "dgap/tools/exp1.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace dgap::tools {
namespace {

TEST(Exp1Test, NoTrialCollidesAndEveryTrialIsClassified) {
  Exp1Options o;
  o.trials = 2000;
  const Exp1Summary s = RunExp1(o);
  EXPECT_EQ(std::accumulate(s.counts.begin(), s.counts.end(), 0), o.trials);
  EXPECT_EQ(s.counts[static_cast<std::size_t>(Exp1Outcome::kCollision)], 0);
  EXPECT_GT(s.counts[static_cast<std::size_t>(Exp1Outcome::kSuccess)], o.trials * 8 / 10);
  EXPECT_GT(s.counts[static_cast<std::size_t>(Exp1Outcome::kTooNarrow)], 0);
  EXPECT_GT(s.counts[static_cast<std::size_t>(Exp1Outcome::kKinematicallyInfeasible)], 0);
}

TEST(Exp1Test, TrialsAreDeterministicAndExposeTheirGeometry) {
  Exp1Options o;
  const PlannerConfig c = Exp1PlannerConfig(o);
  for (std::uint64_t i = 0; i < 50; ++i) {
    const Exp1Trial a = RunExp1Trial(o, c, i);
    const Exp1Trial b = RunExp1Trial(o, c, i);
    EXPECT_EQ(a.outcome, b.outcome);
    EXPECT_EQ(a.gap.left.p_R, b.gap.left.p_R);
    // Sampling ranges of the spec.
    EXPECT_GE(a.gap.left.range, 0.25);
    EXPECT_LE(a.gap.left.range, 1.0);
    EXPECT_LE(a.gap.left.p_R.x(), 1e-12);  // left point in the left half-plane
    EXPECT_GE(a.gap.right.p_R.x(), -1e-12);
    if (a.outcome == Exp1Outcome::kSuccess) {
      EXPECT_FALSE(a.trajectory.empty());
      EXPECT_GE(a.min_clearance, o.robot_radius);
      EXPECT_GE(a.pass_time, 0.0);
    }
  }
}

TEST(Exp1Test, NoCollisionAtAnySweptSpeed) {
  // Spec §8: a parallel-navigation pass has no collision at any speed (10,000 trials each).
  for (const double speed : {0.25, 0.5, 0.75, 1.0}) {
    Exp1Options o;
    o.seed = 7;
    o.robot_speed = speed;
    const Exp1Summary s = RunExp1(o);
    EXPECT_EQ(std::accumulate(s.counts.begin(), s.counts.end(), 0), o.trials) << speed;
    EXPECT_EQ(s.counts[static_cast<std::size_t>(Exp1Outcome::kCollision)], 0) << speed << " m/s";
    EXPECT_GT(s.counts[static_cast<std::size_t>(Exp1Outcome::kSuccess)], o.trials / 4) << speed;
  }
}

TEST(Exp1Test, DiffDriveBodyNeverTouchesAGapPointAtAnySweptSpeed) {
  // The look-ahead point obeys the holonomic law at r + l; the body stays l behind it.
  for (const double speed : {0.2, 0.4, 0.8}) {
    Exp1Options o;
    o.robot = Exp1Robot::kDiffDrive;
    o.trials = 2000;
    o.seed = 3;
    o.robot_speed = speed;
    const Exp1Summary s = RunExp1(o);
    EXPECT_EQ(std::accumulate(s.counts.begin(), s.counts.end(), 0), o.trials) << speed;
    EXPECT_EQ(s.counts[static_cast<std::size_t>(Exp1Outcome::kCollision)], 0) << speed << " m/s";
    EXPECT_GT(s.counts[static_cast<std::size_t>(Exp1Outcome::kSuccess)], o.trials / 10) << speed;
  }
}

TEST(Exp1Test, DiffDriveAxleStaysTheLookAheadDistanceBehind) {
  Exp1Options o;
  o.robot = Exp1Robot::kDiffDrive;
  o.robot_speed = 0.4;
  const PlannerConfig c = Exp1PlannerConfig(o);
  EXPECT_DOUBLE_EQ(InflatedRadius(c), o.robot_radius + LookAheadDistance(o));
  int judged = 0;
  for (std::uint64_t i = 0; i < 200 && judged < 20; ++i) {
    const Exp1Trial t = RunExp1Trial(o, c, i);
    if (t.outcome != Exp1Outcome::kSuccess) continue;
    ++judged;
    ASSERT_FALSE(t.axle.empty());
    const Eigen::Vector2d h0(std::cos(t.start_yaw), std::sin(t.start_yaw));
    EXPECT_NEAR((t.axle.front() + LookAheadDistance(o) * h0).norm(), 0.0, 1e-12);
    EXPECT_GE(t.min_clearance, o.robot_radius);
  }
  EXPECT_EQ(judged, 20);
}

}  // namespace
}  // namespace dgap::tools
