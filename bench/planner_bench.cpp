// SPDX-License-Identifier: MIT
// One full planning cycle (UpdateScan + Plan) on 512-beam hospital-like scans: a corridor with
// doorways on both sides and pedestrians (0.3 m discs) walking in view.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <vector>

#include "dgap/planner.hpp"

namespace {

struct Segment {
  Eigen::Vector2d a, b;
};
struct Disc {
  Eigen::Vector2d c;
  double r;
};

std::vector<double> Cast(const std::vector<Segment>& walls, const std::vector<Disc>& discs,
                         const Eigen::Vector2d& origin, int beams, double range_max) {
  std::vector<double> ranges(static_cast<std::size_t>(beams), range_max);
  for (int i = 0; i < beams; ++i) {
    const double bearing = -std::numbers::pi + 2.0 * std::numbers::pi * i / beams;
    const Eigen::Vector2d d(std::cos(bearing), std::sin(bearing));
    double best = range_max;
    for (const Segment& s : walls) {
      const Eigen::Vector2d e = s.b - s.a, w = s.a - origin;
      const double den = d.x() * e.y() - d.y() * e.x();
      if (std::abs(den) < 1e-12) continue;
      const double t = (w.x() * e.y() - w.y() * e.x()) / den;
      const double u = (w.x() * d.y() - w.y() * d.x()) / den;
      if (t > 0.0 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
    }
    for (const Disc& c : discs) {
      const Eigen::Vector2d w = c.c - origin;
      const double p = w.dot(d), q = p * p - (w.squaredNorm() - c.r * c.r);
      if (q >= 0.0 && p - std::sqrt(q) > 0.0) best = std::min(best, p - std::sqrt(q));
    }
    ranges[static_cast<std::size_t>(i)] = best;
  }
  return ranges;
}

// Corridor 2.4 m wide along x with three 1 m doorways per side into rooms.
std::vector<Segment> Hospital() {
  std::vector<Segment> w;
  for (double side : {1.2, -1.2}) {
    double x = -10.0;
    for (double door : {-4.0, 1.5, 5.0}) {
      w.push_back({{x, side}, {door - 0.5, side}});
      x = door + 0.5;
      // Room walls behind the door.
      w.push_back({{door - 0.5, side}, {door - 0.5, side * 3.5}});
      w.push_back({{door + 0.5, side}, {door + 0.5, side * 3.5}});
      w.push_back({{door - 2.0, side * 3.5}, {door + 2.0, side * 3.5}});
    }
    w.push_back({{x, side}, {12.0, side}});
  }
  return w;
}

void BM_PlanningCycle_512Beams(benchmark::State& state) {
  dgap::Planner planner{dgap::PlannerConfig{}};
  const std::vector<Segment> walls = Hospital();
  const std::vector<Eigen::Vector2d> path{{0, 0}, {10, 0}};
  // Precompute a loop of scans so the benchmark times only the planner.
  constexpr int kFrames = 50;
  std::vector<std::vector<double>> scans;
  std::vector<dgap::EgoState> egos;
  for (int k = 0; k < kFrames; ++k) {
    const double t = 0.04 * k;
    const Eigen::Vector2d robot(0.8 * t, 0.0);
    const std::vector<Disc> peds{{{3.0 - 0.6 * t, 0.5}, 0.3},
                                 {{1.0 + 0.5 * t, -0.6}, 0.3},
                                 {{4.0, -0.7 + 0.3 * t}, 0.3},
                                 {{-1.5 + 0.4 * t, 0.7}, 0.3}};
    scans.push_back(Cast(walls, peds, robot, 512, 5.0));
    dgap::EgoState ego;
    ego.v_R = {0.8, 0.0};
    ego.p_OR = robot;
    egos.push_back(ego);
  }
  int k = 0;
  double time = 0.0;
  const double increment = 2.0 * std::numbers::pi / 512;
  for (auto _ : state) {
    const std::vector<double>& r = scans[static_cast<std::size_t>(k)];
    const dgap::ScanView view{-std::numbers::pi, increment, 0.0, 5.0, r};
    planner.UpdateScan(view, egos[static_cast<std::size_t>(k)], time);
    const dgap::PlanResult& res = planner.Plan({path});
    benchmark::DoNotOptimize(res.trajectory_O.data());
    time += 0.04;
    if (++k == kFrames) {
      // Restart the loop without a jump back in time or space confusing the models.
      k = 0;
      planner.Reset();
    }
    state.counters["gaps"] = static_cast<double>(res.debug.simplified_gaps.size());
    state.counters["candidates"] = static_cast<double>(res.debug.candidates.size());
  }
}
BENCHMARK(BM_PlanningCycle_512Beams)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

void BM_UpdateScanOnly_512Beams(benchmark::State& state) {
  dgap::Planner planner{dgap::PlannerConfig{}};
  const std::vector<double> r = Cast(Hospital(), {{{3.0, 0.5}, 0.3}}, {0, 0}, 512, 5.0);
  const dgap::ScanView view{-std::numbers::pi, 2.0 * std::numbers::pi / 512, 0.0, 5.0, r};
  double time = 0.0;
  for (auto _ : state) {
    planner.UpdateScan(view, dgap::EgoState{}, time);
    time += 0.04;
  }
}
BENCHMARK(BM_UpdateScanOnly_512Beams)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
