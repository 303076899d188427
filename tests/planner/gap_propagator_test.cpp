// SPDX-License-Identifier: MIT
#include "dgap/gap_propagator.hpp"

#include <gtest/gtest.h>

namespace dgap {
namespace {

Gap MakeGap(Eigen::Vector2d pl, Eigen::Vector2d vl, Eigen::Vector2d pr, Eigen::Vector2d vr) {
  Gap g;
  g.left.p_R = pl;
  g.left.v_R = vl;
  g.left.range = pl.norm();
  g.right.p_R = pr;
  g.right.v_R = vr;
  g.right.range = pr.norm();
  return g;
}

TEST(GapPropagatorTest, ClosingGapIsClosedWhenNarrowerThanTheRobot) {
  // Ends at (2, ±1) close at 1 m/s each and cross at t = 1; the chord 2(1 − t) drops below
  // 2·r_infl = 0.45 m at t = 0.775, so the last open instant on the 0.05 s grid is 0.75 s.
  PlannerConfig c;
  const Gap g = MakeGap({2, 1}, {0, -1}, {2, -1}, {0, 1});
  const GapLifespan life = PropagateGap(c, g);
  EXPECT_EQ(life.end, GapEnd::kClosed);
  EXPECT_NEAR(life.lifespan, 0.75, 1e-9);
}

TEST(GapPropagatorTest, OpeningGapThatWrapsBehindIsOverlapped) {
  // Both ends sweep backwards and pass each other behind the robot at t = 1.25.
  PlannerConfig c;
  const Gap g = MakeGap({1, 1}, {-1.6, -0.8}, {1, -1}, {-1.6, 0.8});
  const GapLifespan life = PropagateGap(c, g);
  EXPECT_EQ(life.end, GapEnd::kOverlapped);
  EXPECT_NEAR(life.lifespan, 1.2, 1e-9);  // the last check before they meet
}

TEST(GapPropagatorTest, StaticGapLivesTheWholeHorizon) {
  PlannerConfig c;
  std::vector<PredictedGap> track(static_cast<std::size_t>(HorizonSteps(c) + 1));
  const Gap g = MakeGap({2, 1}, {0, 0}, {2, -1}, {0.1, 0});
  const GapLifespan life = PropagateGap(c, g, track);
  EXPECT_EQ(life.end, GapEnd::kTimedOut);
  EXPECT_DOUBLE_EQ(life.lifespan, c.propagation.integrate_maxt);
  EXPECT_NEAR(track.back().time, 5.0, 1e-12);
  EXPECT_NEAR(track.back().p_right.x(), 2.5, 1e-12);
}

}  // namespace
}  // namespace dgap
