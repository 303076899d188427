// SPDX-License-Identifier: MIT
#pragma once

// Draws frame records and episode summaries into RGBA images with off-screen OpenGL. The static
// map is compiled once into a GL display list at construction and, for the fit-map view, also
// rendered once into a cached image: fit-map pictures draw only the moving parts over a
// transparent clear (premultiplied alpha) and are composited over that cache on the CPU, which
// is several times cheaper than replaying thousands of wall primitives in llvmpipe. Text is
// blitted last with the built-in bitmap font.
// Not thread-safe; one Renderer owns one GL context.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dgap/render/frame_record.hpp"
#include "dgap/render/image.hpp"
#include "dgap/render/label_layout.hpp"
#include "dgap/render/render_config.hpp"
#include "dgap/render/view_transform.hpp"

namespace dgap::render {

class OffscreenContext;

/// Off-screen renderer for one map.
class Renderer final {
 public:
  /// Validates `config`, creates a width × height GL context and caches `map`.
  /// @throws std::invalid_argument on a bad config or map (empty extent, oversized grid).
  /// @throws std::runtime_error when no off-screen GL context can be created.
  Renderer(const RenderConfig& config, const MapRecord& map);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws one frame: map, global path and goal, laser returns, planner debug (gaps as arcs with
  /// labels, propagated gaps faded, infeasible gaps red and crossed, candidates dashed, selected
  /// trajectory bold, MPC prediction), pedestrians with velocity arrows, the robot with its
  /// heading, the status line (time, speed, status) and the legend if configured.
  /// `out` is resized to width × height; no allocation after the first call for frames of
  /// similar size.
  void DrawFrame(const FrameRecord& frame, Image* out);

  /// Draws the episode summary over the whole map (the map given at construction): pedestrian
  /// tracks thin and faded, the robot path coloured by time, start, goal, collisions as red
  /// crosses, a time colour bar and a text line.
  void DrawSummary(const EpisodeRecord& episode, Image* out);

  /// The world → pixel mapping DrawFrame uses for `frame` (depends on it in kFollowRobot).
  ViewTransform FrameView(const FrameRecord& frame) const;
  /// The world → pixel mapping of DrawSummary (the whole map).
  ViewTransform MapView() const { return map_view_; }

  /// Rows [0, status_line_height()) of every picture hold the status line [px].
  int status_line_height() const;
  /// The render configuration in use.
  const RenderConfig& config() const { return config_; }
  /// Description of the GL backend in use.
  std::string backend_description() const;

 private:
  /// A text item to blit after read-back, at a pixel position (top-left of the first glyph).
  struct TextItem {
    int x;
    int y;
    std::string_view text;
    Rgba8 colour;
  };

  /// How a picture gets its map: composited from background_ (fit-map view only) or drawn.
  enum class Backdrop { kCached, kDrawn };

  void BeginPicture(const ViewTransform& view, Backdrop backdrop);
  void CacheMapViewBackground();
  void DrawPlannerDebug(const FrameRecord& frame, const ViewTransform& view);
  void PlaceGapLabels();
  void DrawRobot(const RobotState& robot, double px);
  void DrawStatusPanel(int status_width);
  void FinishPicture(Backdrop backdrop, Image* out);

  RenderConfig config_;                        // validated settings
  std::unique_ptr<OffscreenContext> context_;  // owns the GL context and its colour buffer
  ViewTransform map_view_;                     // fit-map view
  unsigned int map_list_{0};                   // GL display list of the static map
  unsigned int grid_texture_{0};               // GL texture of the occupancy grid (0: none)
  Image background_;                           // map-view picture of background + map
  Point2 grid_min_W_{0.0, 0.0};                // grid texture corners [m]
  Point2 grid_max_W_{0.0, 0.0};
  std::vector<TextItem> text_;                // scratch: text to blit this picture
  std::vector<TextItem> gap_labels_;          // scratch: gap labels waiting for PlaceGapLabels
  std::vector<LabelRequest> label_requests_;  // scratch: their boxes and priorities
  std::array<char, 256> status_buffer_{};     // scratch: formatted status line
  std::array<char, 32> colour_bar_end_{};     // scratch: colour-bar end label
};

}  // namespace dgap::render
