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

TEST(SocialImpulseMetric, TheRobotsSocialForceOnPedestriansIntegrated) {
  // Robot and pedestrian at rest 1 m apart: the Moussaïd force on the pedestrian is
  // exp(−d/B) with B = γ·|e| = 0.35 m (no angle: the robot is straight ahead of the
  // interaction direction), times social_factor 5, for 3 steps of 0.1 s.
  Trajectory t;
  for (int k = 0; k < 4; ++k) t.Add({0, 0}).pedestrians = {Pedestrian({1, 0})};
  EXPECT_NEAR(RunMetric("social_impulse", t)["social_impulse"].get<double>(),
              5.0 * 0.3 * std::exp(-1.0 / 0.35), 1e-12);
  t.sample_every = 3;  // one sample, at step 3: it stands for the three steps before it
  EXPECT_NEAR(RunMetric("social_impulse", t)["social_impulse"].get<double>(),
              5.0 * 0.3 * std::exp(-1.0 / 0.35), 1e-12);
  t.sample_every = 1;
  t.neighbour_range = 0.5;  // out of range: no push
  EXPECT_DOUBLE_EQ(RunMetric("social_impulse", t)["social_impulse"].get<double>(), 0.0);
}

}  // namespace
}  // namespace dgap::tools
