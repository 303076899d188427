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

/// A 4-beam scan (east, north, west, south of the robot) over `ranges`.
ScanView FourBeams(const std::vector<double>& ranges) {
  return ScanView{.angle_min = 0.0,
                  .angle_increment = std::numbers::pi / 2.0,
                  .range_min = 0.1,
                  .range_max = 5.0,
                  .ranges = ranges};
}

TEST(ScanToWorldPointsTest, ReturnsBecomeWorldPointsAtThePose) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(8);
  // Facing north: the scan's east beam points north.
  const std::vector<double> ranges = {1.0, 2.0, 3.0, 4.0};
  ScanToWorldPoints(FourBeams(ranges), {1.0, 2.0}, std::numbers::pi / 2.0, &points);
  ASSERT_EQ(points.size(), 4u);
  EXPECT_NEAR(points[0].x(), 1.0, 1e-12);
  EXPECT_NEAR(points[0].y(), 3.0, 1e-12);
  EXPECT_NEAR(points[1].x(), -1.0, 1e-12);
  EXPECT_NEAR(points[1].y(), 2.0, 1e-12);
  EXPECT_NEAR(points[3].x(), 5.0, 1e-12);
  EXPECT_NEAR(points[3].y(), 2.0, 1e-12);
}

TEST(ScanToWorldPointsTest, NoReturnsAndRangesBelowRangeMinAreSkipped) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(8);
  points.emplace_back(9.0, 9.0);  // cleared first
  const std::vector<double> ranges = {5.0, std::nan(""), 0.05, 2.0};
  ScanToWorldPoints(FourBeams(ranges), Eigen::Vector2d::Zero(), 0.0, &points);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_NEAR(points[0].y(), -2.0, 1e-12);
}

TEST(ScanToWorldPointsTest, RangesWithinTheNoReturnToleranceOfRangeMaxAreSkipped) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(8);
  const std::vector<double> ranges = {5.0 - 0.5 * kNoReturnTolerance,
                                      5.0 - 2.0 * kNoReturnTolerance, 5.0 - kNoReturnTolerance,
                                      6.0};
  ScanToWorldPoints(FourBeams(ranges), Eigen::Vector2d::Zero(), 0.0, &points);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_NEAR(points[0].y(), 5.0 - 2.0 * kNoReturnTolerance, 1e-12);
}

TEST(ScanToWorldPointsTest, ThePointBufferNeverGrows) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(2);
  const std::vector<double> ranges(4, 1.0);
  ScanToWorldPoints(FourBeams(ranges), Eigen::Vector2d::Zero(), 0.0, &points);
  EXPECT_EQ(points.size(), 2u);
  EXPECT_EQ(points.capacity(), 2u);
}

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
