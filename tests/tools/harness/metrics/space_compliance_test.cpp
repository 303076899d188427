// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/metric_test_support.hpp"

namespace dgap::tools {
namespace {

using test::Pedestrian;
using test::RunMetric;
using test::Trajectory;

TEST(SpaceComplianceMetric, ShareOfTimeWithAPedestrianCentreWithinHalfAMetre) {
  Trajectory t;
  t.Add({0, 0});
  for (const double d : {0.4, 0.6, 0.3, 2.0}) t.Add({0, 0}).pedestrians = {Pedestrian({d, 0})};
  EXPECT_DOUBLE_EQ(RunMetric("space_compliance", t)["space_compliance"].get<double>(), 0.5);
}

}  // namespace
}  // namespace dgap::tools
