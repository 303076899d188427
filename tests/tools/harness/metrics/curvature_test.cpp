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

TEST(CurvatureMetric, MengerCurvatureOfACircleIsOneOverItsRadius) {
  Trajectory t;
  t.dt = 0.4;  // 2.5 Hz: every step is a curvature sample
  for (int k = 0; k < 4; ++k) {
    const double a = k * std::numbers::pi / 6.0;  // 30° apart on a circle of radius 2 m
    t.Add({2.0 * std::cos(a), 2.0 * std::sin(a)});
  }
  const nlohmann::json j = RunMetric("mean_curvature", t);
  EXPECT_NEAR(j["mean_curvature"].get<double>(), 0.5, 1e-12);
  const double chord = 4.0 * std::sin(std::numbers::pi / 12.0);
  EXPECT_NEAR(j["mean_normalized_curvature"].get<double>(), 0.5 * 2.0 * chord, 1e-12);
}

TEST(CurvatureMetric, StraightAndStandingTriplesAreZeroAndOtherStepsAreSkipped) {
  Trajectory t;
  t.dt = 0.2;  // every second step is a curvature sample; the others are off the line
  t.Add({0, 0});
  t.Add({5, 5});
  t.Add({1, 0});
  t.Add({-5, 5});
  t.Add({2, 0});
  t.Add({9, 9});
  t.Add({2, 0});  // standing: degenerate triple
  EXPECT_DOUBLE_EQ(RunMetric("mean_curvature", t)["mean_curvature"].get<double>(), 0.0);
}

}  // namespace
}  // namespace dgap::tools
