// SPDX-License-Identifier: MIT
#include "dgap/render/renderer.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace dgap::render {
namespace {

MapRecord TestMap() {
  MapRecord map;
  map.min_W = {0.0, 0.0};
  map.max_W = {10.0, 10.0};
  map.walls.push_back({{1.0, 8.0}, {9.0, 8.0}});  // horizontal wall at y = 8
  return map;
}

FrameRecord TestFrame() {
  FrameRecord f;
  f.time = 1.5;
  f.robot = {.p_W = {3.0, 3.0}, .heading = 0.0, .radius = 0.3, .v_W = {0.5, 0.0}};
  f.pedestrians.push_back({.id = 1, .p_W = {6.0, 5.0}, .v_W = {0.0, 0.8}, .radius = 0.3});
  f.goal_W = {9.0, 2.0};
  f.speed = 0.5;
  f.status = "running";
  return f;
}

Rgba8 PixelAt(const Image& image, const ViewTransform& view, const Point2& p_W) {
  const Eigen::Vector2i ij = view.WorldToPixelIndex(p_W);
  EXPECT_TRUE(image.Contains(ij.x(), ij.y())) << "pixel " << ij.transpose() << " outside";
  return image.At(ij.x(), ij.y());
}

class RendererTest : public ::testing::Test {
 protected:
  RenderConfig config_;
  MapRecord map_ = TestMap();
  FrameRecord frame_ = TestFrame();
  Image image_;
};

TEST_F(RendererTest, DrawsRobotColourAtTheRobotsPixel) {
  Renderer renderer(config_, map_);
  renderer.DrawFrame(frame_, &image_);
  ASSERT_EQ(image_.width, 800);
  ASSERT_EQ(image_.height, 800);
  const ViewTransform view = renderer.FrameView(frame_);
  // Behind the centre, away from the heading line (heading points to +x).
  EXPECT_EQ(PixelAt(image_, view, frame_.robot.p_W - Point2(0.15, 0.0)), config_.palette.robot);
  // Just outside the disc there is background again.
  EXPECT_EQ(PixelAt(image_, view, frame_.robot.p_W - Point2(0.5, 0.0)), config_.palette.background);
}

TEST_F(RendererTest, RobotPixelMovesWithTheRobot) {
  Renderer renderer(config_, map_);
  frame_.robot.p_W = {7.0, 2.0};
  renderer.DrawFrame(frame_, &image_);
  const ViewTransform view = renderer.FrameView(frame_);
  EXPECT_EQ(PixelAt(image_, view, {6.85, 2.0}), config_.palette.robot);
  EXPECT_EQ(PixelAt(image_, view, {2.85, 3.0}), config_.palette.background);
}

TEST_F(RendererTest, WallPixelIsWallColourAndEmptySpaceIsBackground) {
  Renderer renderer(config_, map_);
  renderer.DrawFrame(frame_, &image_);
  const ViewTransform view = renderer.MapView();
  EXPECT_EQ(PixelAt(image_, view, {5.0, 8.0}), config_.palette.wall);
  EXPECT_EQ(PixelAt(image_, view, {5.0, 8.5}), config_.palette.background);
  EXPECT_EQ(PixelAt(image_, view, {8.0, 6.5}), config_.palette.background);
}

TEST_F(RendererTest, DrawsPedestrianDisc) {
  Renderer renderer(config_, map_);
  renderer.DrawFrame(frame_, &image_);
  const ViewTransform view = renderer.MapView();
  // Left of the centre, clear of the velocity arrow which points up.
  EXPECT_EQ(PixelAt(image_, view, {5.85, 5.0}), config_.palette.pedestrian);
  // On the arrow, beyond the disc: centre + 0.6 m along +y.
  EXPECT_EQ(PixelAt(image_, view, {6.0, 5.6}), config_.palette.velocity);
}

TEST_F(RendererTest, StatusLineHasTextPixels) {
  Renderer renderer(config_, map_);
  renderer.DrawFrame(frame_, &image_);
  int text_pixels = 0;
  for (int y = 0; y < renderer.status_line_height(); ++y) {
    for (int x = 0; x < image_.width; ++x) text_pixels += image_.At(x, y) == config_.palette.text;
  }
  EXPECT_GT(text_pixels, 100);
  // Nothing text-coloured below the status line in this frame.
  int below = 0;
  for (int y = renderer.status_line_height(); y < image_.height; ++y) {
    for (int x = 0; x < image_.width; ++x) below += image_.At(x, y) == config_.palette.text;
  }
  EXPECT_EQ(below, 0);
}

TEST_F(RendererTest, OccupiedCellsUseOccupiedColour) {
  map_.occupancy = {.resolution = 0.5,
                    .origin = {0.0, 0.0},
                    .width = 20,
                    .height = 20,
                    .cells = std::vector<std::uint8_t>(400, 0)};
  map_.occupancy.cells[2 * 20 + 14] = 1;  // cell (14, 2): x in [7, 7.5), y in [1, 1.5)
  Renderer renderer(config_, map_);
  renderer.DrawFrame(frame_, &image_);
  const ViewTransform view = renderer.MapView();
  EXPECT_EQ(PixelAt(image_, view, {7.25, 1.25}), config_.palette.occupied);
  EXPECT_EQ(PixelAt(image_, view, {7.75, 1.25}), config_.palette.background);
}

TEST_F(RendererTest, DrawsPlannerDebugElements) {
  frame_.has_planner_debug = true;
  GapRecord gap;
  gap.sides = {.left_W = {3.0, 6.0}, .right_W = {6.0, 3.0}};
  gap.label = "swept";
  gap.feasibility = GapFeasibility::kInfeasible;
  gap.propagated.push_back({.left_W = {3.2, 6.2}, .right_W = {6.2, 3.2}});
  frame_.planner.gaps.push_back(gap);
  frame_.planner.selected_W = {{3.0, 3.0}, {3.0, 1.0}};
  frame_.planner.candidates.push_back({.path_W = {{2.0, 3.0}, {0.5, 3.0}}});
  Renderer renderer(config_, map_);
  renderer.DrawFrame(frame_, &image_);
  const ViewTransform view = renderer.MapView();
  EXPECT_EQ(PixelAt(image_, view, gap.sides.left_W), config_.palette.gap_infeasible);
  EXPECT_EQ(PixelAt(image_, view, gap.sides.right_W), config_.palette.gap_infeasible);
  // Arc mid point: bearing 45 degrees from the robot, range 3.
  const Point2 mid = frame_.robot.p_W + 3.0 * Point2(std::sqrt(0.5), std::sqrt(0.5));
  EXPECT_EQ(PixelAt(image_, view, mid), config_.palette.gap_infeasible);
  EXPECT_EQ(PixelAt(image_, view, {3.0, 2.0}), config_.palette.selected);
  // A dashed line: along the candidate some pixels are candidate colour, some background.
  int on = 0;
  int off = 0;
  for (double x = 0.6; x < 1.9; x += 0.01) {
    const Rgba8 c = PixelAt(image_, view, {x, 3.0});
    on += c == config_.palette.candidate;
    off += c == config_.palette.background;
  }
  EXPECT_GT(on, 10);
  EXPECT_GT(off, 10);
}

TEST_F(RendererTest, FollowViewKeepsTheRobotAtTheCentre) {
  config_.view = ViewMode::kFollowRobot;
  config_.follow_window = 4.0;
  Renderer renderer(config_, map_);
  renderer.DrawFrame(frame_, &image_);
  // 4 m across 800 px: 200 px/m; 0.15 m behind the centre is 30 px left of it.
  EXPECT_DOUBLE_EQ(renderer.FrameView(frame_).scale(), 200.0);
  EXPECT_EQ(image_.At(370, 400), config_.palette.robot);
}

TEST_F(RendererTest, FollowViewDrawsWallsAtTheirPixels) {
  config_.view = ViewMode::kFollowRobot;
  config_.follow_window = 8.0;
  frame_.robot.p_W = {5.0, 6.0};
  Renderer renderer(config_, map_);
  renderer.DrawFrame(frame_, &image_);
  const ViewTransform view = renderer.FrameView(frame_);
  EXPECT_EQ(PixelAt(image_, view, {6.0, 8.0}), config_.palette.wall);
  EXPECT_EQ(PixelAt(image_, view, {6.0, 8.3}), config_.palette.background);
}

TEST_F(RendererTest, LegendAddsPixelsInTheTopRightCorner) {
  Renderer plain(config_, map_);
  plain.DrawFrame(frame_, &image_);
  config_.legend = true;
  Renderer with_legend(config_, map_);
  Image legend_image;
  with_legend.DrawFrame(frame_, &legend_image);
  int differing = 0;
  for (int y = 40; y < 200; ++y) {
    for (int x = 600; x < 800; ++x) differing += image_.At(x, y) != legend_image.At(x, y);
  }
  EXPECT_GT(differing, 500);
}

TEST_F(RendererTest, SameFrameGivesIdenticalImages) {
  Renderer renderer(config_, map_);
  Image second;
  renderer.DrawFrame(frame_, &image_);
  renderer.DrawFrame(frame_, &second);
  EXPECT_EQ(image_.rgba, second.rgba);
}

TEST_F(RendererTest, SummaryMarksCollisionsStartAndPath) {
  EpisodeRecord episode;
  episode.map = map_;
  episode.start_W = {1.0, 1.0};
  episode.goal_W = {9.0, 1.0};
  episode.robot_track.points = {{0.0, {1.0, 1.0}}, {5.0, {5.0, 1.0}}, {10.0, {9.0, 1.0}}};
  episode.pedestrian_tracks.push_back({.id = 1, .points = {{0.0, {2.0, 6.0}}, {10.0, {8.0, 6.0}}}});
  episode.collisions.push_back({.time = 6.0, .p_W = {6.0, 4.0}});
  episode.outcome = "collision";
  Renderer renderer(config_, map_);
  renderer.DrawSummary(episode, &image_);
  const ViewTransform view = renderer.MapView();
  EXPECT_EQ(PixelAt(image_, view, {6.0, 4.0}), config_.palette.collision);
  EXPECT_EQ(PixelAt(image_, view, {1.0, 1.0}), config_.palette.start);
  // Path colour by time: early and late parts differ, neither is background.
  const Rgba8 early = PixelAt(image_, view, {2.5, 1.0});
  const Rgba8 late = PixelAt(image_, view, {7.5, 1.0});
  EXPECT_NE(early, config_.palette.background);
  EXPECT_NE(late, config_.palette.background);
  EXPECT_NE(early, late);
  // The 1 px pedestrian track is drawn faded: a blend, neither background nor pedestrian colour.
  // It may land on either row next to y = 6, so look at a 3-pixel column.
  const Eigen::Vector2i ij = view.WorldToPixelIndex({5.0, 6.0});
  int faded = 0;
  for (int dy = -1; dy <= 1; ++dy) {
    const Rgba8 c = image_.At(ij.x(), ij.y() + dy);
    faded += c != config_.palette.background && c != config_.palette.pedestrian;
  }
  EXPECT_GE(faded, 1);
}

TEST(RendererConfigTest, RejectsEmptyMapExtent) {
  MapRecord map;
  map.max_W = map.min_W;
  EXPECT_THROW(Renderer(RenderConfig{}, map), std::invalid_argument);
}

}  // namespace
}  // namespace dgap::render
