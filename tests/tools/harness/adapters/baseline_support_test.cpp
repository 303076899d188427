// SPDX-License-Identifier: MIT
#include "dgap/tools/adapters/baseline_support.hpp"

#include <gtest/gtest.h>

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

// The adapter hands the simulator's scan and robot pose to dgap::ScanToWorldPoints (whose
// geometry tests/planner/types_test.cpp checks) unchanged.
TEST(BaselineSupportTest, ScanToWorldPointsPassesTheScanAndPoseThrough) {
  sim::RobotState robot;
  robot.p_W = {1.0, 2.0};
  robot.yaw = 0.3;
  const sim::LaserScan scan = FourBeams({1.0, 5.0, 0.05, 4.0});
  std::vector<Eigen::Vector2d> points, expected;
  points.reserve(8);
  expected.reserve(8);
  ScanToWorldPoints(scan, robot, &points);
  dgap::ScanToWorldPoints(
      ScanView{scan.angle_min, scan.angle_increment, scan.range_min, scan.range_max, scan.ranges},
      robot.p_W, robot.yaw, &expected);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points, expected);
}

TEST(BaselineSupportTest, SamplesStopAtTheBufferCapacity) {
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
