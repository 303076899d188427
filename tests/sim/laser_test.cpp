// SPDX-License-Identifier: MIT
// Wall index and laser: analytic boxes, brute force, and Box2D's ray cast as the reference.

#include "../../sim/src/laser.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "../../sim/src/box2d_backend.hpp"
#include "dgap/sim/random.hpp"

namespace dgap::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<Segment> Box(double w, double h) {
  const Eigen::Vector2d p00(0, 0), p10(w, 0), p11(w, h), p01(0, h);
  return {{p00, p10}, {p10, p11}, {p11, p01}, {p01, p00}};
}

/// Distance from p (inside) along dir to the walls of [0,w]×[0,h].
double BoxDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& dir, double w, double h) {
  const double tx = dir.x() > 0 ? (w - p.x()) / dir.x() : dir.x() < 0 ? -p.x() / dir.x() : kInf;
  const double ty = dir.y() > 0 ? (h - p.y()) / dir.y() : dir.y() < 0 ? -p.y() / dir.y() : kInf;
  return std::min(tx, ty);
}

std::vector<Segment> RandomSegments(Rng* rng, int n, double size) {
  std::vector<Segment> segments;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d a(rng->Uniform(0, size), rng->Uniform(0, size));
    const double angle = rng->Uniform(0, 2 * std::numbers::pi);
    const double length = rng->Uniform(0.05, 1.5);
    segments.push_back({a, a + length * Eigen::Vector2d(std::cos(angle), std::sin(angle))});
  }
  return segments;
}

double BruteRay(const std::vector<Segment>& walls, const Eigen::Vector2d& o,
                const Eigen::Vector2d& d, double t_max) {
  double best = kInf;
  for (const Segment& s : walls) {
    const double t = RaySegment(o, d, s);
    if (t <= t_max) best = std::min(best, t);
  }
  return best;
}

TEST(LaserTest, BoxRangesMatchAnalyticDistances) {
  const auto walls = Box(10, 8);
  const WallIndex index(walls, {0, 0}, {10, 8}, 0.5);
  LaserConfig config;
  config.range_max = 20.0;
  Laser laser(config, 1);
  LaserScan scan;
  const Eigen::Vector2d origin(3.0, 4.5);
  const double yaw = 0.7;
  laser.Scan(index, {}, origin, yaw, &scan);
  ASSERT_EQ(scan.ranges.size(), 512u);
  EXPECT_DOUBLE_EQ(scan.angle_min, -std::numbers::pi);
  EXPECT_DOUBLE_EQ(scan.angle_increment, 2 * std::numbers::pi / 512);
  EXPECT_EQ(scan.range_max, 20.0);
  for (int i = 0; i < 512; ++i) {
    const double angle = yaw + scan.angle_min + i * scan.angle_increment;
    const double expected =
        BoxDistance(origin, Eigen::Vector2d(std::cos(angle), std::sin(angle)), 10, 8);
    EXPECT_NEAR(scan.ranges[static_cast<std::size_t>(i)], expected, 1e-6 * expected)
        << "beam " << i;
  }
  // Beam 0 looks backwards (bearing −π), beam 128 to the right (−π/2).
  EXPECT_NEAR(
      scan.ranges[0],
      BoxDistance(origin, {std::cos(yaw + std::numbers::pi), std::sin(yaw + std::numbers::pi)}, 10,
                  8),
      1e-9);
}

TEST(LaserTest, FreeRaysReportRangeMax) {
  const auto walls = Box(10, 10);
  const WallIndex index(walls, {0, 0}, {10, 10}, 0.5);
  LaserConfig config;  // 5 m
  Laser laser(config, 1);
  LaserScan scan;
  laser.Scan(index, {}, {5, 5}, 0.0, &scan);
  int free_rays = 0;
  for (const double r : scan.ranges) {
    EXPECT_LE(r, config.range_max);
    free_rays += r == config.range_max ? 1 : 0;
  }
  // From the centre of a 10 m box only the exact axis rays reach a wall (at 5 m).
  EXPECT_GE(free_rays, 508);
}

TEST(LaserTest, SeesPedestrianCircles) {
  const auto walls = Box(10, 10);
  const WallIndex index(walls, {0, 0}, {10, 10}, 0.5);
  Laser laser(LaserConfig{}, 1);
  LaserScan scan;
  const std::vector<Circle> circles{{{7, 5}, 0.3}};
  laser.Scan(index, circles, {5, 5}, 0.0, &scan);
  EXPECT_NEAR(scan.ranges[256], 1.7, 1e-12);  // bearing 0 → straight at the circle
  EXPECT_NEAR(scan.ranges[0], 5.0, 1e-12);    // behind: the wall at exactly 5 m
  // A circle around the origin is not seen (rays start inside it).
  const std::vector<Circle> around{{{5, 5}, 0.3}};
  laser.Scan(index, around, {5, 5}, 0.0, &scan);
  EXPECT_NEAR(scan.ranges[256], 5.0, 1e-12);
}

TEST(LaserTest, NoiseIsSeededAndBounded) {
  const auto walls = Box(6, 6);
  const WallIndex index(walls, {0, 0}, {6, 6}, 0.5);
  LaserConfig config;
  config.noise_stddev = 0.02;
  Laser a(config, 9), b(config, 9), clean(LaserConfig{}, 9);
  LaserScan sa, sb, sc;
  a.Scan(index, {}, {2, 3}, 0.1, &sa);
  b.Scan(index, {}, {2, 3}, 0.1, &sb);
  clean.Scan(index, {}, {2, 3}, 0.1, &sc);
  EXPECT_EQ(sa.ranges, sb.ranges);
  double max_diff = 0.0;
  for (std::size_t i = 0; i < sa.ranges.size(); ++i) {
    max_diff = std::max(max_diff, std::abs(sa.ranges[i] - sc.ranges[i]));
    EXPECT_LE(sa.ranges[i], config.range_max);
    EXPECT_GE(sa.ranges[i], config.range_min);
  }
  EXPECT_GT(max_diff, 0.0);
  EXPECT_LT(max_diff, 0.2);  // 10 σ
}

TEST(WallIndexTest, RayCastMatchesBruteForceOnRandomScenes) {
  Rng rng(2024);
  for (const double cell : {0.25, 0.5, 1.3}) {
    const auto walls = RandomSegments(&rng, 400, 20.0);
    const WallIndex index(walls, {0, 0}, {20, 20}, cell);
    for (int k = 0; k < 4000; ++k) {
      const Eigen::Vector2d o(rng.Uniform(-2, 22), rng.Uniform(-2, 22));  // some start outside
      const double angle = rng.Uniform(0, 2 * std::numbers::pi);
      const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
      const double t_max = rng.Uniform(0.5, 8.0);
      const double expected = BruteRay(walls, o, d, t_max);
      const double got = index.RayCast(o, d, t_max);
      if (std::isinf(expected)) {
        ASSERT_TRUE(std::isinf(got)) << "cell " << cell << " ray " << k;
      } else {
        ASSERT_NEAR(got, expected, 1e-12) << "cell " << cell << " ray " << k;
      }
    }
  }
}

TEST(LaserTest, ScanMatchesBruteForceOnRandomPoses) {
  // The scan culls circles by angular extent; results must equal testing every beam against
  // every segment and circle.
  Rng rng(31);
  const auto walls = RandomSegments(&rng, 300, 20.0);
  const WallIndex index(walls, {0, 0}, {20, 20}, 0.5);
  std::vector<Circle> circles;
  for (int i = 0; i < 40; ++i) {
    circles.push_back({{rng.Uniform(0, 20), rng.Uniform(0, 20)}, rng.Uniform(0.1, 0.4)});
  }
  LaserConfig config;
  Laser laser(config, 1);
  LaserScan scan;
  for (int pose = 0; pose < 200; ++pose) {
    const Eigen::Vector2d o(rng.Uniform(0, 20), rng.Uniform(0, 20));
    const double yaw = rng.Uniform(-10, 10);
    laser.Scan(index, circles, o, yaw, &scan);
    for (int i = 0; i < config.beams; ++i) {
      const double angle = laser.BeamAngle(i);
      const Eigen::Vector2d b(std::cos(angle), std::sin(angle));
      const Eigen::Vector2d d(std::cos(yaw) * b.x() - std::sin(yaw) * b.y(),
                              std::sin(yaw) * b.x() + std::cos(yaw) * b.y());
      double expected = BruteRay(walls, o, d, config.range_max);
      for (const Circle& c : circles) expected = std::min(expected, RayCircle(o, d, c));
      if (expected > config.range_max) expected = config.range_max;
      ASSERT_NEAR(scan.ranges[static_cast<std::size_t>(i)], expected, 1e-12)
          << "pose " << pose << " beam " << i;
    }
  }
}

TEST(WallIndexTest, AxisAlignedRaysAlongCellBorders) {
  // Rays exactly along grid lines and walls crossing cell corners.
  const std::vector<Segment> walls{{{2, 0}, {2, 4}}, {{0, 3}, {4, 3}}, {{1, 1}, {3, 3}}};
  const WallIndex index(walls, {0, 0}, {4, 4}, 0.5);
  EXPECT_DOUBLE_EQ(index.RayCast({0.5, 0.5}, {1, 0}, 10), 1.5);
  EXPECT_DOUBLE_EQ(index.RayCast({0.5, 1.0}, {1, 0}, 10), 0.5);  // the diagonal at (1, 1)
  EXPECT_DOUBLE_EQ(index.RayCast({3.5, 0.5}, {0, 1}, 10), 2.5);
  EXPECT_TRUE(std::isinf(index.RayCast({3.5, 0.5}, {0, 1}, 2.0)));
  EXPECT_DOUBLE_EQ(index.RayCast({1.0, 0.5}, {0, 1}, 10), 0.5);
}

TEST(WallIndexTest, NearestMatchesBruteForce) {
  Rng rng(77);
  for (const double cell : {0.25, 0.5, 2.0}) {
    const auto walls = RandomSegments(&rng, 150, 15.0);
    const WallIndex index(walls, {0, 0}, {15, 15}, cell);
    for (int k = 0; k < 5000; ++k) {
      const Eigen::Vector2d p(rng.Uniform(-3, 18), rng.Uniform(-3, 18));
      double expected = kInf;
      for (const Segment& s : walls) {
        const Eigen::Vector2d e = s.b - s.a;
        const double u = std::clamp((p - s.a).dot(e) / e.squaredNorm(), 0.0, 1.0);
        expected = std::min(expected, (p - (s.a + u * e)).norm());
      }
      Eigen::Vector2d q;
      const double got = index.Nearest(p, &q);
      ASSERT_NEAR(got, expected, 1e-12) << "cell " << cell << " point " << k;
      ASSERT_NEAR((q - p).norm(), got, 1e-12);
    }
  }
  const WallIndex empty(std::vector<Segment>{}, {0, 0}, {5, 5}, 0.5);
  EXPECT_TRUE(std::isinf(empty.Nearest({1, 1}, nullptr)));
  EXPECT_TRUE(std::isinf(empty.RayCast({1, 1}, {1, 0}, 5)));
}

TEST(WallIndexTest, AgreesWithBox2DRayCast) {
  // Box2D computes in float: compare to 1e-3 m and allow rare grazing-endpoint disagreements.
  Rng rng(5);
  const auto walls = RandomSegments(&rng, 600, 20.0);
  const WallIndex index(walls, {0, 0}, {20, 20}, 0.5);
  PedestrianConfig pedestrians;
  std::vector<PedestrianState> peds(3);
  peds[0].p_W = {5, 5};
  peds[1].p_W = {10, 12};
  peds[2].p_W = {15, 4};
  const Box2DBackend box2d(walls, RobotConfig{}, {10, 10}, pedestrians, peds);
  std::vector<Circle> circles;
  for (const auto& p : peds) circles.push_back({p.p_W, pedestrians.radius});
  int mismatches = 0, hits = 0;
  const int rays = 20000;
  for (int k = 0; k < rays; ++k) {
    const Eigen::Vector2d o(rng.Uniform(0, 20), rng.Uniform(0, 20));
    const double angle = rng.Uniform(0, 2 * std::numbers::pi);
    const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
    double ours = index.RayCast(o, d, 5.0);
    for (const Circle& c : circles) ours = std::min(ours, RayCircle(o, d, c));
    const double reference = box2d.RayCast(o, d, 5.0);
    const bool both_hit = std::isfinite(ours) && std::isfinite(reference);
    hits += both_hit ? 1 : 0;
    if (both_hit ? std::abs(ours - reference) > 1e-3
                 : std::isfinite(ours) != std::isfinite(reference)) {
      ++mismatches;
    }
  }
  EXPECT_GT(hits, rays / 4);
  EXPECT_LE(mismatches, rays / 1000) << mismatches << " of " << rays << " rays disagree";
}

}  // namespace
}  // namespace dgap::sim
