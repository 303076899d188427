// SPDX-License-Identifier: MIT
// One DWA planning call (baselines::DwaPlanner::Plan, default ROS-mapped config: 11 × 11 samples,
// 1.7 s rollouts) against the returns of a 512-beam scan in a 2.4 m corridor with a doorway and
// two pedestrians, the robot driving at 0.6 m/s.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <vector>

#include "dgap/baselines/dwa_planner.hpp"

namespace {

struct Segment {
  Eigen::Vector2d a, b;
};

/// First hit of the ray origin + t·d, t > 0, on the segment (or `range` when none).
double Hit(const Segment& s, const Eigen::Vector2d& d, double range) {
  const Eigen::Vector2d e = s.b - s.a;
  const double den = d.x() * e.y() - d.y() * e.x();
  if (std::abs(den) < 1e-12) return range;
  const double t = (s.a.x() * e.y() - s.a.y() * e.x()) / den;
  const double u = (s.a.x() * d.y() - s.a.y() * d.x()) / den;
  return t > 0.0 && u >= 0.0 && u <= 1.0 ? std::min(range, t) : range;
}

/// Returns of a 512-beam, 5 m scan from the origin, as points (no-return rays dropped).
std::vector<Eigen::Vector2d> CorridorReturns() {
  const std::vector<Segment> walls{{{-8, 1.2}, {1.5, 1.2}},
                                   {{2.5, 1.2}, {8, 1.2}},
                                   {{1.5, 1.2}, {1.5, 3.5}},
                                   {{2.5, 1.2}, {2.5, 3.5}},
                                   {{-8, -1.2}, {8, -1.2}}};
  const std::vector<Eigen::Vector2d> peds{{2.5, 0.4}, {-1.0, -0.6}};
  constexpr double kRange = 5.0;
  constexpr int kBeams = 512;
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < kBeams; ++i) {
    const double bearing = -std::numbers::pi + 2.0 * std::numbers::pi * i / kBeams;
    const Eigen::Vector2d d(std::cos(bearing), std::sin(bearing));
    double r = kRange;
    for (const Segment& s : walls) r = Hit(s, d, r);
    for (const Eigen::Vector2d& c : peds) {
      const double p = c.dot(d), q = p * p - (c.squaredNorm() - 0.09);
      if (q >= 0.0 && p - std::sqrt(q) > 0.0) r = std::min(r, p - std::sqrt(q));
    }
    if (r < kRange - 1e-3) points.push_back(r * d);
  }
  return points;
}

void BM_DwaPlan_512Beams(benchmark::State& state) {
  dgap::baselines::DwaPlanner planner{dgap::baselines::DwaConfig{}};
  const std::vector<Eigen::Vector2d> obstacles = CorridorReturns();
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {1.0, 0.0}, {2.5, -0.3}};
  dgap::baselines::DwaInputs in;
  in.v_F = {0.6, 0.0};
  in.obstacles_F = obstacles;
  in.path_F = path;
  in.goal_F = {8.0, 0.0};
  for (auto _ : state) {
    const dgap::baselines::DwaResult& r = planner.Plan(in);
    benchmark::DoNotOptimize(r.v_cmd.data());
    state.counters["samples"] = r.samples;
  }
  state.counters["points"] = static_cast<double>(obstacles.size());
}
BENCHMARK(BM_DwaPlan_512Beams)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
