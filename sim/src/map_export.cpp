// SPDX-License-Identifier: MIT
#include "dgap/sim/map_export.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "dgap/sim/input_error.hpp"

namespace dgap::sim {

namespace {

constexpr double kMaxExportCells = 100'000'000.0;

enum class Contact {
  kNone,
  kInterior,  ///< the segment passes through the box's interior
  kLowEdge,   ///< a piece of it lies along the box's bottom or left edge
  kHighEdge,  ///< a piece of it lies along the box's top or right edge
};

/// How the segment a-b meets the closed box [lo, hi]: Liang–Barsky clipping, then where the
/// clipped piece's midpoint lies. A single touching point is no contact.
Contact Touch(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& lo,
              const Eigen::Vector2d& hi) {
  const Eigen::Vector2d d = b - a;
  // Pixel edges are origin + k·resolution in floating point: a wall drawn on one may sit a few
  // ulps off it, so the box is widened by eps for clipping.
  const double eps = 1e-9 * std::max(1.0, (hi - lo).maxCoeff());
  double t0 = 0.0;
  double t1 = 1.0;
  for (int axis = 0; axis < 2; ++axis) {
    const std::array<double, 2> p{-d[axis], d[axis]};
    const std::array<double, 2> q{a[axis] - (lo[axis] - eps), (hi[axis] + eps) - a[axis]};
    for (int k = 0; k < 2; ++k) {
      if (p[k] == 0.0) {
        if (q[k] < 0.0) return Contact::kNone;
        continue;
      }
      const double t = q[k] / p[k];
      if (p[k] < 0.0) {
        t0 = std::max(t0, t);
      } else {
        t1 = std::min(t1, t);
      }
    }
  }
  if (t0 > t1 || (t1 - t0) * d.norm() <= 4.0 * eps) return Contact::kNone;  // a corner
  const Eigen::Vector2d m = a + 0.5 * (t0 + t1) * d;
  if ((m.array() > lo.array() + eps).all() && (m.array() < hi.array() - eps).all()) {
    return Contact::kInterior;
  }
  return (m.array() <= lo.array() + eps).any() ? Contact::kLowEdge : Contact::kHighEdge;
}

/// Marks the pixels whose interior the segment crosses (only pixels in its bounding box). A
/// segment along pixel edges marks the pixels above / right of it, unless a solid shape already
/// fills a pixel on either side (then it is that shape's edge); on the grid's top / right
/// border, the pixels below / left of it.
void MarkSegment(const Segment& s, const OccupancyGrid& solid, OccupancyGrid* g) {
  const Eigen::Vector2d lo = s.a.cwiseMin(s.b);
  const Eigen::Vector2d hi = s.a.cwiseMax(s.b);
  const int x0 = std::max(0, g->CellX(lo.x()) - 1);
  const int x1 = std::min(g->width - 1, g->CellX(hi.x()) + 1);
  const int y0 = std::max(0, g->CellY(lo.y()) - 1);
  const int y1 = std::min(g->height - 1, g->CellY(hi.y()) + 1);
  const bool horizontal = s.a.y() == s.b.y();
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      const Eigen::Vector2d cell_lo = g->origin + g->resolution * Eigen::Vector2d(ix, iy);
      const Eigen::Vector2d cell_hi = cell_lo + Eigen::Vector2d::Constant(g->resolution);
      const Contact contact = Touch(s.a, s.b, cell_lo, cell_hi);
      bool mark = contact == Contact::kInterior;
      if (contact == Contact::kLowEdge || contact == Contact::kHighEdge) {
        const bool low = contact == Contact::kLowEdge;
        const int nx = horizontal ? ix : ix + (low ? -1 : 1);
        const int ny = horizontal ? iy + (low ? -1 : 1) : iy;
        const bool border = !g->InBounds(nx, ny);
        const bool solid_side = solid.Occupied(ix, iy) || (!border && solid.Occupied(nx, ny));
        mark = !solid_side && (low || border);
      }
      if (mark) g->cells[static_cast<std::size_t>(iy) * g->width + ix] = 1;
    }
  }
}

/// Marks the pixels more than half of whose source cells (by centre) are occupied. Not half:
/// the source grid also marks the cells on both sides of every wall edge, so a tie is a pixel
/// beside a wall, not inside a shape.
void MarkSolid(const OccupancyGrid& source, OccupancyGrid* g) {
  if (source.width == 0 || source.height == 0) return;
  const int w = g->width;
  std::vector<int> occupied(g->cells.size(), 0);
  std::vector<int> total(g->cells.size(), 0);
  for (int sy = 0; sy < source.height; ++sy) {
    for (int sx = 0; sx < source.width; ++sx) {
      const Eigen::Vector2d c = source.CellCenter(sx, sy);
      const int ix = g->CellX(c.x());
      const int iy = g->CellY(c.y());
      if (!g->InBounds(ix, iy)) continue;
      const std::size_t i = static_cast<std::size_t>(iy) * w + ix;
      ++total[i];
      occupied[i] += source.Occupied(sx, sy) ? 1 : 0;
    }
  }
  for (std::size_t i = 0; i < g->cells.size(); ++i) {
    if (2 * occupied[i] > total[i]) g->cells[i] = 1;
  }
}

std::string FormatNumber(double value) {
  char buffer[64];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

}  // namespace

OccupancyGrid RasteriseMap(const StaticMap& map, double resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw InputError("", 0, "--resolution",
                     "must be > 0 [m/pixel], got " + FormatNumber(resolution));
  }
  const Eigen::Vector2d cells = (map.max - map.min) / resolution;
  if (!(cells.x() * cells.y() <= kMaxExportCells)) {
    throw InputError("", 0, "--resolution",
                     FormatNumber(resolution) + " m is too fine for this world: more than " +
                         FormatNumber(kMaxExportCells) + " pixels");
  }
  OccupancyGrid g;
  g.resolution = resolution;
  g.origin = map.min;
  g.width = std::max(1, static_cast<int>(std::ceil(cells.x() - 1e-9)));
  g.height = std::max(1, static_cast<int>(std::ceil(cells.y() - 1e-9)));
  g.cells.assign(static_cast<std::size_t>(g.width) * g.height, 0);
  MarkSolid(map.grid, &g);
  const OccupancyGrid solid = g;
  for (const Segment& s : map.walls) MarkSegment(s, solid, &g);
  return g;
}

void WriteRosMap(const OccupancyGrid& grid, const std::string& yaml_path) {
  namespace fs = std::filesystem;
  const fs::path yaml(yaml_path);
  const fs::path pgm = fs::path(yaml).replace_extension(".pgm");
  {
    std::ofstream out(pgm, std::ios::binary | std::ios::trunc);
    out << "P5\n# dgap worlds export\n" << grid.width << " " << grid.height << "\n255\n";
    std::string row(static_cast<std::size_t>(grid.width), '\0');
    for (int r = 0; r < grid.height; ++r) {
      const int iy = grid.height - 1 - r;  // image row 0 is the top
      for (int ix = 0; ix < grid.width; ++ix) {
        row[static_cast<std::size_t>(ix)] = static_cast<char>(grid.Occupied(ix, iy) ? 0 : 254);
      }
      out.write(row.data(), static_cast<std::streamsize>(row.size()));
    }
    out.close();
    if (!out) throw InputError(pgm.string(), 0, "", "cannot write the map image");
  }
  std::ofstream out(yaml, std::ios::binary | std::ios::trunc);
  out << "image: " << pgm.filename().string() << "\n"
      << "resolution: " << FormatNumber(grid.resolution) << "\n"
      << "origin: [" << FormatNumber(grid.origin.x()) << ", " << FormatNumber(grid.origin.y())
      << ", 0.0]\n"
      << "negate: 0\n"
      << "occupied_thresh: 0.65\n"
      << "free_thresh: 0.196\n";
  out.close();
  if (!out) throw InputError(yaml.string(), 0, "", "cannot write the map YAML");
}

}  // namespace dgap::sim
