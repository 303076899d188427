// SPDX-License-Identifier: MIT
#include "dgap/viewer/viewer_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace dgap::viewer {
namespace {

using nlohmann::json;

render::FrameRecord FrameAt(double t) {
  render::FrameRecord f;
  f.time = t;
  f.robot.p_W = {1.0 + 0.5 * t, -2.0 + 0.25 * t};
  f.robot.heading = 3.1 - 0.2 * t;  // crosses +π → -π: the delta must stay small
  f.robot.v_W = {0.5, 0.25};
  const bool odd = std::llround(10 * t) % 2 == 1;
  f.pedestrians.push_back(
      {0,
       {4.0 - t, 1.0},
       {-1.0, 0.0},
       0.3,
       odd ? render::PedestrianGait::kRunning : render::PedestrianGait::kWalking});
  f.laser.push_back({{3.0, 0.0}, render::LaserHit::kHit});
  f.laser.push_back({{9.0, 9.0}, render::LaserHit::kNoHit});
  f.has_planner_debug = true;
  f.planner.gaps.push_back(
      {{{2.0, 1.0}, {2.0, -1.0}}, "swept narrow", render::GapFeasibility::kInfeasible, {}});
  f.planner.selected_W = {{1.0, 0.0}, {1.5, 0.5}, {2.0, 1.0}};
  f.status = "following gap";
  return f;
}

/// Prefix sums of every `stride`-th value starting at `offset` of a delta stream.
std::vector<std::int64_t> Undelta(const json& values, std::size_t offset, std::size_t stride) {
  std::vector<std::int64_t> out;
  std::int64_t sum = 0;
  for (std::size_t i = offset; i < values.size(); i += stride) {
    sum += values[i].get<std::int64_t>();
    out.push_back(sum);
  }
  return out;
}

TEST(ViewerDataWriter, DecodesBackToTheFramesInCentimetres) {
  render::MapRecord map;
  map.walls.push_back({{0.0, 0.0}, {10.0, 0.0}});
  ViewerDataWriter writer(map, 10.0);
  for (int k = 0; k < 30; ++k) writer.Add(FrameAt(0.1 * k));
  render::EpisodeRecord episode;
  episode.outcome = "success";
  episode.collisions.push_back({1.5, {1.75, -1.625}});
  const json doc = writer.Finish(episode, {{"planner", "dgap"}});

  EXPECT_EQ(doc["format"], "dgap-viewer");
  EXPECT_EQ(doc["map"]["walls"], json({0, 0, 1000, 0}));
  const json& f = doc["frames"];
  ASSERT_EQ(f["count"], 30);
  const auto t = Undelta(f["t"], 0, 1);
  const auto x = Undelta(f["robot"], 0, 4);
  const auto y = Undelta(f["robot"], 1, 4);
  const auto h = Undelta(f["robot"], 2, 4);
  for (int k = 0; k < 30; ++k) {
    const render::FrameRecord want = FrameAt(0.1 * k);
    EXPECT_EQ(t[k], std::llround(want.time * 1e3));
    EXPECT_EQ(x[k], std::llround(want.robot.p_W.x() * 100));
    EXPECT_EQ(y[k], std::llround(want.robot.p_W.y() * 100));
    // The heading is unwrapped: equal to the true one modulo 2π within a milliradian.
    EXPECT_NEAR(std::remainder(h[k] / 1e3 - want.robot.heading, 2 * M_PI), 0.0, 1.5e-3);
    if (k > 0) EXPECT_LE(std::abs(f["robot"][4 * k + 2].get<int>()), 200);
  }
  // Pedestrian 0 moves 10 cm left per frame: after the first frame its deltas are -10, 0; it
  // runs in odd frames.
  EXPECT_EQ(f["peds"][5], -10);
  EXPECT_EQ(f["peds"][6], 0);
  EXPECT_EQ(f["peds"][4], 0);
  EXPECT_EQ(f["peds"][9], 1);
  // The no-hit laser ray is left out; the hit is stored relative to the robot.
  EXPECT_EQ(f["scan_counts"][0], 1);
  EXPECT_EQ(f["scan"][0], 300 - 100);
  // The gap's label and infeasibility: 2 × string index + 1.
  const int code = f["gaps"][4];
  EXPECT_EQ(code % 2, 1);
  EXPECT_EQ(doc["strings"][code / 2], "swept narrow");
  EXPECT_EQ(f["selected_counts"][0], 3);
  EXPECT_EQ(doc["collisions"][0]["p"], json({175, -163}));
  EXPECT_EQ(doc["record"]["planner"], "dgap");
}

TEST(ViewerDataWriter, CapsTheScanAndThePaths) {
  ViewerLimits limits;
  limits.max_scan_points = 10;
  limits.max_path_points = 5;
  ViewerDataWriter writer(render::MapRecord{}, 10.0, limits);
  render::FrameRecord f = FrameAt(0.0);
  f.laser.assign(500, {{1.0, 1.0}, render::LaserHit::kHit});
  f.planner.selected_W.assign(100, {0.0, 0.0});
  writer.Add(f);
  const json doc = writer.Finish({}, nullptr);
  EXPECT_EQ(doc["frames"]["scan_counts"][0], 10);
  EXPECT_EQ(doc["frames"]["scan"].size(), 20u);
  EXPECT_EQ(doc["frames"]["selected_counts"][0], 5);
}

TEST(CompressViewerData, RoundTripsAndRefusesOtherBytes) {
  ViewerDataWriter writer(render::MapRecord{}, 10.0);
  writer.Add(FrameAt(0.0));
  const json doc = writer.Finish({}, nullptr);
  const std::string bytes = CompressViewerData(doc);
  EXPECT_LT(bytes.size(), doc.dump().size());
  EXPECT_EQ(DecompressViewerData(bytes, "x.viewer"), doc);
  EXPECT_THROW(DecompressViewerData("not zlib", "x.viewer"), std::runtime_error);
  EXPECT_THROW(DecompressViewerData(CompressViewerData({{"format", "other"}}), "x.viewer"),
               std::runtime_error);
  json old = doc;
  old["version"] = 1;
  EXPECT_THROW(DecompressViewerData(CompressViewerData(old), "x.viewer"), std::runtime_error);
}

}  // namespace
}  // namespace dgap::viewer
