// SPDX-License-Identifier: MIT
#pragma once

// One episode drawn while it runs: the code path shared by `dgap render` and `dgap run --render`.
// Render-free on purpose (no render headers), so callers build without the renderer; the
// implementation lives in render_command.cpp.

#include <ostream>
#include <string>

#include "dgap/sim/scenario.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/sim/world.hpp"
#include "dgap/tools/controller.hpp"
#include "dgap/tools/episode.hpp"

namespace dgap::tools {

/// Which window of the world each frame shows.
enum class RenderView { kWholeMap, kFollowRobot };

/// Where and how an episode is drawn.
struct RenderOptions {
  std::string out_dir;                     ///< output directory (created); frames in out_dir/frames
  double fps{10.0};                        ///< frames per simulated second [Hz]
  bool video{false};                       ///< also encode out_dir/episode.mp4 through ffmpeg
  bool legend{false};                      ///< draw a legend in every frame
  RenderView view{RenderView::kWholeMap};  ///< frame view
  int width{800};                          ///< image width [px]
  int height{0};  ///< image height [px]; 0: the map's aspect (whole-map view) or square (follow)
};

/// Parses `--size W[xH]` ("800", "800x600") into options->width and height (0 when omitted).
/// @throws sim::InputError (key "--size") unless each side is a whole number in [16, 8192].
void ParseImageSize(const std::string& text, RenderOptions* options);

/// The image height of `options` on `map`: options.height when given, else width for the
/// follow view and width × the drawn extent's ratio (MakeMapRecord) for the whole-map view,
/// within [16, 8192].
int ImageHeight(const RenderOptions& options, const sim::StaticMap& map);

/// Runs one episode exactly like RunEpisode (same metrics and trajectory hash) while writing
/// out_dir/frames/frame_NNNNNN.png at options.fps (stale frame_*.png files there are removed
/// first, so a video never mixes two runs), then out_dir/summary.png and, with options.video,
/// out_dir/episode.mp4 when ffmpeg is installed. Progress and the video outcome (including
/// "ffmpeg not found") go to `log`; a missing ffmpeg is not an error.
/// @throws sim::InputError when the output directory cannot be created or the options are bad,
///         or when this build has no renderer.
/// @throws std::runtime_error when no off-screen GL context can be created or a file cannot be
///         written.
EpisodeResult RunRenderedEpisode(const sim::StaticMap& map, const sim::Scenario& scenario,
                                 const sim::SimConfig& sim_config, const EpisodeConfig& config,
                                 Controller& controller, const RenderOptions& options,
                                 std::ostream& log);

}  // namespace dgap::tools
