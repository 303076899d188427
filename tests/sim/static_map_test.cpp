// SPDX-License-Identifier: MIT
// Our YAML world format (strict loading, rasterisation) and the StaticMap free-space queries.

#include "dgap/sim/static_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "dgap/sim/input_error.hpp"
#include "support/test_paths.hpp"

namespace dgap::sim {
namespace {

std::string WriteWorld(const std::string& test, const std::string& yaml) {
  const std::string path = test::TempDir(test) + "/world.yaml";
  std::ofstream(path) << yaml;
  return path;
}

InputError CatchInputError(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError";
  return InputError("", 0, "", "none");
}

constexpr const char* kAllShapes = R"(name: shapes
bounds: {min: [0, 0], max: [10, 5]}
resolution: 0.1
walls:
  - segment: [[1, 1], [1, 4]]
  - polyline: [[2, 1], [3, 1], [3, 2]]
  - polyline: [[5, 1], [6, 1], [5.5, 2]]
    closed: true
  - rect: {min: [7, 1], max: [8, 3]}
  - polygon: [[8.5, 3.5], [9.5, 3.5], [9.8, 4.2], [9, 4.8], [8.4, 4.2]]
free_hints: [[0.5, 0.5], [4, 4]]
)";

TEST(StaticMapTest, LoadsEveryShapeKind) {
  const StaticMap map = LoadWorld(WriteWorld("all_shapes", kAllShapes));
  EXPECT_EQ(map.name, "shapes");
  EXPECT_EQ(map.min, Eigen::Vector2d(0, 0));
  EXPECT_EQ(map.max, Eigen::Vector2d(10, 5));
  EXPECT_EQ(map.walls.size(), 1u + 2u + 3u + 4u + 5u);
  EXPECT_EQ(map.grid.width, 100);
  EXPECT_EQ(map.grid.height, 50);
  ASSERT_EQ(map.free_hints.size(), 2u);
  EXPECT_EQ(map.free_hints[1], Eigen::Vector2d(4, 4));
  const OccupancyGrid& g = map.grid;
  // Zero-thickness segment: the cells it crosses.
  EXPECT_TRUE(g.Occupied(g.CellX(1.0), g.CellY(2.5)));
  EXPECT_FALSE(g.Occupied(g.CellX(1.25), g.CellY(2.5)));
  // Filled rect and polygon interiors; the closed polyline's interior stays free.
  EXPECT_TRUE(g.Occupied(g.CellX(7.5), g.CellY(2.0)));
  EXPECT_TRUE(g.Occupied(g.CellX(9.1), g.CellY(4.1)));
  EXPECT_FALSE(g.Occupied(g.CellX(5.5), g.CellY(1.4)));
  EXPECT_FALSE(map.IsFree({7.5, 2.0}, 0.0));
  EXPECT_TRUE(map.IsFree({5.5, 1.4}, 0.1));
  EXPECT_FALSE(map.IsFree({5.5, 1.4}, 0.5));
  EXPECT_NEAR(map.WallDistance({7.5, 2.0}), 0.5, 1e-12);
  EXPECT_NEAR(map.WallDistance({0.5, 2.0}), 0.5, 1e-12);
  EXPECT_EQ(map.NearestWallPoint({0.5, 2.0}), Eigen::Vector2d(1.0, 2.0));
  EXPECT_FALSE(map.IsFree({-0.1, 2.0}, 0.0));  // outside the extent
  EXPECT_FALSE(map.SegmentClear({0.5, 2.0}, {1.5, 2.0}, 0.0));
  EXPECT_TRUE(map.SegmentClear({0.5, 0.5}, {0.5, 4.5}, 0.3));
  EXPECT_FALSE(map.SegmentClear({0.5, 0.5}, {0.5, 4.5}, 0.6));
}

TEST(StaticMapTest, ShapeEdgeAlignedWithCellsFillsOnlyItsInterior) {
  const StaticMap map = LoadWorld(WriteWorld("aligned", R"(
bounds: {min: [0, 0], max: [2, 2]}
resolution: 0.5
walls:
  - rect: {min: [0.5, 0.5], max: [1.5, 1.5]}
)"));
  EXPECT_EQ(map.name, "world");  // file stem when `name` is absent
  int occupied = 0;
  for (std::uint8_t c : map.grid.cells) occupied += c;
  EXPECT_GE(occupied, 4);
  EXPECT_TRUE(map.grid.Occupied(1, 1));
  EXPECT_FALSE(map.grid.Occupied(0, 0));
  EXPECT_FALSE(map.IsFree({1.0, 1.0}, 0.0));
  EXPECT_TRUE(map.IsFree({0.25, 0.25}, 0.1));
}

struct BadWorld {
  const char* label;
  std::string yaml;
  int line;
  std::string key;
  std::string says;
};

TEST(StaticMapTest, RejectsBadInputNamingFileLineAndKey) {
  const std::string head = "bounds: {min: [0, 0], max: [10, 5]}\nwalls:\n";  // walls on line 2
  const std::vector<BadWorld> cases = {
      {"unknown top key", "bounds: {min: [0, 0], max: [10, 5]}\nwals: []\nwalls: []\n", 2, "wals",
       "unknown key"},
      {"unknown wall key", head + "  - segment: [[1, 1], [2, 2]]\n    thickness: 0.1\n", 4,
       "walls[0].thickness", "unknown key"},
      {"closed on a rect", head + "  - rect: {min: [1, 1], max: [2, 2]}\n    closed: true\n", 4,
       "walls[0].closed", "unknown key"},
      {"unknown bounds key", "bounds: {min: [0, 0], max: [1, 1], max_z: 3}\nwalls: []\n", 1,
       "bounds.max_z", "unknown key"},
      {"wrong type resolution", "resolution: fine\n" + head, 1, "resolution", "expected a number"},
      {"wrong type point", head + "  - segment: [[1, 1], [2, b]]\n", 3, "walls[0].segment[1][1]",
       "expected a number"},
      {"nan", head + "  - segment: [[1, 1], [.nan, 2]]\n", 3, "walls[0].segment[1][0]", "finite"},
      {"infinite bound", "bounds: {min: [0, 0], max: [.inf, 5]}\nwalls: []\n", 1, "bounds.max[0]",
       "finite"},
      {"walls not a list", "bounds: {min: [0, 0], max: [10, 5]}\nwalls: {rect: 1}\n", 2, "walls",
       "expected a list"},
      {"missing bounds", "walls: []\n", 1, "", "bounds"},
      {"bounds inverted", "bounds: {min: [0, 0], max: [-1, 5]}\nwalls: []\n", 1, "bounds.max",
       "must exceed"},
      {"no shape", head + "  - closed: true\n", 3, "walls[0]", "needs one of"},
      {"two shapes", head + "  - segment: [[1, 1], [2, 2]]\n    rect: {min: [1, 1], max: [2, 2]}\n",
       4, "walls[0].rect", "exactly one shape"},
      {"zero-length segment", head + "  - segment: [[1, 1], [1, 1]]\n", 3, "walls[0].segment[1]",
       "zero-length"},
      {"segment with 3 points", head + "  - segment: [[1, 1], [1, 2], [2, 2]]\n", 3,
       "walls[0].segment", "exactly two points"},
      {"repeated polyline point", head + "  - polyline: [[1, 1], [2, 1], [2, 1]]\n", 3,
       "walls[0].polyline[2]", "zero-length"},
      {"closed polyline of 2", head + "  - polyline: [[1, 1], [2, 1]]\n    closed: true\n", 3,
       "walls[0].polyline", "at least 3"},
      {"rect min >= max", head + "  - rect: {min: [3, 1], max: [3, 2]}\n", 3, "walls[0].rect.max",
       "must exceed"},
      {"rect missing max", head + "  - rect: {min: [3, 1]}\n", 3, "walls[0].rect", "missing"},
      {"polygon of 2", head + "  - polygon: [[1, 1], [2, 2]]\n", 3, "walls[0].polygon",
       "at least 3"},
      {"flat polygon", head + "  - polygon: [[1, 1], [2, 2], [3, 3]]\n", 3, "walls[0].polygon",
       "zero area"},
      {"bow-tie polygon", head + "  - polygon: [[1, 1], [4, 1], [1, 3], [2, 3]]\n", 3,
       "walls[0].polygon", "self-intersecting"},
      {"outside bounds", head + "  - segment: [[1, 1],\n      [11, 1]]\n", 4, "walls[0].segment[1]",
       "outside bounds"},
      {"hint in a rect",
       head + "  - rect: {min: [1, 1], max: [3, 3]}\nfree_hints:\n  - [5, 4]\n  - [2, 2]\n", 6,
       "free_hints[1]", "not in free space"},
      {"hint outside", head + "  []\nfree_hints: [[20, 1]]\n", 4, "free_hints[0]",
       "outside bounds"},
      {"bad resolution", "resolution: 0\n" + head + "  []\n", 1, "resolution", "> 0"},
      {"absurd resolution", "resolution: 0.00001\n" + head + "  []\n", 1, "resolution", "too fine"},
  };
  for (const BadWorld& c : cases) {
    SCOPED_TRACE(c.label);
    const std::string path = WriteWorld("bad_world", c.yaml);
    const InputError e = CatchInputError([&] { LoadWorld(path); });
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), c.line);
    EXPECT_EQ(e.key(), c.key);
    const std::string what = e.what();
    EXPECT_NE(what.find(c.says), std::string::npos) << what;
    EXPECT_EQ(what.rfind(path + ":" + std::to_string(c.line), 0), 0u) << what;
  }
}

TEST(StaticMapTest, RejectsMissingAndMalformedFiles) {
  const std::string missing = test::TempDir("missing_world") + "/nope.yaml";
  EXPECT_EQ(CatchInputError([&] { LoadWorld(missing); }).file(), missing);
  const std::string path = WriteWorld("malformed_world", "bounds: {min: [0, 0]\nwalls: [\n");
  const InputError e = CatchInputError([&] { LoadWorld(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_NE(std::string(e.what()).find("malformed YAML"), std::string::npos);
}

// ---- queries against brute force ----

double BruteDistance(const StaticMap& map, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : map.walls) {
    const Eigen::Vector2d ab = s.b - s.a;
    const double t = std::clamp((p - s.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (s.a + t * ab)).norm());
  }
  return best;
}

/// Segment-to-segment distance by dense sampling of a→b (independent of the library's formula).
double SampledDistance(const StaticMap& map, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const int n = 400;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) best = std::min(best, BruteDistance(map, a + (b - a) * i / n));
  return best;
}

StaticMap RandomWorld(std::mt19937& rng) {
  std::uniform_real_distribution<double> x(0.0, 20.0);
  std::uniform_real_distribution<double> y(0.0, 12.0);
  std::uniform_real_distribution<double> len(-2.0, 2.0);
  std::string yaml = "bounds: {min: [0, 0], max: [20, 12]}\nresolution: 0.1\nwalls:\n";
  for (int i = 0; i < 60; ++i) {
    const double x0 = x(rng);
    const double y0 = y(rng);
    const double x1 = std::clamp(x0 + len(rng), 0.0, 20.0);
    const double y1 = std::clamp(y0 + len(rng), 0.0, 12.0);
    yaml += "  - segment: [[" + std::to_string(x0) + ", " + std::to_string(y0) + "], [" +
            std::to_string(x1) + ", " + std::to_string(y1) + "]]\n";
  }
  yaml += "  - rect: {min: [8, 4], max: [11, 6]}\n";
  return LoadWorld(WriteWorld("random_world", yaml));
}

TEST(StaticMapTest, QueriesMatchBruteForce) {
  std::mt19937 rng(7);
  const StaticMap map = RandomWorld(rng);
  ASSERT_FALSE(map.index.Empty());
  std::uniform_real_distribution<double> x(-1.0, 21.0);
  std::uniform_real_distribution<double> y(-1.0, 13.0);
  std::uniform_real_distribution<double> c(0.0, 1.0);
  int free_count = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector2d p(x(rng), y(rng));
    const double d = BruteDistance(map, p);
    ASSERT_NEAR(map.WallDistance(p), d, 1e-12);
    ASSERT_NEAR((map.NearestWallPoint(p) - p).norm(), d, 1e-12);
    const double clearance = c(rng);
    const bool inside = p.x() >= 0 && p.y() >= 0 && p.x() <= 20 && p.y() <= 12;
    const bool cell_free = !map.grid.Occupied(map.grid.CellX(p.x()), map.grid.CellY(p.y()));
    const bool expected = inside && cell_free && d >= clearance && d > 0;
    ASSERT_EQ(map.IsFree(p, clearance), expected) << p.transpose() << " c=" << clearance;
    free_count += expected;
  }
  EXPECT_GT(free_count, 300);
  int clear_count = 0;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector2d a(x(rng), y(rng));
    const Eigen::Vector2d b = a + Eigen::Vector2d(c(rng) * 6 - 3, c(rng) * 6 - 3);
    const double clearance = 0.3 * c(rng);
    const double d = SampledDistance(map, a, b);
    // Sampling overestimates the distance by at most half a sample step.
    if (std::abs(d - clearance) < 0.01) continue;
    ASSERT_EQ(map.SegmentClear(a, b, clearance), d > clearance)
        << a.transpose() << " → " << b.transpose();
    clear_count += d > clearance;
  }
  EXPECT_GT(clear_count, 40);
}

TEST(StaticMapTest, QueriesStayCorrectWhenWallsAreEditedAfterLoading) {
  std::mt19937 rng(3);
  StaticMap map = RandomWorld(rng);
  map.walls.push_back({{1.0, 11.0}, {1.0, 11.5}});  // index is now stale
  const Eigen::Vector2d p(1.2, 11.2);
  EXPECT_NEAR(map.WallDistance(p), BruteDistance(map, p), 1e-12);
  EXPECT_FALSE(map.SegmentClear({0.5, 11.2}, {1.5, 11.2}, 0.0));
  map.BuildIndex();
  EXPECT_EQ(map.index.wall_count, map.walls.size());
  EXPECT_NEAR(map.WallDistance(p), BruteDistance(map, p), 1e-12);
}

TEST(StaticMapTest, NoWallsMeansInfiniteDistance) {
  const StaticMap map = LoadWorld(
      WriteWorld("no_walls", "bounds: {min: [0, 0], max: [3, 2]}\nresolution: 0.5\nwalls: []\n"));
  EXPECT_TRUE(std::isinf(map.WallDistance({1, 1})));
  EXPECT_EQ(map.NearestWallPoint({1, 1}), Eigen::Vector2d(1, 1));
  EXPECT_TRUE(map.IsFree({1, 1}, 5.0));
  EXPECT_TRUE(map.SegmentClear({0, 0}, {3, 2}, 5.0));
}

TEST(StaticMapTest, RendersAscii) {
  const StaticMap map = LoadWorld(WriteWorld("ascii", R"(
bounds: {min: [0, 0], max: [4, 3]}
resolution: 0.1
walls:
  - rect: {min: [0.2, 0.2], max: [0.8, 0.8]}
  - segment: [[2.5, 0.5], [2.5, 2.5]]
)"));
  EXPECT_EQ(RenderAscii(map, 1.0),
            "   3.0..#.\n"
            "      ..#.\n"
            "      #.#.\n");
}

}  // namespace
}  // namespace dgap::sim
