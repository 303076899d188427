// SPDX-License-Identifier: MIT
// The crowd step (Crowd::UpdateVelocities + AdvancePositions, no physics) for 15, 100 and 400
// pedestrians walking across the open 30.3 × 22.95 m room of worlds/empty.yaml, and the same
// crowds spread over a 160 × 120 m floor, where most pairs are beyond the 10 m neighbour range
// and the neighbour grid skips them.
// Run: build/bench/crowd_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <vector>

#include "../sim/src/laser.hpp"
#include "../sim/src/pedestrians.hpp"
#include "dgap/sim/random.hpp"

namespace dgap::sim {
namespace {

constexpr double kDt = 0.005;

/// `n` agents with two waypoints each, uniform over a w × h floor inside a 0.6 m margin.
std::vector<AgentSpec> Agents(int n, double w, double h) {
  Rng rng(SplitSeed(7, Stream::kScenario));
  std::vector<AgentSpec> agents;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d a(rng.Uniform(0.6, w - 0.6), rng.Uniform(0.6, h - 0.6));
    const Eigen::Vector2d b(rng.Uniform(0.6, w - 0.6), rng.Uniform(0.6, h - 0.6));
    agents.push_back(AgentSpec{{a, b}});
  }
  return agents;
}

void CrowdStep(benchmark::State& state, double w, double h) {
  const auto n = static_cast<int>(state.range(0));
  const Eigen::Vector2d p00(0, 0), p10(w, 0), p11(w, h), p01(0, h);
  const std::vector<Segment> walls{{p00, p10}, {p10, p11}, {p11, p01}, {p01, p00}};
  const WallIndex index(walls, {0, 0}, {w, h}, 0.5);
  const std::vector<AgentSpec> agents = Agents(n, w, h);
  Crowd crowd(PedestrianConfig{}, agents, 1, kDt, &index);
  // Let the crowd mix for 10 s before measuring.
  for (int k = 0; k < 2000; ++k) {
    crowd.UpdateVelocities(Eigen::Vector2d(-100, -100), Eigen::Vector2d::Zero());
    crowd.AdvancePositions();
  }
  for (auto _ : state) {
    crowd.UpdateVelocities(Eigen::Vector2d(-100, -100), Eigen::Vector2d::Zero());
    crowd.AdvancePositions();
    benchmark::DoNotOptimize(crowd.states().data());
  }
  state.counters["pedestrians"] = n;
  // Pairs within the neighbour range (one social force each) at the last step, and their rate.
  const auto pairs = static_cast<double>(crowd.neighbour_pairs());
  state.counters["pairs"] = pairs;
  state.counters["pairs_per_s"] =
      benchmark::Counter(pairs, benchmark::Counter::kIsIterationInvariantRate);
  // Steps per second over the 200 steps of one simulated second: real-time factor of the
  // crowd alone.
  state.counters["realtime_x"] =
      benchmark::Counter(kDt, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_CrowdStep_EmptyRoom(benchmark::State& state) { CrowdStep(state, 30.3, 22.95); }
void BM_CrowdStep_WideFloor(benchmark::State& state) { CrowdStep(state, 160.0, 120.0); }

BENCHMARK(BM_CrowdStep_EmptyRoom)->Arg(15)->Arg(100)->Arg(400)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CrowdStep_WideFloor)->Arg(15)->Arg(100)->Arg(400)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace dgap::sim

BENCHMARK_MAIN();
