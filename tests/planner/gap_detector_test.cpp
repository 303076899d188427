// SPDX-License-Identifier: MIT
#include "dgap/gap_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dgap/angles.hpp"
#include "support/scan_fixtures.hpp"

namespace dgap {
namespace {

using test::MakeScanData;
using test::SyntheticScan;

struct Detected {
  std::vector<Gap> raw, simplified;
};

Detected DetectAll(const std::vector<double>& ranges) {
  PlannerConfig c;
  Detected d;
  d.raw.reserve(128);
  d.simplified.reserve(128);
  const ScanData scan = MakeScanData(ranges);
  EXPECT_TRUE(DetectGaps(c, scan, &d.raw));
  EXPECT_TRUE(SimplifyGaps(c, scan, d.raw, &d.simplified));
  for (const Gap& g : d.simplified) {
    EXPECT_GE(g.left.index, 0);
    EXPECT_LT(g.left.index, static_cast<int>(ranges.size()));
    EXPECT_GE(g.right.index, 0);
  }
  return d;
}

// True if some gap has its ends within `tol` of a and b (left, right).
bool HasGapNear(const std::vector<Gap>& gaps, Eigen::Vector2d left, Eigen::Vector2d right,
                double tol) {
  for (const Gap& g : gaps) {
    if ((g.left.p_R - left).norm() < tol && (g.right.p_R - right).norm() < tol) return true;
  }
  return false;
}

TEST(GapDetectorTest, AllFreeScanIsOneGapAllAround) {
  for (int beams : {360, 512, 1081}) {
    const Detected d = DetectAll(std::vector<double>(static_cast<std::size_t>(beams), 5.0));
    ASSERT_EQ(d.simplified.size(), 1u) << beams;
    EXPECT_GT(GapSpan(d.simplified[0].left.p_R, d.simplified[0].right.p_R), 1.9 * kPi);
  }
}

TEST(GapDetectorTest, AllBlockedScanHasNoGap) {
  const Detected d = DetectAll(std::vector<double>(512, 2.0));
  EXPECT_TRUE(d.raw.empty());
  EXPECT_TRUE(d.simplified.empty());
}

TEST(GapDetectorTest, CorridorHasAGapAheadAndBehind) {
  SyntheticScan s(512);
  s.Segment({-20, 1}, {20, 1}).Segment({-20, -1}, {20, -1});
  const Detected d = DetectAll(s.Cast());
  ASSERT_EQ(d.simplified.size(), 2u);
  int ahead = 0, behind = 0;
  for (const Gap& g : d.simplified) {
    const Eigen::Vector2d mid = g.left.p_R.normalized() + g.right.p_R.normalized();
    const double c =
        std::atan2(g.left.p_R.y(), g.left.p_R.x()) - 0.5 * GapSpan(g.left.p_R, g.right.p_R);
    (std::cos(c) > 0.0 ? ahead : behind)++;
    EXPECT_NEAR(std::abs(g.left.p_R.y()), 1.0, 1e-6);
    EXPECT_NEAR(std::abs(g.right.p_R.y()), 1.0, 1e-6);
    EXPECT_LT(GapSpan(g.left.p_R, g.right.p_R), kPi / 2) << mid.transpose();
  }
  EXPECT_EQ(ahead, 1);
  EXPECT_EQ(behind, 1);
}

TEST(GapDetectorTest, DoorwayIsAGapBetweenTheDoorPosts) {
  SyntheticScan s(512);
  s.Segment({-2, -2}, {2, -2}).Segment({-2, 2}, {2, 2}).Segment({-2, -2}, {-2, 2});
  s.Segment({2, -2}, {2, -0.5}).Segment({2, 0.5}, {2, 2});
  const Detected d = DetectAll(s.Cast());
  ASSERT_EQ(d.simplified.size(), 1u);
  EXPECT_TRUE(HasGapNear(d.simplified, {2.0, 0.5}, {2.0, -0.5}, 0.05));
}

TEST(GapDetectorTest, AgentInOpenSpaceLeavesOneGapAcrossIndexZero) {
  SyntheticScan s(720);
  s.Disc({2.0, 0.0}, 0.3);
  const Detected d = DetectAll(s.Cast());
  ASSERT_EQ(d.simplified.size(), 1u);
  const Gap& g = d.simplified[0];
  // Free space runs from the disc's upper edge counter-clockwise through the back.
  EXPECT_GT(g.right.index, g.left.index);
  EXPECT_GT(g.right.p_R.y(), 0.0);
  EXPECT_LT(g.left.p_R.y(), 0.0);
  EXPECT_NEAR(g.right.range, std::sqrt(4.0 - 0.09), 0.1);
}

TEST(GapDetectorTest, OpeningBehindTheRobotWrapsThroughIndexZero) {
  // Enclosed except for a 1 m opening straight behind, where beam 0 points.
  SyntheticScan s(512);
  s.Segment({-2, -2}, {2, -2}).Segment({2, -2}, {2, 2}).Segment({2, 2}, {-2, 2});
  s.Segment({-2, 2}, {-2, 0.5}).Segment({-2, -0.5}, {-2, -2});
  const Detected d = DetectAll(s.Cast());
  ASSERT_EQ(d.simplified.size(), 1u);
  const Gap& g = d.simplified[0];
  EXPECT_GT(g.right.index, g.left.index);
  EXPECT_NEAR(g.right.p_R.x(), -2.0, 1e-6);
  EXPECT_NEAR(g.right.p_R.y(), 0.5, 0.05);
  EXPECT_NEAR(g.left.p_R.y(), -0.5, 0.05);
}

TEST(GapDetectorTest, RangeJumpMakesARadialGap) {
  // A wall at 1 m on the right half and 3 m on the left half of the front.
  SyntheticScan s(512);
  s.Segment({1, -3}, {1, 0}).Segment({3, 0}, {3, 3}).Segment({-3, -3}, {1, -3});
  s.Segment({3, 3}, {-3, 3}).Segment({-3, 3}, {-3, -3});
  const Detected d = DetectAll(s.Cast());
  bool found = false;
  for (const Gap& g : d.raw) {
    if (std::abs(g.right.p_R.x() - 1.0) < 1e-6 && std::abs(g.left.p_R.x() - 3.0) < 1e-6) {
      found = true;
      EXPECT_TRUE(g.right_type);
      EXPECT_TRUE(g.radial);
    }
  }
  EXPECT_TRUE(found);
}

TEST(GapDetectorTest, PartialScanDoesNotWrap) {
  PlannerConfig c;
  std::vector<double> r(271, 5.0);
  for (int i = 100; i < 171; ++i) r[static_cast<std::size_t>(i)] = 1.0;
  ScanData scan = MakeScanData(r);
  scan.angle_min = -0.75 * kPi;
  scan.angle_increment = 1.5 * kPi / 270.0;
  scan.full_circle = false;
  std::vector<Gap> gaps;
  gaps.reserve(16);
  ASSERT_TRUE(DetectGaps(c, scan, &gaps));
  ASSERT_EQ(gaps.size(), 2u);
  for (const Gap& g : gaps) EXPECT_LT(g.right.index, g.left.index);
}

TEST(GapDetectorTest, FullListReportsTruncation) {
  PlannerConfig c;
  std::vector<double> r(512, 1.0);
  for (int i = 0; i < 512; i += 8) r[static_cast<std::size_t>(i)] = 4.0;  // many jumps
  std::vector<Gap> gaps;
  gaps.reserve(4);
  EXPECT_FALSE(DetectGaps(c, MakeScanData(r), &gaps));
  EXPECT_EQ(gaps.size(), 4u);
}

}  // namespace
}  // namespace dgap
