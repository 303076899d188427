// SPDX-License-Identifier: MIT
// Fixed-function OpenGL (GL 1.x) drawing in painter's order: no depth buffer, no anti-aliasing, so
// opaque elements keep their palette colour exactly. World elements are drawn with a world-space
// glOrtho; panels and legend swatches with a pixel-space one; text is blitted into the image after
// read-back with the built-in bitmap font.
#include "dgap/render/renderer.hpp"

// glBlendFuncSeparate is GL 1.4: its prototype comes from glext.h.
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>

#include "dgap/render/bitmap_font.hpp"
#include "dgap/render/gl_context.hpp"

namespace dgap::render {
namespace {

constexpr int kDiscSegments = 24;
constexpr double kArcStep = 3.0 * std::numbers::pi / 180.0;  // gap arc tessellation [rad]
constexpr int kMaxArcSegments = 120;
constexpr GLushort kDashPattern = 0x0F0F;  // 4 on, 4 off (× stipple factor)
constexpr std::size_t kTextReserve = 128;
// The robot's marker when its body would be drawn with a radius below kRobotMarkerBelow.
constexpr double kRobotMarkerBelow = 8.0;      // [px]
constexpr double kRobotMarkerMinRadius = 4.0;  // smallest body radius drawn [px]
constexpr double kRobotMarkerRing = 11.0;      // ring radius [px]
constexpr double kRobotMarkerTick = 7.0;       // heading tick beyond the ring [px]

struct UnitCircle {
  std::array<double, kDiscSegments + 1> c{};
  std::array<double, kDiscSegments + 1> s{};
  UnitCircle() {
    for (int i = 0; i <= kDiscSegments; ++i) {
      const double a = 2.0 * std::numbers::pi * i / kDiscSegments;
      c[static_cast<std::size_t>(i)] = std::cos(a);
      s[static_cast<std::size_t>(i)] = std::sin(a);
    }
  }
};

const UnitCircle& Circle() {
  static const UnitCircle circle;
  return circle;
}

/// Sets the current colour; `alpha` in [0, 1] scales the palette alpha (fading).
void Colour(Rgba8 c, double alpha = 1.0) {
  glColor4ub(c.r, c.g, c.b, static_cast<GLubyte>(std::lround(c.a * std::clamp(alpha, 0.0, 1.0))));
}

void Vertex(const Point2& p) { glVertex2d(p.x(), p.y()); }

void Disc(const Point2& centre, double radius) {
  const UnitCircle& u = Circle();
  glBegin(GL_TRIANGLE_FAN);
  Vertex(centre);
  for (int i = 0; i <= kDiscSegments; ++i) {
    const auto k = static_cast<std::size_t>(i);
    glVertex2d(centre.x() + radius * u.c[k], centre.y() + radius * u.s[k]);
  }
  glEnd();
}

void CircleOutline(const Point2& centre, double radius) {
  const UnitCircle& u = Circle();
  glBegin(GL_LINE_LOOP);
  for (int i = 0; i < kDiscSegments; ++i) {
    const auto k = static_cast<std::size_t>(i);
    glVertex2d(centre.x() + radius * u.c[k], centre.y() + radius * u.s[k]);
  }
  glEnd();
}

void LineStrip(const Polyline& path) {
  if (path.size() < 2) return;
  glBegin(GL_LINE_STRIP);
  for (const Point2& p : path) Vertex(p);
  glEnd();
}

void Segment(const Point2& a, const Point2& b) {
  glBegin(GL_LINES);
  Vertex(a);
  Vertex(b);
  glEnd();
}

void Cross(const Point2& centre, double half) {
  glBegin(GL_LINES);
  glVertex2d(centre.x() - half, centre.y() - half);
  glVertex2d(centre.x() + half, centre.y() + half);
  glVertex2d(centre.x() - half, centre.y() + half);
  glVertex2d(centre.x() + half, centre.y() - half);
  glEnd();
}

/// Shaft from `from` to `to` plus a two-stroke head of length `head` [m].
void Arrow(const Point2& from, const Point2& to, double head) {
  const Point2 d = to - from;
  const double length = d.norm();
  if (length < 1e-9) return;
  const Point2 u = d / length;
  const Point2 n(-u.y(), u.x());
  const double h = std::min(head, 0.5 * length);
  glBegin(GL_LINES);
  Vertex(from);
  Vertex(to);
  Vertex(to);
  Vertex(to - h * u + 0.5 * h * n);
  Vertex(to);
  Vertex(to - h * u - 0.5 * h * n);
  glEnd();
}

double WrapTwoPi(double a) {
  const double two_pi = 2.0 * std::numbers::pi;
  a = std::fmod(a, two_pi);
  return a < 0.0 ? a + two_pi : a;
}

/// Gap arc around `centre` from the right point's bearing counter-clockwise to the left point's,
/// the radius interpolated linearly from the right range to the left range. Returns the arc's
/// mid point (for the label and the infeasibility cross).
Point2 GapArc(const Point2& centre, const GapSides& sides) {
  const Point2 r = sides.right_W - centre;
  const Point2 l = sides.left_W - centre;
  const double bearing_r = std::atan2(r.y(), r.x());
  const double span = WrapTwoPi(std::atan2(l.y(), l.x()) - bearing_r);
  const double range_r = r.norm();
  const double range_l = l.norm();
  const int n = std::clamp(static_cast<int>(std::ceil(span / kArcStep)), 1, kMaxArcSegments);
  glBegin(GL_LINE_STRIP);
  for (int i = 0; i <= n; ++i) {
    const double f = static_cast<double>(i) / n;
    const double a = bearing_r + f * span;
    const double range = range_r + f * (range_l - range_r);
    glVertex2d(centre.x() + range * std::cos(a), centre.y() + range * std::sin(a));
  }
  glEnd();
  const double a_mid = bearing_r + 0.5 * span;
  const double range_mid = 0.5 * (range_r + range_l);
  return centre + range_mid * Point2(std::cos(a_mid), std::sin(a_mid));
}

/// Colour ramp for time in the summary: deep blue → cyan → green → yellow → red, f in [0, 1].
Rgba8 TimeColour(double f) {
  static constexpr std::array<std::array<double, 3>, 5> kStops = {
      {{20, 40, 150}, {0, 170, 200}, {60, 190, 60}, {240, 200, 0}, {220, 40, 30}}};
  f = std::clamp(f, 0.0, 1.0) * (kStops.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(f), kStops.size() - 2);
  const double t = f - static_cast<double>(i);
  Rgba8 c;
  c.r =
      static_cast<std::uint8_t>(std::lround(kStops[i][0] + t * (kStops[i + 1][0] - kStops[i][0])));
  c.g =
      static_cast<std::uint8_t>(std::lround(kStops[i][1] + t * (kStops[i + 1][1] - kStops[i][1])));
  c.b =
      static_cast<std::uint8_t>(std::lround(kStops[i][2] + t * (kStops[i + 1][2] - kStops[i][2])));
  return c;
}

void PixelRect(double x0, double y0, double x1, double y1) {
  glBegin(GL_QUADS);
  glVertex2d(x0, y0);
  glVertex2d(x1, y0);
  glVertex2d(x1, y1);
  glVertex2d(x0, y1);
  glEnd();
}

void PixelSpace(int width, int height) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, width, height, 0.0, -1.0, 1.0);
}

void ValidateMap(const MapRecord& map) {
  const bool finite = map.min_W.allFinite() && map.max_W.allFinite();
  if (!finite || !(map.max_W.x() > map.min_W.x()) || !(map.max_W.y() > map.min_W.y())) {
    throw std::invalid_argument(
        "render map extent must be finite with max > min (got min (" +
        std::to_string(map.min_W.x()) + ", " + std::to_string(map.min_W.y()) + "), max (" +
        std::to_string(map.max_W.x()) + ", " + std::to_string(map.max_W.y()) + "))");
  }
  const OccupancyRecord& g = map.occupancy;
  if (g.width < 0 || g.height < 0 ||
      g.cells.size() != static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height) ||
      ((g.width > 0) && !(g.resolution > 0.0))) {
    throw std::invalid_argument(
        "render map occupancy grid needs width*height cells and a "
        "resolution > 0 [m]");
  }
}

/// The text snprintf wrote into `buffer` given its return value `n` (truncated output included).
template <std::size_t N>
std::string_view Written(const std::array<char, N>& buffer, int n) {
  return {buffer.data(), static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(N) - 1))};
}

/// out = out + background × (1 − out.alpha): `out` holds premultiplied colour over a transparent
/// clear. Opaque pixels are kept exactly, untouched pixels become the background exactly.
void CompositeOver(const Image& background, Image* out) {
  std::uint8_t* o = out->rgba.data();
  const std::uint8_t* b = background.rgba.data();
  const std::size_t n = out->rgba.size();
  for (std::size_t i = 0; i < n; i += 4) {
    const unsigned a = o[i + 3];
    if (a == 255) continue;
    if (a == 0) {
      std::memcpy(o + i, b + i, 4);
      continue;
    }
    const unsigned k = 255 - a;
    for (std::size_t c = 0; c < 4; ++c) {
      o[i + c] = static_cast<std::uint8_t>(std::min(255u, o[i + c] + (b[i + c] * k + 127) / 255));
    }
  }
}

/// Validates both inputs (throwing std::invalid_argument) and returns the fit-map view.
ViewTransform ValidatedMapView(const RenderConfig& config, const MapRecord& map) {
  Validate(config);
  ValidateMap(map);
  return ViewTransform::FitExtent(map.min_W, map.max_W, config.width, config.height, config.margin);
}

enum class Swatch { kDisc, kLine, kDashed, kBold, kDot, kCross };

struct LegendEntry {
  Swatch swatch;
  Rgba8 colour;
  double alpha;
  std::string_view label;
};

std::array<LegendEntry, 12> FrameLegend(const Palette& p) {
  return {{{Swatch::kDisc, p.robot, 1.0, "robot"},
           {Swatch::kDisc, p.pedestrian, 1.0, "pedestrian"},
           {Swatch::kDot, p.laser_hit, 1.0, "laser return"},
           {Swatch::kLine, p.global_path, 1.0, "global path / goal"},
           {Swatch::kLine, p.gap, 1.0, "gap"},
           {Swatch::kLine, p.gap, 0.35, "propagated gap"},
           {Swatch::kCross, p.gap_infeasible, 1.0, "infeasible gap"},
           {Swatch::kDashed, p.candidate, 1.0, "candidate"},
           {Swatch::kDashed, p.candidate_rejected, 1.0, "rejected candidate"},
           {Swatch::kBold, p.selected, 1.0, "selected trajectory"},
           {Swatch::kLine, p.mpc, 1.0, "MPC prediction"},
           {Swatch::kLine, p.wall, 1.0, "wall"}}};
}

std::array<LegendEntry, 5> SummaryLegend(const Palette& p) {
  return {{{Swatch::kBold, TimeColour(0.5), 1.0, "robot path (time)"},
           {Swatch::kLine, p.pedestrian, 0.4, "pedestrian track"},
           {Swatch::kDisc, p.start, 1.0, "start"},
           {Swatch::kLine, p.goal, 1.0, "goal"},
           {Swatch::kCross, p.collision, 1.0, "collision"}}};
}

}  // namespace

Renderer::Renderer(const RenderConfig& config, const MapRecord& map)
    : config_(config), map_view_(ValidatedMapView(config, map)) {
  context_ = CreateOffscreenContext(config_.width, config_.height);
  text_.reserve(kTextReserve);
  gap_labels_.reserve(kTextReserve);
  label_requests_.reserve(kTextReserve);

  const OccupancyRecord& grid = map.occupancy;
  if (grid.width > 0 && grid.height > 0) {
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    if (grid.width > max_size || grid.height > max_size) {
      throw std::invalid_argument("render map occupancy grid " + std::to_string(grid.width) + "x" +
                                  std::to_string(grid.height) + " exceeds the GL texture limit " +
                                  std::to_string(max_size));
    }
    std::vector<std::uint8_t> texels(grid.cells.size() * 4, 0);
    const Rgba8 occ = config_.palette.occupied;
    for (std::size_t i = 0; i < grid.cells.size(); ++i) {
      if (grid.cells[i] == 0) continue;  // free cells stay transparent
      texels[4 * i] = occ.r;
      texels[4 * i + 1] = occ.g;
      texels[4 * i + 2] = occ.b;
      texels[4 * i + 3] = occ.a;
    }
    glGenTextures(1, &grid_texture_);
    glBindTexture(GL_TEXTURE_2D, grid_texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, grid.width, grid.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 texels.data());
    grid_min_W_ = grid.origin;
    grid_max_W_ = grid.origin + grid.resolution * Point2(grid.width, grid.height);
  }

  // The static map never changes: compile it once; every picture replays the list.
  map_list_ = glGenLists(1);
  glNewList(map_list_, GL_COMPILE);
  if (grid_texture_ != 0) {
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, grid_texture_);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    glTexCoord2d(0.0, 0.0);
    glVertex2d(grid_min_W_.x(), grid_min_W_.y());
    glTexCoord2d(1.0, 0.0);
    glVertex2d(grid_max_W_.x(), grid_min_W_.y());
    glTexCoord2d(1.0, 1.0);
    glVertex2d(grid_max_W_.x(), grid_max_W_.y());
    glTexCoord2d(0.0, 1.0);
    glVertex2d(grid_min_W_.x(), grid_max_W_.y());
    glEnd();
    glDisable(GL_TEXTURE_2D);
  }
  glLineWidth(static_cast<GLfloat>(config_.wall_width));
  Colour(config_.palette.wall);
  glBegin(GL_LINES);
  for (const WallSegment& w : map.walls) {
    Vertex(w.a_W);
    Vertex(w.b_W);
  }
  glEnd();
  glEndList();

  CacheMapViewBackground();

  if (const GLenum err = glGetError(); err != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof(code), "0x%04x", static_cast<unsigned>(err));
    throw std::runtime_error(std::string("OpenGL error ") + code + " while caching the render map");
  }
}

// The display list and texture belong to the context (not shared) and die with it.
Renderer::~Renderer() = default;

std::string Renderer::backend_description() const { return context_->description(); }

int Renderer::status_line_height() const { return (kLineHeight + 4) * config_.text_scale; }

ViewTransform Renderer::FrameView(const FrameRecord& frame) const {
  if (config_.view == ViewMode::kFollowRobot) {
    return ViewTransform::Centred(frame.robot.p_W, config_.follow_window, config_.width,
                                  config_.height);
  }
  return map_view_;
}

void Renderer::BeginPicture(const ViewTransform& view, Backdrop backdrop) {
  context_->MakeCurrent();
  text_.clear();
  glViewport(0, 0, config_.width, config_.height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(view.left(), view.right(), view.bottom(), view.top(), -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  // Colour: ordinary "over"; alpha accumulates coverage. Over an opaque clear this is plain alpha
  // blending; over the transparent clear the buffer ends up premultiplied, ready to composite.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glShadeModel(GL_FLAT);
  if (backdrop == Backdrop::kCached) {
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    return;
  }
  const Rgba8 bg = config_.palette.background;
  glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, bg.a / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glCallList(map_list_);
}

void Renderer::CacheMapViewBackground() {
  BeginPicture(map_view_, Backdrop::kDrawn);
  background_.Resize(config_.width, config_.height);
  context_->ReadPixels(background_.rgba.data());
}

void Renderer::DrawPlannerDebug(const FrameRecord& frame, const ViewTransform& view) {
  const Palette& pal = config_.palette;
  const PlannerDebugRecord& dbg = frame.planner;
  const double px = 1.0 / view.scale();  // one pixel [m]
  const Point2& centre = frame.robot.p_W;

  // Propagated gaps first, so the current ones are drawn over them.
  glLineWidth(1.0f);
  for (const GapRecord& gap : dbg.gaps) {
    const Rgba8 c = gap.feasibility == GapFeasibility::kFeasible ? pal.gap : pal.gap_infeasible;
    const auto n = static_cast<double>(gap.propagated.size());
    for (std::size_t k = 0; k < gap.propagated.size(); ++k) {
      Colour(c, 0.45 * (1.0 - static_cast<double>(k) / n) + 0.1);
      GapArc(centre, gap.propagated[k]);
    }
  }

  glEnable(GL_LINE_STIPPLE);
  glLineStipple(2, kDashPattern);
  glLineWidth(1.5f);
  for (const CandidateTrajectory& cand : dbg.candidates) {
    Colour(cand.status == CandidateStatus::kKept ? pal.candidate : pal.candidate_rejected);
    LineStrip(cand.path_W);
  }
  glDisable(GL_LINE_STIPPLE);

  glLineWidth(static_cast<GLfloat>(config_.selected_width));
  Colour(pal.selected);
  LineStrip(dbg.selected_W);

  glLineWidth(2.0f);
  Colour(pal.mpc);
  LineStrip(dbg.mpc_prediction_W);
  glPointSize(4.0f);
  glBegin(GL_POINTS);
  for (const Point2& p : dbg.mpc_prediction_W) Vertex(p);
  glEnd();

  for (const GapRecord& gap : dbg.gaps) {
    const bool feasible = gap.feasibility == GapFeasibility::kFeasible;
    const Rgba8 c = feasible ? pal.gap : pal.gap_infeasible;
    Colour(c);
    glLineWidth(2.5f);
    const Point2 mid = GapArc(centre, gap.sides);
    Disc(gap.sides.left_W, 3.5 * px);
    Disc(gap.sides.right_W, 3.5 * px);
    if (!feasible) {
      glLineWidth(3.0f);
      Cross(mid, 6.0 * px);
    }
    if (!gap.label.empty()) {
      // Placed later, without overlaps: feasible gaps first, then the nearer ones.
      gap_labels_.push_back({0, 0, gap.label, c});
      label_requests_.push_back({view.WorldToPixel(mid), TextWidth(gap.label, config_.text_scale),
                                 kGlyphHeight * config_.text_scale,
                                 (feasible ? 0.0 : 1e6) + (mid - centre).norm()});
    }
  }
}

void Renderer::PlaceGapLabels() {
  const std::array<PixelBox, 1> status_row = {{{0, 0, config_.width, status_line_height()}}};
  const auto placed = PlaceLabels(label_requests_, config_.width, config_.height, status_row);
  for (std::size_t i = 0; i < placed.size(); ++i) {
    if (placed[i])
      text_.push_back({placed[i]->x, placed[i]->y, gap_labels_[i].text, gap_labels_[i].colour});
  }
  gap_labels_.clear();
  label_requests_.clear();
}

void Renderer::DrawRobot(const RobotState& robot, double px) {
  const Palette& pal = config_.palette;
  const Point2 forward(std::cos(robot.heading), std::sin(robot.heading));
  const double radius_px = robot.radius / px;
  if (radius_px < kRobotMarkerBelow) {
    // Too small to see on a whole-map view of a large map: a ring and a heading tick of fixed
    // pixel size around the body.
    glLineWidth(1.5f);
    Colour(pal.wall);
    CircleOutline(robot.p_W, (kRobotMarkerRing + 2.5) * px);
    Colour(pal.robot);
    glLineWidth(3.0f);
    CircleOutline(robot.p_W, kRobotMarkerRing * px);
    Disc(robot.p_W, std::max(radius_px, kRobotMarkerMinRadius) * px);
    Segment(robot.p_W + kRobotMarkerRing * px * forward,
            robot.p_W + (kRobotMarkerRing + kRobotMarkerTick) * px * forward);
    return;
  }
  Colour(pal.robot);
  Disc(robot.p_W, robot.radius);
  glLineWidth(2.0f);
  Colour(pal.robot_heading);
  Segment(robot.p_W, robot.p_W + robot.radius * forward);
}

void Renderer::DrawStatusPanel(int status_width) {
  PixelSpace(config_.width, config_.height);
  Colour(config_.palette.panel);
  PixelRect(0, 0, status_width + 4 * config_.text_scale, status_line_height());
}

void Renderer::FinishPicture(Backdrop backdrop, Image* out) {
  out->Resize(config_.width, config_.height);
  context_->ReadPixels(out->rgba.data());
  if (backdrop == Backdrop::kCached) CompositeOver(background_, out);
  for (const TextItem& t : text_) DrawText(out, t.x, t.y, t.text, t.colour, config_.text_scale);
}

namespace {

/// Draws a legend box below the status line in the top-right corner (pixel space must be set);
/// appends its labels to `text`.
template <std::size_t N, typename TextSink>
void DrawLegend(const std::array<LegendEntry, N>& entries, const RenderConfig& config, int top,
                TextSink&& sink) {
  const int s = config.text_scale;
  const int row = (kLineHeight + 3) * s;
  const int swatch = 12 * s;
  int label_width = 0;
  for (const LegendEntry& e : entries) label_width = std::max(label_width, TextWidth(e.label, s));
  const int box_w = 3 * s + swatch + 3 * s + label_width + 3 * s;
  const int box_h = static_cast<int>(N) * row + 3 * s;
  const int x0 = config.width - box_w - 2 * s;
  const int y0 = top + 2 * s;
  Colour(config.palette.panel);
  PixelRect(x0, y0, x0 + box_w, y0 + box_h);
  for (std::size_t i = 0; i < N; ++i) {
    const LegendEntry& e = entries[i];
    const double cy = y0 + 2 * s + static_cast<double>(i) * row + 0.5 * kGlyphHeight * s;
    const double sx0 = x0 + 3 * s;
    const double sx1 = sx0 + swatch;
    Colour(e.colour, e.alpha);
    switch (e.swatch) {
      case Swatch::kDisc:
        Disc({0.5 * (sx0 + sx1), cy}, 3.0 * s);
        break;
      case Swatch::kDot:
        glPointSize(static_cast<GLfloat>(config.laser_point_size));
        glBegin(GL_POINTS);
        glVertex2d(0.5 * (sx0 + sx1), cy);
        glEnd();
        break;
      case Swatch::kCross:
        glLineWidth(2.0f);
        Cross({0.5 * (sx0 + sx1), cy}, 3.0 * s);
        break;
      case Swatch::kDashed:
        glEnable(GL_LINE_STIPPLE);
        glLineStipple(1, kDashPattern);
        glLineWidth(1.5f);
        Segment({sx0, cy}, {sx1, cy});
        glDisable(GL_LINE_STIPPLE);
        break;
      case Swatch::kBold:
        glLineWidth(static_cast<GLfloat>(config.selected_width));
        Segment({sx0, cy}, {sx1, cy});
        break;
      case Swatch::kLine:
        glLineWidth(2.0f);
        Segment({sx0, cy}, {sx1, cy});
        break;
    }
    sink(static_cast<int>(sx1) + 3 * s, static_cast<int>(y0 + 2 * s + static_cast<double>(i) * row),
         e.label);
  }
}

}  // namespace

void Renderer::DrawFrame(const FrameRecord& frame, Image* out) {
  const ViewTransform view = FrameView(frame);
  const Palette& pal = config_.palette;
  const double px = 1.0 / view.scale();
  const Backdrop backdrop =
      config_.view == ViewMode::kFitMap ? Backdrop::kCached : Backdrop::kDrawn;
  BeginPicture(view, backdrop);

  glLineWidth(2.0f);
  Colour(pal.global_path);
  LineStrip(frame.global_path_W);
  Colour(pal.goal);
  CircleOutline(frame.goal_W, frame.goal_radius);
  Cross(frame.goal_W, 5.0 * px);

  glPointSize(static_cast<GLfloat>(config_.laser_point_size));
  glBegin(GL_POINTS);
  for (const LaserReturn& r : frame.laser) {
    Colour(r.hit == LaserHit::kHit ? pal.laser_hit : pal.laser_miss);
    Vertex(r.p_W);
  }
  glEnd();

  if (frame.has_planner_debug) DrawPlannerDebug(frame, view);

  for (const PedestrianState& ped : frame.pedestrians) {
    Colour(pal.pedestrian);
    Disc(ped.p_W, ped.radius);
  }
  glLineWidth(1.5f);
  Colour(pal.velocity);
  for (const PedestrianState& ped : frame.pedestrians) {
    Arrow(ped.p_W, ped.p_W + config_.velocity_arrow_time * ped.v_W, 6.0 * px);
  }

  DrawRobot(frame.robot, px);

  const int n =
      std::snprintf(status_buffer_.data(), status_buffer_.size(), "t = %.2f s   v = %.2f m/s   %s",
                    frame.time, frame.speed, frame.status.c_str());
  const std::string_view status = Written(status_buffer_, n);
  const int s = config_.text_scale;
  DrawStatusPanel(TextWidth(status, s));
  text_.push_back({2 * s, 2 * s, status, pal.text});
  PlaceGapLabels();
  if (config_.legend) {
    DrawLegend(FrameLegend(pal), config_, status_line_height(),
               [this, &pal](int x, int y, std::string_view label) {
                 text_.push_back({x, y, label, pal.text});
               });
  }
  FinishPicture(backdrop, out);
}

void Renderer::DrawSummary(const EpisodeRecord& episode, Image* out) {
  const ViewTransform& view = map_view_;
  const Palette& pal = config_.palette;
  const double px = 1.0 / view.scale();
  BeginPicture(view, Backdrop::kCached);

  glLineWidth(1.0f);
  Colour(pal.pedestrian, 0.4);
  for (const Track& track : episode.pedestrian_tracks) {
    glBegin(GL_LINE_STRIP);
    for (const TrackPoint& p : track.points) Vertex(p.p_W);
    glEnd();
  }

  const auto& points = episode.robot_track.points;
  const double t0 = points.empty() ? 0.0 : points.front().time;
  const double t1 = points.empty() ? 0.0 : points.back().time;
  const double span = t1 > t0 ? t1 - t0 : 1.0;
  glShadeModel(GL_SMOOTH);
  glLineWidth(3.0f);
  glBegin(GL_LINE_STRIP);
  for (const TrackPoint& p : points) {
    Colour(TimeColour((p.time - t0) / span));
    Vertex(p.p_W);
  }
  glEnd();

  Colour(pal.goal);
  glLineWidth(2.0f);
  CircleOutline(episode.goal_W, episode.goal_radius);
  Cross(episode.goal_W, 5.0 * px);
  Colour(pal.start);
  Disc(episode.start_W, 6.0 * px);
  Colour(pal.collision);
  glLineWidth(3.0f);
  for (const CollisionRecord& c : episode.collisions) Cross(c.p_W, 7.0 * px);

  const int n = std::snprintf(status_buffer_.data(), status_buffer_.size(),
                              "summary   T = %.1f s   collisions = %zu   %s", t1 - t0,
                              episode.collisions.size(), episode.outcome.c_str());
  const std::string_view status = Written(status_buffer_, n);
  const int s = config_.text_scale;
  DrawStatusPanel(TextWidth(status, s));
  text_.push_back({2 * s, 2 * s, status, pal.text});

  // Time colour bar, bottom left: a smooth ramp with its end times.
  const int bar_w = std::min(200 * s / 2, config_.width / 3);
  const int bar_h = 5 * s;
  const int bx = 4 * s;
  const int by = config_.height - bar_h - (kLineHeight + 4) * s;
  Colour(pal.panel);
  PixelRect(bx - 2 * s, by - 2 * s, bx + bar_w + 2 * s, config_.height - s);
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= 16; ++i) {
    Colour(TimeColour(i / 16.0));
    glVertex2d(bx + bar_w * i / 16.0, by);
    glVertex2d(bx + bar_w * i / 16.0, by + bar_h);
  }
  glEnd();
  glShadeModel(GL_FLAT);
  const int m = std::snprintf(colour_bar_end_.data(), colour_bar_end_.size(), "%.1f s", t1 - t0);
  const std::string_view end_label = Written(colour_bar_end_, m);
  text_.push_back({bx, by + bar_h + s, "0 s", pal.text});
  text_.push_back({bx + bar_w - TextWidth(end_label, s), by + bar_h + s, end_label, pal.text});
  if (config_.legend) {
    DrawLegend(SummaryLegend(pal), config_, status_line_height(),
               [this, &pal](int x, int y, std::string_view label) {
                 text_.push_back({x, y, label, pal.text});
               });
  }
  FinishPicture(Backdrop::kCached, out);
}

}  // namespace dgap::render
