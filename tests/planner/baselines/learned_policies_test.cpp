// SPDX-License-Identifier: MIT
// The forward passes against torch on committed vectors are in
// tests/tools/harness/learned_controller_test.cpp (they need the weights loader).
#include "dgap/baselines/learned_policies.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "learned_test_weights.hpp"

namespace dgap::baselines {
namespace {

TEST(LearnedPoliciesTest, ActionsAreBoundedAndDependOnTheInput) {
  RlcaPolicy rlca(test::RlcaTestTensors());
  TrailPolicy trail(test::TrailTestTensors());
  std::vector<float> a(RlcaLayout::kSize, 0.1f), b(RlcaLayout::kSize, -0.3f);
  const Eigen::Vector2f ra = rlca.Act(a), rb = rlca.Act(b);
  EXPECT_LE(ra.cwiseAbs().maxCoeff(), 1.0f);
  EXPECT_NE(ra, rb);
  EXPECT_EQ(rlca.Act(a), ra);  // no state between calls
  std::vector<float> c(TrailLayout::kSize, 0.2f), d(TrailLayout::kSize, -0.4f);
  const Eigen::Vector2f tc = trail.Act(c), td = trail.Act(d);
  EXPECT_LE(tc.cwiseAbs().maxCoeff(), 1.0f);
  EXPECT_NE(tc, td);
  EXPECT_EQ(trail.Act(c), tc);
}

TEST(LearnedPoliciesTest, AForeignOrMissingTensorIsRejectedByName) {
  nn::TensorSet extra = test::RlcaTestTensors();
  extra.push_back({"critic.weight", {1}, {0.0f}});
  try {
    RlcaPolicy p(extra);
    FAIL();
  } catch (const nn::WeightsError& e) {
    EXPECT_EQ(e.tensor(), "critic.weight");
  }
  nn::TensorSet missing = test::TrailTestTensors();
  missing.pop_back();
  try {
    TrailPolicy p(missing);
    FAIL();
  } catch (const nn::WeightsError& e) {
    EXPECT_EQ(e.tensor(), "pi2.bias");
  }
  EXPECT_THROW(RlcaPolicy p(test::TrailTestTensors()), nn::WeightsError);
}

}  // namespace
}  // namespace dgap::baselines
