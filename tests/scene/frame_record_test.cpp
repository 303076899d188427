// SPDX-License-Identifier: MIT
#include "dgap/render/frame_record.hpp"

#include <gtest/gtest.h>

namespace dgap::render {
namespace {

TEST(FrameRecordTest, AppendToTracksFollowsPedestriansById) {
  EpisodeRecord episode;
  FrameRecord f;
  f.time = 0.0;
  f.pedestrians = {{.id = 7, .p_W = {1.0, 0.0}}, {.id = 3, .p_W = {2.0, 0.0}}};
  AppendToTracks(f, &episode);
  f.time = 0.1;
  f.robot.p_W = {0.5, 0.0};
  f.pedestrians = {{.id = 3, .p_W = {2.1, 0.0}}, {.id = 9, .p_W = {5.0, 0.0}}};
  AppendToTracks(f, &episode);

  ASSERT_EQ(episode.robot_track.points.size(), 2u);
  EXPECT_DOUBLE_EQ(episode.robot_track.points[1].p_W.x(), 0.5);
  ASSERT_EQ(episode.pedestrian_tracks.size(), 3u);
  EXPECT_EQ(episode.pedestrian_tracks[0].id, 7);
  EXPECT_EQ(episode.pedestrian_tracks[0].points.size(), 1u);
  EXPECT_EQ(episode.pedestrian_tracks[1].id, 3);
  ASSERT_EQ(episode.pedestrian_tracks[1].points.size(), 2u);
  EXPECT_DOUBLE_EQ(episode.pedestrian_tracks[1].points[1].time, 0.1);
  EXPECT_EQ(episode.pedestrian_tracks[2].id, 9);
}

}  // namespace
}  // namespace dgap::render
