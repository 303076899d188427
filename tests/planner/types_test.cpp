// SPDX-License-Identifier: MIT
#include "dgap/types.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "support/scan_fixtures.hpp"

namespace dgap {
namespace {

TEST(ScanDataTest, NeighbourWrapsOnlyOnAFullCircle) {
  const std::vector<double> ranges(8, 1.0);
  ScanData scan = test::MakeScanData(ranges);
  EXPECT_EQ(scan.Neighbour(3, 2), 5);
  EXPECT_EQ(scan.Neighbour(7, 1), 0);
  EXPECT_EQ(scan.Neighbour(0, -1), 7);
  EXPECT_EQ(scan.Neighbour(1, -10), 7);
  scan.full_circle = false;
  EXPECT_EQ(scan.Neighbour(3, -3), 0);
  EXPECT_EQ(scan.Neighbour(7, 1), -1);
  EXPECT_EQ(scan.Neighbour(0, -1), -1);
}

TEST(IsReturnTest, OnlyFiniteRangesBelowTheToleranceOfRangeMaxAreReturns) {
  EXPECT_TRUE(IsReturn(1.0, 5.0));
  EXPECT_TRUE(IsReturn(0.0, 5.0));
  EXPECT_TRUE(IsReturn(5.0 - 2.0 * kNoReturnTolerance, 5.0));
  EXPECT_FALSE(IsReturn(5.0, 5.0));  // the laser's "no return"
  EXPECT_FALSE(IsReturn(5.0 - 0.5 * kNoReturnTolerance, 5.0));
  EXPECT_FALSE(IsReturn(5.0 - kNoReturnTolerance, 5.0));
  EXPECT_FALSE(IsReturn(7.0, 5.0));
  EXPECT_FALSE(IsReturn(std::numeric_limits<double>::quiet_NaN(), 5.0));
  EXPECT_FALSE(IsReturn(std::numeric_limits<double>::infinity(), 5.0));
  EXPECT_FALSE(IsReturn(-std::numeric_limits<double>::infinity(), 5.0));
}

TEST(ScanDataTest, FreeBeamsAreTheOnesWithoutAReturn) {
  const std::vector<double> ranges = {1.0, 5.0, 5.0 - 0.5 * kNoReturnTolerance, 4.9};
  const ScanData scan = test::MakeScanData(ranges, 5.0);
  EXPECT_FALSE(scan.Free(0));
  EXPECT_TRUE(scan.Free(1));
  EXPECT_TRUE(scan.Free(2));
  EXPECT_FALSE(scan.Free(3));
}

TEST(ScanDataTest, BearingsPointsAndNearestBeams) {
  const std::vector<double> ranges = {1.0, 2.0, 3.0, 4.0};  // at −π, −π/2, 0, π/2
  const ScanData scan = test::MakeScanData(ranges, 5.0);
  EXPECT_DOUBLE_EQ(scan.Bearing(2), 0.0);
  EXPECT_NEAR(scan.Point(3).x(), 0.0, 1e-12);
  EXPECT_NEAR(scan.Point(3).y(), 4.0, 1e-12);
  EXPECT_EQ(scan.IndexOf(0.1), 2);
  EXPECT_EQ(scan.IndexOf(std::numbers::pi - 0.1), 0);  // wraps to −π
  EXPECT_DOUBLE_EQ(scan.RangeAt(-std::numbers::pi / 2.0 + 0.2), 2.0);
}

}  // namespace
}  // namespace dgap
