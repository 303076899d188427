// SPDX-License-Identifier: MIT
#include "dgap/baselines/local_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace dgap::baselines {
namespace {

/// An L: 4 m east, then 3 m north.
const std::vector<Eigen::Vector2d> kPath = {{0, 0}, {4, 0}, {4, 3}};

TEST(LocalGeometryTest, PathLengthAndPointsAtArcLength) {
  EXPECT_DOUBLE_EQ(PathLength(kPath), 7.0);
  EXPECT_EQ(PointAtArcLength(kPath, 2.0), Eigen::Vector2d(2, 0));
  EXPECT_EQ(PointAtArcLength(kPath, 5.5), Eigen::Vector2d(4, 1.5));
  EXPECT_EQ(PointAtArcLength(kPath, -1.0), kPath.front());  // clamped to the ends
  EXPECT_EQ(PointAtArcLength(kPath, 9.0), kPath.back());
  EXPECT_EQ(PointAtArcLength({}, 1.0), Eigen::Vector2d::Zero());
}

TEST(LocalGeometryTest, ProjectionGivesTheArcLengthOfTheClosestPointAndItsSegment) {
  int segment = 0;
  EXPECT_DOUBLE_EQ(ProjectOntoPath(kPath, {1.5, -0.5}, &segment), 1.5);
  EXPECT_EQ(segment, 0);
  EXPECT_DOUBLE_EQ(ProjectOntoPath(kPath, {4.5, 2.0}, &segment), 6.0);
  EXPECT_EQ(segment, 1);
}

TEST(LocalGeometryTest, ProjectionNeverSearchesBackwards) {
  // A path that doubles back along itself: once on the return leg, a point beside the first
  // leg projects onto the return leg.
  const std::vector<Eigen::Vector2d> hairpin = {{0, 0}, {4, 0}, {4, 1}, {0, 1}};
  int segment = 2;
  EXPECT_DOUBLE_EQ(ProjectOntoPath(hairpin, {1.0, 0.4}, &segment), 8.0);
  EXPECT_EQ(segment, 2);
  segment = 0;
  EXPECT_DOUBLE_EQ(ProjectOntoPath(hairpin, {1.0, 0.4}, &segment), 1.0);
  EXPECT_EQ(segment, 0);
}

TEST(LocalGeometryTest, NearestPointsAreSpacedBoundedAndNearestFirst) {
  const std::vector<Eigen::Vector2d> wall = {{1.0, 0.0},  {1.0, 0.05}, {1.0, 0.5},
                                             {1.0, -0.5}, {3.0, 0.0},  {std::nan(""), 0.0}};
  std::vector<Eigen::Vector2d> out;
  out.reserve(4);
  SelectNearestPoints({0, 0}, wall, 4, 0.2, 2.0, &out);
  // (1, 0.05) is within 0.2 m of (1, 0); (3, 0) is beyond the cutoff; NaN is ignored.
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0], Eigen::Vector2d(1.0, 0.0));
  EXPECT_NEAR(out[1].norm(), std::hypot(1.0, 0.5), 1e-12);
  EXPECT_NEAR(out[2].norm(), std::hypot(1.0, 0.5), 1e-12);
  SelectNearestPoints({0, 0}, wall, 1, 0.2, 2.0, &out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], Eigen::Vector2d(1.0, 0.0));
}

}  // namespace
}  // namespace dgap::baselines
