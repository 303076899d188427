// SPDX-License-Identifier: MIT
// Keeping or switching the followed trajectory: the reasons decided before any re-scoring, and
// the stored trajectory's frame and times.

#include "dgap/trajectory_selector.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <vector>

#include "dgap/trajectory_generator.hpp"

namespace dgap {
namespace {

std::vector<TrajectoryPose> StraightAhead(const PlannerConfig& config) {
  std::vector<TrajectoryPose> poses;
  poses.reserve(static_cast<std::size_t>(MaxTrajectoryPoses(config)));
  GenerateGoToGoal(config, Eigen::Vector2d(3.0, 0.0), &poses);
  return poses;
}

TEST(TrajectorySelectorTest, SwitchReasonsBeforeRescoring) {
  const PlannerConfig config;
  const TrajectoryScorer scorer(config);
  TrajectorySelector selector(config);
  const Transform2 identity;
  EXPECT_TRUE(selector.empty());
  EXPECT_EQ(selector.Decide(identity, 0.0, {}, scorer, Eigen::Vector2d::Zero()),
            SwitchReason::kNoCurrent);

  std::vector<TrajectoryPose> still;
  still.reserve(static_cast<std::size_t>(MaxTrajectoryPoses(config)));
  GenerateStandStill(config, &still);
  selector.Adopt(CandidateKind::kStandStill, GapId{}, still, identity, 0.0);
  EXPECT_EQ(selector.Decide(identity, 0.2, {}, scorer, Eigen::Vector2d::Zero()),
            SwitchReason::kCurrentStandStill);

  const GapId gap{4, 7};
  selector.Adopt(CandidateKind::kGap, gap, StraightAhead(config), identity, 0.0);
  const std::vector<GapId> other = {GapId{4, 8}};
  EXPECT_EQ(selector.Decide(identity, 0.2, other, scorer, Eigen::Vector2d::Zero()),
            SwitchReason::kGapVanished);
  selector.Clear();
  EXPECT_TRUE(selector.empty());
}

TEST(TrajectorySelectorTest, AdoptStoresTheTrajectoryInOdometryFrameWithAbsoluteTimes) {
  const PlannerConfig config;
  TrajectorySelector selector(config);
  const std::vector<TrajectoryPose> poses_R = StraightAhead(config);
  ASSERT_GE(poses_R.size(), 2u);
  // Robot at (1, 2) facing +y in O: robot-frame +x is odometry +y.
  const Transform2 X_OR = Transform2::FromPose(Eigen::Vector2d(1.0, 2.0), 0.5 * std::numbers::pi);
  selector.Adopt(CandidateKind::kGoToGoal, GapId{1, 2}, poses_R, X_OR, 10.0);
  EXPECT_EQ(selector.kind(), CandidateKind::kGoToGoal);
  EXPECT_EQ(selector.gap(), (GapId{1, 2}));
  const auto poses_O = selector.poses_O();
  ASSERT_EQ(poses_O.size(), poses_R.size());
  for (std::size_t i = 0; i < poses_O.size(); ++i) {
    EXPECT_NEAR(poses_O[i].time, 10.0 + poses_R[i].time, 1e-12);
    EXPECT_NEAR(poses_O[i].p.x(), 1.0 - poses_R[i].p.y(), 1e-12);
    EXPECT_NEAR(poses_O[i].p.y(), 2.0 + poses_R[i].p.x(), 1e-12);
  }
}

}  // namespace
}  // namespace dgap
