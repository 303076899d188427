// SPDX-License-Identifier: MIT
#include "dgap/render/exp1_figure.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "dgap/render/png_writer.hpp"
#include "support/test_paths.hpp"

namespace dgap::render {
namespace {

Exp1PanelRecord Panel(const Point2& robot) {
  Exp1PanelRecord p;
  p.title = "success";
  p.caption = "trial 0  t = 1.00 s";
  for (int k = 0; k < 4; ++k) {
    p.gap_history.push_back({{0.5 + 0.1 * k, 0.8}, {0.5 + 0.1 * k, -0.8}});
  }
  p.inflated = GapSides{{0.8, 0.5}, {0.8, -0.5}};
  p.trajectory = {{0.0, 0.0}, 0.5 * robot, robot};
  p.robot = robot;
  p.robot_radius = 0.2;
  return p;
}

/// Pixel of a world point of panel `index`, in the figure.
Eigen::Vector2i FigurePixel(const Exp1FigureStyle& style, const Exp1PanelRecord& panel, int index,
                            const Point2& p) {
  return Exp1PanelContentOrigin(style, index) + Exp1PanelView(style, panel).WorldToPixelIndex(p);
}

TEST(Exp1FigureTest, DrawsTheRobotDiscOfEveryPanelWhereItIs) {
  Exp1FigureRecord figure;
  figure.title = "test figure";
  figure.panels = {Panel({1.2, 0.3}), Panel({0.4, -0.9}), Panel({-0.5, 0.5}), Panel({2.0, 1.0})};
  const Exp1FigureStyle style;
  Image image;
  DrawExp1Figure(figure, style, &image);
  EXPECT_EQ(image.width, 3 * style.panel_size);
  EXPECT_EQ(image.height, Exp1FigureHeight(style, 4));
  for (int k = 0; k < 4; ++k) {
    const Exp1PanelRecord& panel = figure.panels[static_cast<std::size_t>(k)];
    const Eigen::Vector2i px = FigurePixel(style, panel, k, panel.robot);
    EXPECT_EQ(image.At(px.x(), px.y()), style.palette.robot) << "panel " << k;
    // Well outside the disc but inside the panel: not the robot colour.
    const Eigen::Vector2i off = FigurePixel(style, panel, k, panel.robot + Point2(0.0, -0.6));
    EXPECT_NE(image.At(off.x(), off.y()), style.palette.robot) << "panel " << k;
  }
  // The current gap point is opaque in the gap colour.
  const Eigen::Vector2i gap = FigurePixel(style, figure.panels[0], 0, {0.8, 0.8});
  EXPECT_EQ(image.At(gap.x(), gap.y()), style.palette.gap);
  // The title text is drawn in the text colour somewhere in the title strip.
  bool text = false;
  for (int y = 0; y < Exp1PanelContentOrigin(style, 0).y() && !text; ++y) {
    for (int x = 0; x < 200 && !text; ++x) text = image.At(x, y) == style.palette.text;
  }
  EXPECT_TRUE(text);

  const std::string path = test::TempDir("exp1_figure") + "/figure.png";
  WritePng(path, image);
  const Image back = ReadPng(path);
  const Eigen::Vector2i px = FigurePixel(style, figure.panels[0], 0, figure.panels[0].robot);
  EXPECT_EQ(back.At(px.x(), px.y()), style.palette.robot);
}

// Under the title, a legend swatch in each element's colour, above the first panel.
TEST(Exp1FigureTest, LegendShowsEveryElementColourAboveThePanels) {
  Exp1FigureRecord figure;
  figure.title = "legend";
  figure.panels = {Panel({5.0, 5.0})};
  const Exp1FigureStyle style;
  Image image;
  DrawExp1Figure(figure, style, &image);
  const Palette& p = style.palette;
  for (const Rgba8 colour : {p.gap, p.candidate, p.selected, p.robot, p.start}) {
    bool found = false;
    for (int y = 0; y < Exp1FigureHeight(style, 1) - style.panel_size && !found; ++y) {
      for (int x = 0; x < image.width && !found; ++x) found = image.At(x, y) == colour;
    }
    EXPECT_TRUE(found) << int{colour.r} << "," << int{colour.g} << "," << int{colour.b};
  }
}

TEST(Exp1FigureTest, RejectsAnEmptyFigure) {
  Image image;
  EXPECT_THROW(DrawExp1Figure(Exp1FigureRecord{}, Exp1FigureStyle{}, &image),
               std::invalid_argument);
}

}  // namespace
}  // namespace dgap::render
