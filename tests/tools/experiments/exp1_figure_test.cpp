// SPDX-License-Identifier: MIT
#include "dgap/tools/exp1_figure.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "dgap/sim/input_error.hpp"
#include "support/test_paths.hpp"

#ifdef DGAP_HAVE_RENDER
#include "dgap/render/png_writer.hpp"
#endif

namespace dgap::tools {
namespace {

#ifdef DGAP_HAVE_RENDER

TEST(Exp1FigureCommandTest, OnePanelPerOutcomeClassInClassOrder) {
  Exp1Options o;
  o.trials = 2000;
  const render::Exp1FigureRecord figure = MakeExp1Figure(o);
  ASSERT_EQ(figure.panels.size(), 6u);
  EXPECT_EQ(figure.panels[0].title, "success");
  EXPECT_EQ(figure.panels[1].title, "kinematically_infeasible");
  EXPECT_EQ(figure.panels[2].title, "too_narrow");
  const render::Exp1PanelRecord& success = figure.panels[0];
  EXPECT_TRUE(success.inflated.has_value());
  EXPECT_GE(success.trajectory.size(), 2u);
  EXPECT_EQ(success.robot, success.trajectory.back());
  EXPECT_GE(success.gap_history.size(), 2u);
  EXPECT_FALSE(figure.panels[2].inflated.has_value());  // inflation closed it
}

TEST(Exp1FigureCommandTest, WritesThePngWithTheRobotWhereItIs) {
  Exp1Options o;
  o.trials = 2000;
  const std::string path = test::TempDir("exp1_figure_command") + "/exp1.png";
  std::filesystem::remove(path);
  WriteExp1Figure(o, path);
  ASSERT_TRUE(std::filesystem::exists(path));
  const render::Image image = render::ReadPng(path);
  const render::Exp1FigureStyle style;
  const render::Exp1PanelRecord panel = MakeExp1Figure(o).panels[0];
  const Eigen::Vector2i px = render::Exp1PanelContentOrigin(style, 0) +
                             render::Exp1PanelView(style, panel).WorldToPixelIndex(panel.robot);
  EXPECT_EQ(image.At(px.x(), px.y()), style.palette.robot);
}

#else

TEST(Exp1FigureCommandTest, FigureWithoutTheRendererIsAnInputError) {
  EXPECT_THROW(CheckExp1FigureSupported(), sim::InputError);
  EXPECT_THROW(WriteExp1Figure(Exp1Options{}, "unused.png"), sim::InputError);
}

#endif

}  // namespace
}  // namespace dgap::tools
