// SPDX-License-Identifier: MIT
// Export of worlds as ROS map_server maps: rasterisation rules and the round trip through
// LoadWorld (walls where the vector world has them).

#include "dgap/sim/map_export.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/static_map.hpp"
#include "support/test_paths.hpp"

namespace dgap::sim {
namespace {

StaticMap WorldFromText(const std::string& name, const std::string& text) {
  const std::string path = test::TempDir("map_export_" + name) + "/" + name + ".yaml";
  std::ofstream(path) << text;
  return LoadWorld(path);
}

long Count(const OccupancyGrid& g) { return std::count(g.cells.begin(), g.cells.end(), 1); }

TEST(RasteriseMap, SolidRectOnPixelEdgesKeepsItsExactExtent) {
  const StaticMap map = WorldFromText(
      "rect",
      "bounds: {min: [0, 0], max: [2, 1]}\nwalls:\n  - rect: {min: [0.5, 0.2], max: [1.1, 0.6]}\n");
  const OccupancyGrid g = RasteriseMap(map, 0.1);
  EXPECT_EQ(g.width, 20);
  EXPECT_EQ(g.height, 10);
  EXPECT_EQ(Count(g), 6 * 4);
  EXPECT_TRUE(g.Occupied(5, 2));
  EXPECT_TRUE(g.Occupied(10, 5));
  EXPECT_FALSE(g.Occupied(4, 2));   // left of x = 0.5
  EXPECT_FALSE(g.Occupied(11, 5));  // right of x = 1.1
  EXPECT_FALSE(g.Occupied(7, 6));   // above y = 0.6
}

TEST(RasteriseMap, ThinSegmentMarksThePixelsItCrossesOnly) {
  // A diagonal through pixel corners crosses exactly the diagonal pixels; touching a corner of
  // the off-diagonal ones does not mark them.
  const StaticMap map = WorldFromText(
      "diag",
      "bounds: {min: [0, 0], max: [1, 1]}\nwalls:\n  - segment: [[0.1, 0.1], [0.6, 0.6]]\n");
  const OccupancyGrid g = RasteriseMap(map, 0.1);
  EXPECT_EQ(Count(g), 5);
  for (int i = 1; i <= 5; ++i) EXPECT_TRUE(g.Occupied(i, i)) << i;
  EXPECT_FALSE(g.Occupied(2, 1));
  // Off the pixel grid, a wall is never lost: every pixel it passes through is marked.
  const OccupancyGrid coarse = RasteriseMap(map, 0.3);
  EXPECT_EQ(Count(coarse), 2);  // ends at (0.6, 0.6): only touches pixel (2, 2)'s corner
  EXPECT_TRUE(coarse.Occupied(0, 0));
  EXPECT_TRUE(coarse.Occupied(1, 1));
}

TEST(RasteriseMap, ThinWallAlongPixelEdgesBecomesOnePixelRow) {
  const StaticMap map = WorldFromText(
      "edge",
      "bounds: {min: [0, 0], max: [1, 1]}\nwalls:\n  - segment: [[0.2, 0.5], [0.7, 0.5]]\n");
  const OccupancyGrid g = RasteriseMap(map, 0.1);
  EXPECT_EQ(Count(g), 5);
  for (int ix = 2; ix < 7; ++ix) EXPECT_TRUE(g.Occupied(ix, 5)) << ix;
}

TEST(RasteriseMap, RejectsANonPositiveResolutionNamingTheOption) {
  const StaticMap map = WorldFromText("bad", "bounds: {min: [0, 0], max: [1, 1]}\nwalls: []\n");
  try {
    RasteriseMap(map, 0.0);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--resolution");
  }
}

/// Exports `world` at `resolution`, loads it back and compares it with the vector world on a
/// dense sample grid: free space more than a pixel from any wall stays free, solid
/// interiors stay solid, and every exported wall edge lies within a pixel of a vector wall.
void ExpectRoundTrip(const std::string& world, double resolution) {
  const StaticMap vector_map = LoadWorld(test::SourcePath("worlds/" + world + ".yaml"));
  const std::string yaml = test::TempDir("map_export_rt_" + world) + "/" + world + ".yaml";
  WriteRosMap(RasteriseMap(vector_map, resolution), yaml);
  const StaticMap pixel_map = LoadWorld(yaml);
  EXPECT_EQ(pixel_map.min, vector_map.min);
  EXPECT_GE(pixel_map.max.x(), vector_map.max.x() - 1e-9);
  EXPECT_GE(pixel_map.max.y(), vector_map.max.y() - 1e-9);

  // Our worlds' solid shapes lie on the 0.1 m pixel edges, so they keep their exact extent;
  // only zero-thickness walls gain a pixel of thickness.
  const double margin = 1.01 * resolution;
  int free_checked = 0;
  int solid_checked = 0;
  for (double y = vector_map.min.y() + 0.013; y < vector_map.max.y(); y += 0.071) {
    for (double x = vector_map.min.x() + 0.017; x < vector_map.max.x(); x += 0.071) {
      const Eigen::Vector2d p(x, y);
      const double d = vector_map.WallDistance(p);
      if (d < margin) continue;
      const bool solid =
          vector_map.grid.Occupied(vector_map.grid.CellX(x), vector_map.grid.CellY(y));
      const bool pixel_solid =
          pixel_map.grid.Occupied(pixel_map.grid.CellX(x), pixel_map.grid.CellY(y));
      ASSERT_EQ(pixel_solid, solid) << world << " at (" << x << ", " << y << ")";
      ASSERT_GE(pixel_map.WallDistance(p), d - margin) << world << " at (" << x << ", " << y << ")";
      (solid ? solid_checked : free_checked) += 1;
    }
  }
  EXPECT_GT(free_checked, 10000);
  EXPECT_GT(solid_checked, 100);
  // No wall is lost: every point of a vector wall has an exported wall within a pixel diagonal.
  for (const Segment& s : vector_map.walls) {
    const int n = std::max(1, static_cast<int>((s.b - s.a).norm() / 0.05));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d p = s.a + (s.b - s.a) * (static_cast<double>(k) / n);
      // Edges of overlapping shapes inside a solid have no pixel edge: the pixels are solid.
      bool buried = true;
      for (const Eigen::Vector2d& o : {Eigen::Vector2d(1, 1), Eigen::Vector2d(1, -1),
                                       Eigen::Vector2d(-1, 1), Eigen::Vector2d(-1, -1)}) {
        const Eigen::Vector2d q = p + 0.3 * resolution * o;
        buried = buried &&
                 pixel_map.grid.Occupied(pixel_map.grid.CellX(q.x()), pixel_map.grid.CellY(q.y()));
      }
      if (buried) continue;
      ASSERT_LE(pixel_map.WallDistance(p), std::sqrt(2.0) * resolution + 1e-9)
          << world << ": vector wall point (" << p.x() << ", " << p.y() << ")";
    }
  }
  for (const Segment& s : pixel_map.walls) {
    const int n = std::max(1, static_cast<int>((s.b - s.a).norm() / 0.05));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d p = s.a + (s.b - s.a) * (static_cast<double>(k) / n);
      ASSERT_LE(vector_map.WallDistance(p), std::sqrt(2.0) * resolution + 1e-9)
          << world << ": exported wall point (" << p.x() << ", " << p.y() << ")";
    }
  }
}

TEST(WriteRosMap, HospitalAtATenthOfAMetreHasWallsWhereTheVectorWorldHasThem) {
  ExpectRoundTrip("hospital", 0.1);
}

TEST(WriteRosMap, FactoryAtATenthOfAMetreHasWallsWhereTheVectorWorldHasThem) {
  ExpectRoundTrip("factory", 0.1);
}

}  // namespace
}  // namespace dgap::sim
