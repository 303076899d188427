// SPDX-License-Identifier: MIT
#pragma once

// A figure of a few Experiment 1 trials: a grid of panels, one trial each, with the gap's end
// points at earlier times faded, the inflated gap, the robot's trajectory and its disc, and a
// label per panel. Plain data in (no planner types); drawn with off-screen OpenGL, labels with
// the bitmap font.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "dgap/render/frame_record.hpp"
#include "dgap/render/image.hpp"
#include "dgap/render/render_config.hpp"
#include "dgap/render/view_transform.hpp"

namespace dgap::render {

/// One trial, in the robot frame of the trial's start (the robot starts at the origin).
struct Exp1PanelRecord {
  std::string title;    ///< first label line, e.g. "success"
  std::string caption;  ///< second label line, e.g. "trial 17  t = 1.20 s"
  /// The un-inflated gap ends at increasing times; the last one is the shown instant, earlier
  /// ones are drawn fainter the older they are [m].
  std::vector<GapSides> gap_history;
  std::optional<GapSides> inflated;  ///< inflated gap ends at the shown instant, if any [m]
  Polyline trajectory;               ///< robot positions up to the shown instant [m]
  Point2 robot{0.0, 0.0};            ///< robot centre at the shown instant [m]
  double robot_radius{0.2};          ///< [m]
};

struct Exp1FigureRecord {
  std::string title;                    ///< line above the panels
  std::vector<Exp1PanelRecord> panels;  ///< drawn row by row
};

/// Layout and colours of the figure (pixel sizes [px]).
struct Exp1FigureStyle {
  int columns{3};          ///< panels per row
  int panel_size{360};     ///< side of one square panel
  int margin{24};          ///< free border inside a panel around the fitted content
  int text_scale{2};       ///< bitmap font scale
  double min_extent{1.5};  ///< each panel shows at least [−min_extent, min_extent]² [m]
  Palette palette;         ///< robot, gap, selected (trajectory), text, background colours
};

/// Figure size: columns × rows of panels under one title line [px].
int Exp1FigureWidth(const Exp1FigureStyle& style);
int Exp1FigureHeight(const Exp1FigureStyle& style, int panels);
/// Height of the label strip at the top of every panel [px].
int Exp1LabelHeight(const Exp1FigureStyle& style);
/// Top-left pixel, in the figure, of the drawing area of panel `index` (below its labels).
Eigen::Vector2i Exp1PanelContentOrigin(const Exp1FigureStyle& style, int index);
/// World → pixel mapping of a panel's drawing area, in pixels relative to its content origin
/// (content fitted, aspect kept).
ViewTransform Exp1PanelView(const Exp1FigureStyle& style, const Exp1PanelRecord& panel);

/// Draws the figure into `out` (resized). @throws std::invalid_argument without panels or for a
/// bad style; std::runtime_error when no off-screen GL context can be created.
void DrawExp1Figure(const Exp1FigureRecord& figure, const Exp1FigureStyle& style, Image* out);

}  // namespace dgap::render
