// SPDX-License-Identifier: MIT
#include "dgap/tools/adapters/baseline_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "dgap/mpc/mpc_config.hpp"
#include "dgap/types.hpp"

namespace dgap::tools {
namespace {

/// A 4-beam scan (east, north, west, south of the robot) with the given ranges.
sim::LaserScan FourBeams(std::vector<double> ranges) {
  sim::LaserScan scan;
  scan.angle_min = 0.0;
  scan.angle_increment = std::numbers::pi / 2.0;
  scan.range_min = 0.1;
  scan.range_max = 5.0;
  scan.ranges = std::move(ranges);
  return scan;
}

TEST(BaselineSupportTest, ReturnsBecomeWorldPointsAtTheRobotsPose) {
  sim::RobotState robot;
  robot.p_W = {1.0, 2.0};
  robot.yaw = std::numbers::pi / 2.0;  // facing north: the scan's east beam points north
  std::vector<Eigen::Vector2d> points;
  points.reserve(8);
  ScanToWorldPoints(FourBeams({1.0, 2.0, 3.0, 4.0}), robot, &points);
  ASSERT_EQ(points.size(), 4u);
  EXPECT_NEAR(points[0].x(), 1.0, 1e-12);
  EXPECT_NEAR(points[0].y(), 3.0, 1e-12);
  EXPECT_NEAR(points[1].x(), -1.0, 1e-12);
  EXPECT_NEAR(points[1].y(), 2.0, 1e-12);
  EXPECT_NEAR(points[3].x(), 5.0, 1e-12);
  EXPECT_NEAR(points[3].y(), 2.0, 1e-12);
}

TEST(BaselineSupportTest, NoReturnsAndInvalidRangesAreSkipped) {
  const sim::RobotState robot;
  std::vector<Eigen::Vector2d> points;
  points.reserve(8);
  points.emplace_back(9.0, 9.0);  // cleared first
  ScanToWorldPoints(FourBeams({5.0, std::nan(""), 0.05, 2.0}), robot, &points);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_NEAR(points[0].y(), -2.0, 1e-12);
}

TEST(BaselineSupportTest, RangesWithinTheNoReturnToleranceOfRangeMaxAreSkipped) {
  const sim::RobotState robot;
  std::vector<Eigen::Vector2d> points;
  points.reserve(8);
  ScanToWorldPoints(FourBeams({5.0 - 0.5 * kNoReturnTolerance, 5.0 - 2.0 * kNoReturnTolerance,
                               5.0 - kNoReturnTolerance, 6.0}),
                    robot, &points);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_NEAR(points[0].y(), 5.0 - 2.0 * kNoReturnTolerance, 1e-12);
}

TEST(BaselineSupportTest, ThePointBufferNeverGrows) {
  const sim::RobotState robot;
  std::vector<Eigen::Vector2d> points;
  points.reserve(2);
  ScanToWorldPoints(FourBeams({1.0, 1.0, 1.0, 1.0}), robot, &points);
  EXPECT_EQ(points.size(), 2u);
  EXPECT_EQ(points.capacity(), 2u);
  std::vector<double> samples;
  samples.reserve(1);
  PushSample(&samples, 1.0);
  PushSample(&samples, 2.0);
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0], 1.0);
}

TEST(BaselineSupportTest, StatusCountsAreWrittenPerStatusName) {
  SolveStatusCounts counts;
  counts.Add(baselines::SolveStatus::kSolved);
  counts.Add(baselines::SolveStatus::kSolved);
  counts.Add(baselines::SolveStatus::kMaxIter);
  std::map<std::string, int> counters;
  counts.WriteTo("teb_status", &counters);
  EXPECT_EQ(counters.size(), static_cast<std::size_t>(baselines::kNumSolveStatus));
  EXPECT_EQ(counters.at("teb_status.solved"), 2);
  EXPECT_EQ(counters.at("teb_status.max_iter"), 1);
  EXPECT_EQ(counters.at("teb_status.infeasible"), 0);
}

TEST(BaselineSupportTest, FieldsToJsonListsEveryVisitedField) {
  mpc::MpcConfig config;
  config.horizon_steps = 7;
  const nlohmann::json j = FieldsToJson(config);
  EXPECT_EQ(j.size(), 15u);
  EXPECT_EQ(j["horizon_steps"], 7);
  EXPECT_EQ(j["dt"], config.dt);
}

}  // namespace
}  // namespace dgap::tools
