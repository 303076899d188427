// SPDX-License-Identifier: MIT
#include "dgap/gap_associator.hpp"

#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "dgap/angles.hpp"

namespace dgap {
namespace {

TEST(Transform2Test, FromPoseRotatesThenTranslatesAndInverseUndoesIt) {
  const Transform2 X_AB = Transform2::FromPose({1.0, 2.0}, kPi / 2.0);
  const Eigen::Vector2d p_A = X_AB * Eigen::Vector2d(1.0, 0.0);
  EXPECT_NEAR(p_A.x(), 1.0, 1e-12);
  EXPECT_NEAR(p_A.y(), 3.0, 1e-12);
  const Eigen::Vector2d p_B = X_AB.Inverse() * p_A;
  EXPECT_NEAR(p_B.x(), 1.0, 1e-12);
  EXPECT_NEAR(p_B.y(), 0.0, 1e-12);
}

TEST(GapAssociatorTest, PairsEachPointWithItsNearestPartner) {
  GapAssociator associator(0.5, 8);
  const std::vector<Eigen::Vector2d> previous = {{1.0, 0.0}, {0.0, 2.0}, {-3.0, 0.0}};
  // Shuffled and moved a little.
  const std::vector<Eigen::Vector2d> current = {{-3.1, 0.1}, {1.05, 0.0}, {0.0, 2.2}};
  std::array<int, 3> match{};
  associator.Associate(current, previous, Transform2{}, match);
  EXPECT_EQ(match[0], 2);
  EXPECT_EQ(match[1], 0);
  EXPECT_EQ(match[2], 1);
}

TEST(GapAssociatorTest, PairsFartherThanTheThresholdAreCut) {
  GapAssociator associator(0.3, 4);
  const std::vector<Eigen::Vector2d> previous = {{1.0, 0.0}, {0.0, 1.0}};
  const std::vector<Eigen::Vector2d> current = {{1.1, 0.0}, {0.0, 1.6}};
  std::array<int, 2> match{};
  associator.Associate(current, previous, Transform2{}, match);
  EXPECT_EQ(match[0], 0);
  EXPECT_EQ(match[1], -1);  // 0.6 m away
}

TEST(GapAssociatorTest, MorePointsThanPartnersLeavesTheRestUnmatched) {
  GapAssociator associator(1.0, 4);
  const std::vector<Eigen::Vector2d> previous = {{2.0, 0.0}};
  const std::vector<Eigen::Vector2d> current = {{0.0, 2.0}, {2.1, 0.0}, {-2.0, 0.0}};
  std::array<int, 3> match{};
  associator.Associate(current, previous, Transform2{}, match);
  EXPECT_EQ(match[0], -1);
  EXPECT_EQ(match[1], 0);
  EXPECT_EQ(match[2], -1);
}

TEST(GapAssociatorTest, EgoMotionIsCompensatedBeforeMatching) {
  // The robot drove 1 m forward and turned a quarter turn left: the previous points, in the
  // current robot frame, are where the current ones are, though their coordinates differ.
  GapAssociator associator(0.1, 4);
  const std::vector<Eigen::Vector2d> world = {{3.0, 0.0}, {1.0, 2.0}};
  const Transform2 X_WP = Transform2::FromPose({0.0, 0.0}, 0.0);
  const Transform2 X_WC = Transform2::FromPose({1.0, 0.0}, kPi / 2.0);
  const Transform2 X_CP = [&] {
    const Transform2 X_CW = X_WC.Inverse();
    Transform2 t;
    t.rotation = X_CW.rotation * X_WP.rotation;
    t.translation = X_CW * X_WP.translation;
    return t;
  }();
  std::vector<Eigen::Vector2d> previous, current;
  for (const auto& p_W : world) previous.push_back(X_WP.Inverse() * p_W);
  // Listed in the other order in the current scan.
  for (auto it = world.rbegin(); it != world.rend(); ++it) current.push_back(X_WC.Inverse() * *it);
  std::array<int, 2> match{};
  associator.Associate(current, previous, X_CP, match);
  EXPECT_EQ(match[0], 1);
  EXPECT_EQ(match[1], 0);
  // Without the compensation the points are too far apart to pair.
  associator.Associate(current, previous, Transform2{}, match);
  EXPECT_EQ(match[0], -1);
  EXPECT_EQ(match[1], -1);
}

}  // namespace
}  // namespace dgap
