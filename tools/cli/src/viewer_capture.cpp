// SPDX-License-Identifier: MIT
#include "dgap/tools/viewer_capture.hpp"

namespace dgap::tools {

ViewerCapture::ViewerCapture(const sim::StaticMap& map, const sim::Scenario& scenario,
                             const sim::SimConfig& sim_config, const EpisodeConfig& config,
                             double frame_rate)
    : writer_(MakeMapRecord(map), frame_rate),
      recorder_(map, scenario, sim_config, config, frame_rate,
                [this](const render::FrameRecord& frame, std::int64_t) { writer_.Add(frame); }) {}

std::string ViewerCapture::Finish(const EpisodeResult& result, const nlohmann::json& record) {
  recorder_.Finish(result);
  return viewer::CompressViewerData(writer_.Finish(recorder_.episode(), record));
}

EpisodeResult RunViewedEpisode(const sim::StaticMap& map, const sim::Scenario& scenario,
                               const sim::SimConfig& sim_config, const EpisodeConfig& config,
                               Controller& controller, double frame_rate,
                               const std::function<nlohmann::json(const EpisodeResult&)>& record_of,
                               std::string* data) {
  ViewerCapture capture(map, scenario, sim_config, config, frame_rate);
  const EpisodeResult result =
      RunEpisode(map, scenario, sim_config, config, controller, capture.Observer(controller));
  *data = capture.Finish(result, record_of(result));
  return result;
}

}  // namespace dgap::tools
