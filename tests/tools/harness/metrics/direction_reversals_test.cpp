// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "support/metric_test_support.hpp"

namespace dgap::tools {
namespace {

using test::RunMetric;
using test::Trajectory;

int Reversals(const Trajectory& t) {
  return RunMetric("direction_reversals", t)["direction_reversals"].get<int>();
}

TEST(DirectionReversalsMetric, CountsBackAndForthOnceEachWithinTheWindow) {
  Trajectory t;  // dt 0.1 s, every step a sample: +x, +x, -x (a reversal), -x, +x (another)
  t.Add({0, 0}, {1, 0});
  t.Add({0, 0}, {1, 0});
  t.Add({0, 0}, {-1, 0});
  t.Add({0, 0}, {-1, 0});
  t.Add({0, 0}, {1, 0});
  EXPECT_EQ(Reversals(t), 2);
  Trajectory dither;  // east and west every 0.5 s for 4 s: a reversal every half second
  for (int k = 0; k < 40; ++k) dither.Add({0, 0}, {(k / 5) % 2 == 0 ? 0.6 : -0.6, 0});
  EXPECT_EQ(Reversals(dither), 7);
}

TEST(DirectionReversalsMetric, IgnoresTurnsBelow120DegreesSlowSamplesAndOldHeadings) {
  Trajectory turn;  // a right-angle turn is not a reversal
  turn.Add({0, 0}, {1, 0});
  turn.Add({0, 0}, {0, 1});
  EXPECT_EQ(Reversals(turn), 0);
  Trajectory slow;  // reversing at 0.1 m/s reads as noise
  slow.Add({0, 0}, {1, 0});
  slow.Add({0, 0}, {-0.1, 0});
  EXPECT_EQ(Reversals(slow), 0);
  Trajectory late;  // the opposite heading 1.5 s later is a new leg, not dithering
  late.Add({0, 0}, {1, 0});
  for (int k = 0; k < 14; ++k) late.Add({0, 0}, {0, 0});
  late.Add({0, 0}, {-1, 0});
  EXPECT_EQ(Reversals(late), 0);
}

}  // namespace
}  // namespace dgap::tools
