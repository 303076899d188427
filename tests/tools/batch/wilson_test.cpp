// SPDX-License-Identifier: MIT
#include "dgap/tools/wilson.hpp"

#include <gtest/gtest.h>

namespace dgap::tools {
namespace {

TEST(WilsonInterval95, MatchesTheClosedFormAtKnownPoints) {
  // 1 of 4: p = 0.25, z = 1.96 gives [0.0456, 0.6994] (Wilson 1927, as in Agresti & Coull).
  const ShareInterval quarter = WilsonInterval95(1, 4);
  EXPECT_NEAR(quarter.low, 0.045587, 1e-5);
  EXPECT_NEAR(quarter.high, 0.699358, 1e-5);
  const ShareInterval most = WilsonInterval95(24, 25);
  EXPECT_NEAR(most.low, 0.804559, 1e-5);
  EXPECT_NEAR(most.high, 0.992904, 1e-5);
}

TEST(WilsonInterval95, StaysInsideTheUnitIntervalAndIsNotEmptyAtTheEnds) {
  const ShareInterval none = WilsonInterval95(0, 25);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 0.133192, 1e-5);
  const ShareInterval all = WilsonInterval95(25, 25);
  EXPECT_EQ(all.high, 1.0);
  EXPECT_NEAR(all.low, 1.0 - 0.133192, 1e-5);
}

TEST(WilsonInterval95, NarrowsWithMoreTrialsAtTheSameShare) {
  const ShareInterval small = WilsonInterval95(5, 10);
  const ShareInterval large = WilsonInterval95(500, 1000);
  EXPECT_LT(large.high - large.low, small.high - small.low);
  EXPECT_LT(small.low, 0.5);
  EXPECT_GT(small.high, 0.5);
}

TEST(WilsonInterval95, IsTheWholeRangeWithoutTrials) {
  const ShareInterval empty = WilsonInterval95(0, 0);
  EXPECT_EQ(empty.low, 0.0);
  EXPECT_EQ(empty.high, 1.0);
}

}  // namespace
}  // namespace dgap::tools
