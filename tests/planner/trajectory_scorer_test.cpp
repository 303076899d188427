// SPDX-License-Identifier: MIT
#include "dgap/trajectory_scorer.hpp"

#include <gtest/gtest.h>

#include "dgap/gap_detector.hpp"
#include "support/scan_fixtures.hpp"

namespace dgap {
namespace {

std::vector<TrajectoryPose> Line(Eigen::Vector2d v, int n) {
  std::vector<TrajectoryPose> poses;
  for (int k = 0; k < n; ++k) poses.push_back({0.5 * k, v * (0.5 * k), 0.0});
  return poses;
}

TEST(TrajectoryScorerTest, RejectsATrajectoryThroughAnObstacle) {
  PlannerConfig c;
  test::SyntheticScan s(512);
  s.Segment({1.5, -3}, {1.5, 3});
  const std::vector<double> r = s.Cast();
  TrajectoryScorer scorer(c);
  scorer.SetScan(test::MakeScanData(r), {});
  const TrajectoryScore through = scorer.Score(Line({1, 0}, 6), {3, 0}, 1);
  EXPECT_TRUE(through.collision);
  EXPECT_TRUE(std::isinf(through.cost));
  const TrajectoryScore along = scorer.Score(Line({0, 1}, 6), {3, 0}, 1);
  EXPECT_FALSE(along.collision);
  EXPECT_TRUE(std::isfinite(along.cost));
}

TEST(TrajectoryScorerTest, PoseCostFollowsTheExponentialBand) {
  PlannerConfig c;
  test::SyntheticScan s(2048);
  s.Segment({-5, 1.0}, {5, 1.0});
  const std::vector<double> r = s.Cast();
  TrajectoryScorer scorer(c);
  scorer.SetScan(test::MakeScanData(r), {});
  // Poses 0.6 m from the wall cost nothing; at 0.35 m, Q·exp(−5·(0.35 − 0.225)).
  const std::vector<TrajectoryPose> far{{0, {0, 0}, 0}, {0.5, {0.5, 0.4}, 0}};
  EXPECT_NEAR(scorer.Score(far, {0.5, 0.4}, 1).cost, 0.0, 1e-9);
  const std::vector<TrajectoryPose> near{{0, {0, 0}, 0}, {0.5, {0.5, 0.65}, 0}};
  EXPECT_NEAR(scorer.Score(near, {0.5, 0.65}, 1).cost, std::exp(-5.0 * 0.125), 2e-3);
  // The pose cost is the mean over the scored poses: one near pose and one far pose halve it,
  // and a trajectory with more poses near the wall costs no more than one with a single one.
  const std::vector<TrajectoryPose> mixed{
      {0, {0, 0}, 0}, {0.5, {0.5, 0.65}, 0}, {1, {0.5, 0.4}, 0}};
  EXPECT_NEAR(scorer.Score(mixed, {0.5, 0.4}, 1).cost, 0.5 * std::exp(-5.0 * 0.125), 2e-3);
  const std::vector<TrajectoryPose> along{
      {0, {0, 0}, 0}, {0.5, {0.5, 0.65}, 0}, {1, {1.0, 0.65}, 0}, {1.5, {1.5, 0.65}, 0}};
  EXPECT_NEAR(scorer.Score(along, {1.5, 0.65}, 1).cost, std::exp(-5.0 * 0.125), 2e-3);
}

// A disc agent of radius 0.3 m at (2, 2), alone in the scan, its one raw gap, and a scorer.
struct DiscAgentScene {
  PlannerConfig c;
  std::vector<double> ranges;
  ScanData scan;
  std::vector<Gap> raw;
  TrajectoryScorer scorer{c};

  DiscAgentScene() {
    test::SyntheticScan s(512);
    s.Disc({2.0, 2.0}, 0.3);
    ranges = s.Cast();
    scan = test::MakeScanData(ranges);
    raw.reserve(16);
    DetectGaps(c, scan, &raw);
  }
  /// Gives the gap's ends these velocities and hands the scan to the scorer.
  void SetEnds(const Eigen::Vector2d& v_left, const Eigen::Vector2d& v_right) {
    raw[0].left.v_R = v_left;
    raw[0].right.v_R = v_right;
    scorer.SetScan(scan, raw);
  }
};

TEST(TrajectoryScorerTest, MovingAgentIsScoredWhereItWillBe) {
  // An agent at (2, 2) walking down at 1 m/s crosses y = 0 at t = 2 s. A pose at (2, 0) is in
  // collision at t = 2 s but not at t = 0.5 s.
  DiscAgentScene scene;
  ASSERT_EQ(scene.raw.size(), 1u);
  scene.SetEnds({0.0, -1.0}, {0.0, -1.0});
  const TrajectoryScorer& scorer = scene.scorer;
  EXPECT_GT(scorer.moving_returns(), 10);
  EXPECT_LT(scorer.Clearance({1.788, -0.212}, 2.0), 0.1);  // its visible face
  EXPECT_GT(scorer.Clearance({2.0, 0.0}, 0.5), 1.0);
  // The moving returns are the disc's face, each with the agent's velocity.
  ASSERT_EQ(static_cast<int>(scorer.moving().size()), scorer.moving_returns());
  for (const MovingReturn& m : scorer.moving()) {
    EXPECT_NEAR((m.p - Eigen::Vector2d(2.0, 2.0)).norm(), 0.3, 0.02);
    EXPECT_EQ(m.v, Eigen::Vector2d(0.0, -1.0));
  }
}

TEST(TrajectoryScorerTest, MovingBeamMarksExactlyTheAgentsFace) {
  // The planner's sight-line test skips these beams: a walking agent must not hide the path.
  DiscAgentScene scene;
  ASSERT_EQ(scene.raw.size(), 1u);
  scene.SetEnds({0.0, -1.0}, {0.0, -1.0});
  int moving = 0;
  for (int i = 0; i < scene.scan.size(); ++i) {
    if (!scene.scorer.MovingBeam(i)) continue;
    ++moving;
    EXPECT_FALSE(scene.scan.Free(i));
  }
  EXPECT_EQ(moving, scene.scorer.moving_returns());
  scene.SetEnds({0.0, 0.0}, {0.0, 0.0});  // standing still: nothing moves
  for (int i = 0; i < scene.scan.size(); ++i) EXPECT_FALSE(scene.scorer.MovingBeam(i)) << i;
}

TEST(TrajectoryScorerTest, AnAgentWithOneTrackedEndMovesAsAWhole) {
  // The agent of MovingAgentIsScoredWhereItWillBe, but only its left end's model moves (the
  // other is young, or hidden behind another pedestrian): its whole face still moves with it.
  DiscAgentScene scene;
  ASSERT_EQ(scene.raw.size(), 1u);
  scene.SetEnds({0.0, -1.0}, {0.0, 0.0});
  const TrajectoryScorer& scorer = scene.scorer;
  EXPECT_GT(scorer.moving_returns(), 10);
  EXPECT_LT(scorer.Clearance({1.788, -0.212}, 2.0), 0.1);
  for (const MovingReturn& m : scorer.moving()) {
    EXPECT_NEAR((m.p - Eigen::Vector2d(2.0, 2.0)).norm(), 0.3, 0.02);
  }
}

TEST(TrajectoryScorerTest, AMovingEndOnALongWallMovesOnlyItself) {
  // A wall 1 m ahead, 4 m long, ends in free space; the model of its end reports a phantom
  // velocity. The surface continues far beyond an agent's width, so it stays put.
  PlannerConfig c;
  test::SyntheticScan s(512);
  s.Segment({1.0, -2.0}, {1.0, 2.0});
  const std::vector<double> r = s.Cast();
  const ScanData scan = test::MakeScanData(r);
  std::vector<Gap> raw;
  raw.reserve(16);
  DetectGaps(c, scan, &raw);
  ASSERT_FALSE(raw.empty());
  for (Gap& g : raw) g.left.v_R = g.right.v_R = {-0.5, 0.0};
  TrajectoryScorer scorer(c);
  scorer.SetScan(scan, raw);
  EXPECT_LE(scorer.moving_returns(), 2);
  EXPECT_NEAR(scorer.Clearance({0.0, 0.0}, 2.0), 1.0, 0.02);
}

TEST(TrajectoryScorerTest, GapsSharingAMovingEndDoNotMakeTheWallsMove) {
  // Two adjacent gaps share their end at beam 120 (one gap's left is the next one's right), and
  // both models of that end report the same phantom velocity. The beams between two keys on
  // the same beam are none: only that beam's return moves, not the whole room.
  PlannerConfig c;
  test::SyntheticScan s(512);
  s.Box(-3.0, -3.0, 3.0, 3.0);
  const std::vector<double> r = s.Cast();
  const ScanData scan = test::MakeScanData(r);
  ASSERT_TRUE(scan.full_circle);
  auto end = [&](int index, Eigen::Vector2d v) {
    GapPoint p;
    p.index = index;
    p.p_R = scan.Point(index);
    p.range = p.p_R.norm();
    p.v_R = v;
    return p;
  };
  const Eigen::Vector2d phantom(0.0, -2.2);
  std::vector<Gap> raw(2);
  raw[0].right = end(100, Eigen::Vector2d::Zero());
  raw[0].left = end(120, phantom);
  raw[1].right = end(120, phantom);
  raw[1].left = end(140, Eigen::Vector2d::Zero());
  TrajectoryScorer scorer(c);
  scorer.SetScan(scan, raw);
  EXPECT_EQ(scorer.moving_returns(), 1);
  // The wall 1 m from a pose on the far side is where it is, now and later.
  EXPECT_NEAR(scorer.Clearance({-2.0, 0.0}, 2.0), 1.0, 0.02);
}

}  // namespace
}  // namespace dgap
