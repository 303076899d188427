// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "support/metric_test_support.hpp"

namespace dgap::tools {
namespace {

using test::RunMetric;
using test::Trajectory;

/// A trajectory beside one wall along y = 0 (robot radius 0.2 m).
Trajectory BesideAWall() {
  Trajectory t;
  t.map.walls = {{{-100.0, 0.0}, {100.0, 0.0}}};
  return t;
}

TEST(WallClearanceMetric, MinimumAndSampleMeanOfTheSurfaceDistance) {
  Trajectory t = BesideAWall();
  t.Add({0, 0.21});  // the initial state is not a step
  for (const double y : {1.2, 0.7, 1.0}) t.Add({0, y});
  const nlohmann::json j = RunMetric("min_wall_clearance", t);
  EXPECT_NEAR(j["min_wall_clearance"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(j["mean_wall_clearance"].get<double>(), (1.0 + 0.5 + 0.8) / 3.0, 1e-12);
}

TEST(WallClearanceMetric, TheMinimumBetweenSamplesIsFound) {
  Trajectory t = BesideAWall();
  t.sample_every = 10;  // no sample near the closest approach at y = 0.6
  t.Add({0, 3.0});
  for (const double y : {2.5, 2.0, 1.5, 1.0, 0.6, 1.0, 1.5, 2.0}) t.Add({0.3 * y, y});
  // Within 1 % of the 0.6 m centre distance.
  EXPECT_NEAR(RunMetric("min_wall_clearance", t)["min_wall_clearance"].get<double>(), 0.4, 0.006);
}

TEST(WallClearanceMetric, NullWithoutWalls) {
  Trajectory t;
  t.Add({0, 0});
  t.Add({0, 0});
  const nlohmann::json j = RunMetric("min_wall_clearance", t);
  EXPECT_TRUE(j["min_wall_clearance"].is_null());
  EXPECT_TRUE(j["mean_wall_clearance"].is_null());
}

}  // namespace
}  // namespace dgap::tools
