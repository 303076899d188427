// SPDX-License-Identifier: MIT
#pragma once

// The data of one episode as the HTML viewer replays it: the scene records (dgap_scene) of every
// frame, quantised to whole centimetres / milliradians and delta-encoded frame to frame (or point
// to point along a polyline), so that consecutive values are small integers that deflate well.
// tools/viewer/web/viewer.js decodes it; the format is described there and in docs/viewer.md.

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dgap/render/frame_record.hpp"

namespace dgap::viewer {

/// Caps that bound the data per frame (a 300 s episode at 10 Hz stays within ~1 MB deflated).
struct ViewerLimits {
  int max_scan_points{180};  ///< laser hits kept per frame, evenly spread [count]
  int max_path_points{40};   ///< points kept per drawn trajectory, evenly spread [count]
  int max_gaps{24};          ///< gaps kept per frame, in the planner's order [count]
  int max_pedestrians{256};  ///< pedestrians kept per frame [count]
};

/// Collects the frames of one episode and writes the viewer's JSON document.
class ViewerDataWriter {
 public:
  /// @param map the static world (walls are kept; the occupancy grid is drawn from walls)
  /// @param frame_rate frames per simulated second of the frames to come [Hz]
  ViewerDataWriter(const render::MapRecord& map, double frame_rate, ViewerLimits limits = {});

  /// Appends one frame (frames arrive in time order, as EpisodeRecorder hands them out).
  void Add(const render::FrameRecord& frame);

  /// The document: map, frames, collisions and outcome of `episode`, and `record` (the episode's
  /// JSON record, or null) under "record" so the viewer shows its metrics.
  nlohmann::json Finish(const render::EpisodeRecord& episode, const nlohmann::json& record) const;

  /// Frames added so far.
  std::size_t frame_count() const { return time_ms_.size(); }

 private:
  struct Previous {  // the last value written of each delta-coded stream
    std::int64_t time_ms{0};
    std::int64_t x{0}, y{0}, heading{0};
    std::vector<std::int64_t> ped_xy;  // per pedestrian index: x, y [cm]
  };

  /// Appends at most limits_.max_path_points points of `path`, the first relative to the robot.
  void AddPolyline(const render::Polyline& path, std::vector<int>* counts,
                   std::vector<std::int64_t>* values) const;
  /// Index of `text` in strings_, appended on first use.
  int StringIndex(const std::string& text);

  ViewerLimits limits_;
  double frame_rate_;
  nlohmann::json map_;
  Previous previous_;
  std::vector<std::int64_t> time_ms_;   // delta [ms]
  std::vector<std::int64_t> robot_;     // per frame dx, dy [cm], dheading [mrad], speed [cm/s]
  std::vector<int> ped_counts_;         // pedestrians per frame
  std::vector<std::int64_t> peds_;      // per pedestrian dx, dy [cm], vx, vy [cm/s], running
  std::vector<int> scan_counts_;        // laser hits per frame
  std::vector<std::int64_t> scan_;      // hit minus previous hit (first: minus robot) [cm]
  std::vector<int> gap_counts_;         // gaps per frame
  std::vector<std::int64_t> gaps_;      // left x, y, right x, y relative to robot [cm], label
  std::vector<int> selected_counts_;    // points of the chosen trajectory per frame
  std::vector<std::int64_t> selected_;  // delta along the path, the first minus robot [cm]
  std::vector<int> mpc_counts_;         // points of the MPC prediction per frame
  std::vector<std::int64_t> mpc_;       // as selected_
  std::vector<int> status_;             // index into strings_ per frame
  std::vector<std::string> strings_;    // gap labels and status texts, first use order
  render::Polyline global_path_W_;      // of the first frame (the plan is made once)
  render::Point2 goal_W_{0.0, 0.0};
  double goal_radius_{0.0};        // [m]
  double robot_radius_{0.0};       // [m]
  double pedestrian_radius_{0.0};  // [m]
};

/// Deflates (zlib) `document` serialised compactly: the bytes `dgap run --viewer-data` writes
/// and the HTML page embeds in base64.
std::string CompressViewerData(const nlohmann::json& document);
/// Inverse of CompressViewerData. @throws std::runtime_error naming `source` when the bytes are
/// not a zlib stream of a JSON document.
nlohmann::json DecompressViewerData(const std::string& bytes, const std::string& source);

}  // namespace dgap::viewer
