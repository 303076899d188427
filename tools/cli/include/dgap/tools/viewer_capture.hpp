// SPDX-License-Identifier: MIT
#pragma once

// `dgap run --html / --viewer-data` and `dgap view`: one episode recorded for the HTML viewer.
// The recorder only reads the world, so the episode (and its trajectory hash) is the same as
// without it.

#include <nlohmann/json.hpp>
#include <string>

#include "dgap/tools/controller.hpp"
#include "dgap/tools/episode.hpp"
#include "dgap/tools/episode_recorder.hpp"
#include "dgap/viewer/viewer_data.hpp"

namespace dgap::tools {

/// Collects the viewer data of one episode from an EpisodeRecorder's frames.
class ViewerCapture {
 public:
  /// @param frame_rate frames per simulated second [Hz], > 0
  ViewerCapture(const sim::StaticMap& map, const sim::Scenario& scenario,
                const sim::SimConfig& sim_config, const EpisodeConfig& config, double frame_rate);

  /// The observer to pass to RunEpisode (see EpisodeRecorder::Observer).
  StepObserver Observer(const Controller& controller) { return recorder_.Observer(controller); }

  /// The compressed viewer document (CompressViewerData) of the finished episode, with its
  /// JSON `record` for the metrics table.
  std::string Finish(const EpisodeResult& result, const nlohmann::json& record);

 private:
  viewer::ViewerDataWriter writer_;
  EpisodeRecorder recorder_;
};

/// Runs one episode like RunEpisode, recording it for the viewer; `record_of` makes the JSON
/// record from the result (it is embedded). Returns the result; `*data` receives the compressed
/// viewer document.
EpisodeResult RunViewedEpisode(const sim::StaticMap& map, const sim::Scenario& scenario,
                               const sim::SimConfig& sim_config, const EpisodeConfig& config,
                               Controller& controller, double frame_rate,
                               const std::function<nlohmann::json(const EpisodeResult&)>& record_of,
                               std::string* data);

}  // namespace dgap::tools
