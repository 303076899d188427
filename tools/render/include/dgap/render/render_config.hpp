// SPDX-License-Identifier: MIT
#pragma once

// Configuration of the renderer: image size, view, colours and the frame rate. Pixel sizes are in
// pixels [px]; everything else is SI.

#include "dgap/render/image.hpp"

namespace dgap::render {

/// How the view window is chosen for DrawFrame (DrawSummary always shows the whole map).
enum class ViewMode {
  kFitMap,       ///< the whole map extent, aspect kept, centred
  kFollowRobot,  ///< a square window of follow_window metres centred on the robot
};

/// Colours of every drawn element. Elements drawn opaque use the colour exactly (no
/// anti-aliasing), so tests can compare pixels with these values.
struct Palette {
  Rgba8 background{255, 255, 255, 255};          ///< empty space
  Rgba8 wall{40, 40, 40, 255};                   ///< wall segments
  Rgba8 occupied{150, 150, 150, 255};            ///< occupied grid cells
  Rgba8 robot{30, 110, 230, 255};                ///< robot disc
  Rgba8 robot_heading{255, 255, 255, 255};       ///< robot heading line
  Rgba8 pedestrian{230, 140, 30, 255};           ///< pedestrian discs
  Rgba8 velocity{120, 60, 0, 255};               ///< pedestrian velocity arrows
  Rgba8 laser_hit{220, 20, 60, 255};             ///< laser returns that hit
  Rgba8 laser_miss{220, 20, 60, 70};             ///< laser rays that hit nothing (faint)
  Rgba8 global_path{0, 160, 0, 255};             ///< global plan
  Rgba8 goal{0, 160, 0, 255};                    ///< goal circle and cross
  Rgba8 gap{0, 170, 170, 255};                   ///< feasible gaps
  Rgba8 gap_infeasible{220, 0, 0, 255};          ///< infeasible gaps and their cross
  Rgba8 candidate{90, 90, 200, 255};             ///< kept candidate trajectories (dashed)
  Rgba8 candidate_rejected{170, 170, 170, 255};  ///< rejected candidates (dashed)
  Rgba8 selected{20, 20, 160, 255};              ///< selected trajectory (bold)
  Rgba8 mpc{200, 0, 200, 255};                   ///< MPC prediction
  Rgba8 text{0, 0, 0, 255};                      ///< status line and legend text
  Rgba8 panel{255, 255, 255, 210};               ///< translucent box behind text
  Rgba8 collision{255, 0, 0, 255};               ///< collision crosses in the summary
  Rgba8 start{0, 120, 0, 255};                   ///< start marker in the summary
};

/// Renderer settings; Validate() is called by the Renderer constructor.
struct RenderConfig {
  int width{800};                    ///< image width [px]
  int height{800};                   ///< image height [px]
  int margin{10};                    ///< free border around the fitted map [px]
  ViewMode view{ViewMode::kFitMap};  ///< view window of DrawFrame
  double follow_window{12.0};        ///< side of the followed window [m] (kFollowRobot)
  bool legend{false};                ///< draw a legend box in the top-right corner
  int text_scale{2};                 ///< bitmap font scale (glyph cell = 6*s × 8*s px)
  double velocity_arrow_time{1.0};   ///< arrow length = velocity × this [s]
  double wall_width{2.0};            ///< wall line width [px]
  double selected_width{4.0};        ///< selected trajectory line width [px]
  double laser_point_size{3.0};      ///< laser dot diameter [px]
  Palette palette;                   ///< colours
};

/// Throws std::invalid_argument listing every violation in `config`, e.g.
/// "render.width must be in [16, 8192] (got 0)".
void Validate(const RenderConfig& config);

}  // namespace dgap::render
