// SPDX-License-Identifier: MIT
#include "dgap/render/frame_record.hpp"

#include <algorithm>

namespace dgap::render {

void AppendToTracks(const FrameRecord& frame, EpisodeRecord* episode) {
  episode->robot_track.points.push_back({frame.time, frame.robot.p_W});
  for (const PedestrianState& ped : frame.pedestrians) {
    auto& tracks = episode->pedestrian_tracks;
    // Linear search: tens of pedestrians, and it keeps first-appearance order stable.
    auto it = std::find_if(tracks.begin(), tracks.end(),
                           [&ped](const Track& t) { return t.id == ped.id; });
    if (it == tracks.end()) {
      tracks.push_back(Track{ped.id, {}});
      it = std::prev(tracks.end());
    }
    it->points.push_back({frame.time, ped.p_W});
  }
}

}  // namespace dgap::render
