// SPDX-License-Identifier: MIT
#include "dgap/render/exp1_figure.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "dgap/render/bitmap_font.hpp"
#include "dgap/render/gl_context.hpp"

namespace dgap::render {

namespace {

constexpr int kDiscSegments = 48;
constexpr double kGapPointRadius = 0.05;  ///< drawn size of a gap end point [m]
constexpr double kOldestAlpha = 0.12;     ///< opacity of the oldest gap snapshot [-]
constexpr Rgba8 kSeparator{200, 200, 200, 255};

void Colour(Rgba8 c, double alpha = 1.0) {
  glColor4ub(c.r, c.g, c.b, static_cast<GLubyte>(std::lround(c.a * std::clamp(alpha, 0.0, 1.0))));
}

void Vertex(const Point2& p) { glVertex2d(p.x(), p.y()); }

void Disc(const Point2& centre, double radius) {
  glBegin(GL_TRIANGLE_FAN);
  Vertex(centre);
  for (int i = 0; i <= kDiscSegments; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kDiscSegments;
    glVertex2d(centre.x() + radius * std::cos(a), centre.y() + radius * std::sin(a));
  }
  glEnd();
}

void CircleOutline(const Point2& centre, double radius) {
  glBegin(GL_LINE_LOOP);
  for (int i = 0; i < kDiscSegments; ++i) {
    const double a = 2.0 * std::numbers::pi * i / kDiscSegments;
    glVertex2d(centre.x() + radius * std::cos(a), centre.y() + radius * std::sin(a));
  }
  glEnd();
}

void Segment(const Point2& a, const Point2& b) {
  glBegin(GL_LINES);
  Vertex(a);
  Vertex(b);
  glEnd();
}

void Validate(const Exp1FigureStyle& s) {
  std::string errors;
  auto check = [&](bool ok, const char* what) {
    if (!ok) errors += (errors.empty() ? "" : "; ") + std::string(what);
  };
  check(s.columns >= 1 && s.columns <= 16, "exp1 figure columns must be in [1, 16]");
  check(s.panel_size >= 64 && s.panel_size <= 2048, "exp1 figure panel_size must be in [64, 2048]");
  check(s.margin >= 0 && 2 * s.margin < s.panel_size / 2, "exp1 figure margin too large");
  check(s.text_scale >= 1 && s.text_scale <= 8, "exp1 figure text_scale must be in [1, 8]");
  check(s.min_extent > 0.0, "exp1 figure min_extent must be > 0");
  if (!errors.empty()) throw std::invalid_argument(errors);
}

// Title line, then the legend line.
int TitleHeight(const Exp1FigureStyle& s) { return 2 * (kLineHeight + 6) * s.text_scale; }

// The legend under the title: a swatch in each element's colour, then its name.
void DrawLegend(const Exp1FigureStyle& style, Image* out) {
  const Palette& p = style.palette;
  const std::pair<Rgba8, const char*> entries[] = {
      {p.gap, "gap ends (fainter: earlier)"},
      {p.candidate, "inflated gap"},
      {p.selected, "robot path"},
      {p.robot, "robot"},
      {p.start, "start"},
  };
  const int s = style.text_scale;
  const int y = (kLineHeight + 6) * s + 2 * s;
  const int swatch = kGlyphHeight * s;
  int x = 6;
  for (const auto& [colour, name] : entries) {
    for (int dy = 0; dy < swatch; ++dy) {
      for (int dx = 0; dx < swatch; ++dx) out->Set(x + dx, y + dy, colour);
    }
    x += swatch + 2 * s;
    DrawText(out, x, y, name, p.text, s);
    x += TextWidth(name, s) + 2 * kGlyphAdvance * s;
  }
}

int Rows(const Exp1FigureStyle& s, int panels) { return (panels + s.columns - 1) / s.columns; }

/// Top-left pixel of the whole panel (labels included).
Eigen::Vector2i PanelOrigin(const Exp1FigureStyle& s, int index) {
  return {(index % s.columns) * s.panel_size, TitleHeight(s) + (index / s.columns) * s.panel_size};
}

void DrawGapHistory(const Exp1PanelRecord& panel, const Palette& palette) {
  const auto n = panel.gap_history.size();
  for (std::size_t k = 0; k < n; ++k) {
    const GapSides& g = panel.gap_history[k];
    const bool current = k + 1 == n;
    const double alpha =
        current ? 1.0 : kOldestAlpha + (0.6 - kOldestAlpha) * static_cast<double>(k) / n;
    Colour(palette.gap, alpha);
    glLineWidth(current ? 2.0f : 1.0f);
    Segment(g.left_W, g.right_W);
    Disc(g.left_W, current ? kGapPointRadius : 0.6 * kGapPointRadius);
    Disc(g.right_W, current ? kGapPointRadius : 0.6 * kGapPointRadius);
  }
}

void DrawInflated(const GapSides& g, double robot_radius, const Palette& palette) {
  Colour(palette.candidate);
  glLineWidth(2.0f);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(2, 0x0F0F);
  Segment(g.left_W, g.right_W);
  Segment(Point2::Zero(), g.left_W);
  Segment(Point2::Zero(), g.right_W);
  glDisable(GL_LINE_STIPPLE);
  glLineWidth(1.0f);
  CircleOutline(g.left_W, robot_radius);
  CircleOutline(g.right_W, robot_radius);
}

void DrawPanel(const Exp1PanelRecord& panel, const Exp1FigureStyle& style) {
  const Palette& p = style.palette;
  DrawGapHistory(panel, p);
  if (panel.inflated) DrawInflated(*panel.inflated, panel.robot_radius, p);
  Colour(p.start);
  glLineWidth(2.0f);
  Segment({-0.08, 0.0}, {0.08, 0.0});
  Segment({0.0, -0.08}, {0.0, 0.08});
  if (panel.trajectory.size() >= 2) {
    Colour(p.selected);
    glLineWidth(3.0f);
    glBegin(GL_LINE_STRIP);
    for (const Point2& q : panel.trajectory) Vertex(q);
    glEnd();
  }
  Colour(p.robot);  // opaque and last: its pixels carry the palette colour exactly
  Disc(panel.robot, panel.robot_radius);
}

void DrawSeparators(const Exp1FigureStyle& s, int panels, Image* out) {
  const int rows = Rows(s, panels);
  for (int c = 1; c < s.columns; ++c) {
    for (int y = TitleHeight(s); y < out->height; ++y) out->Set(c * s.panel_size, y, kSeparator);
  }
  for (int r = 0; r < rows; ++r) {
    for (int x = 0; x < out->width; ++x) out->Set(x, TitleHeight(s) + r * s.panel_size, kSeparator);
  }
}

}  // namespace

int Exp1FigureWidth(const Exp1FigureStyle& style) { return style.columns * style.panel_size; }

int Exp1FigureHeight(const Exp1FigureStyle& style, int panels) {
  return TitleHeight(style) + Rows(style, panels) * style.panel_size;
}

int Exp1LabelHeight(const Exp1FigureStyle& style) {
  return 2 * (kLineHeight + 2) * style.text_scale + 6;
}

Eigen::Vector2i Exp1PanelContentOrigin(const Exp1FigureStyle& style, int index) {
  return PanelOrigin(style, index) + Eigen::Vector2i(0, Exp1LabelHeight(style));
}

ViewTransform Exp1PanelView(const Exp1FigureStyle& style, const Exp1PanelRecord& panel) {
  Point2 lo = Point2::Constant(-style.min_extent);
  Point2 hi = Point2::Constant(style.min_extent);
  auto include = [&](const Point2& q, double r) {
    lo = lo.cwiseMin(q - Point2::Constant(r));
    hi = hi.cwiseMax(q + Point2::Constant(r));
  };
  for (const GapSides& g : panel.gap_history) {
    include(g.left_W, kGapPointRadius);
    include(g.right_W, kGapPointRadius);
  }
  if (panel.inflated) {
    include(panel.inflated->left_W, panel.robot_radius);
    include(panel.inflated->right_W, panel.robot_radius);
  }
  for (const Point2& q : panel.trajectory) include(q, 0.0);
  include(panel.robot, panel.robot_radius);
  return ViewTransform::FitExtent(lo, hi, style.panel_size,
                                  style.panel_size - Exp1LabelHeight(style), style.margin);
}

void DrawExp1Figure(const Exp1FigureRecord& figure, const Exp1FigureStyle& style, Image* out) {
  Validate(style);
  if (figure.panels.empty()) throw std::invalid_argument("exp1 figure has no panels");
  const int n = static_cast<int>(figure.panels.size());
  const int width = Exp1FigureWidth(style);
  const int height = Exp1FigureHeight(style, n);
  const std::unique_ptr<OffscreenContext> context = CreateOffscreenContext(width, height);
  const Rgba8 bg = style.palette.background;
  glViewport(0, 0, width, height);
  glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glShadeModel(GL_FLAT);
  const int content_height = style.panel_size - Exp1LabelHeight(style);
  for (int k = 0; k < n; ++k) {
    const Exp1PanelRecord& panel = figure.panels[static_cast<std::size_t>(k)];
    const ViewTransform view = Exp1PanelView(style, panel);
    const Eigen::Vector2i origin = Exp1PanelContentOrigin(style, k);
    // GL windows count rows from the bottom; the read-back image from the top.
    glViewport(origin.x(), height - (origin.y() + content_height), style.panel_size,
               content_height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(view.left(), view.right(), view.bottom(), view.top(), -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    DrawPanel(panel, style);
  }
  if (const GLenum err = glGetError(); err != GL_NO_ERROR) {
    throw std::runtime_error("OpenGL error " + std::to_string(err) + " while drawing exp1 figure");
  }
  out->Resize(width, height);
  context->ReadPixels(out->rgba.data());
  DrawSeparators(style, n, out);
  const int s = style.text_scale;
  const Rgba8 text = style.palette.text;
  DrawText(out, 6, 3 * s, figure.title, text, s);
  DrawLegend(style, out);
  for (int k = 0; k < n; ++k) {
    const Exp1PanelRecord& panel = figure.panels[static_cast<std::size_t>(k)];
    const Eigen::Vector2i o = PanelOrigin(style, k);
    DrawText(out, o.x() + 6, o.y() + 4, panel.title, text, s);
    DrawText(out, o.x() + 6, o.y() + 6 + (kLineHeight + 2) * s, panel.caption, text, s);
  }
}

}  // namespace dgap::render
