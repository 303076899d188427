// SPDX-License-Identifier: MIT
// Static-world costs: loading, the free-space queries the scenario generator calls thousands of
// times, and A* across the hospital.

#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "dgap/sim/global_path.hpp"
#include "dgap/sim/static_map.hpp"

namespace {

const dgap::sim::StaticMap& Hospital() {
  static const dgap::sim::StaticMap map =
      dgap::sim::LoadWorld(std::string(DGAP_SOURCE_DIR) + "/worlds/hospital.yaml");
  return map;
}

void BM_LoadHospital(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        dgap::sim::LoadWorld(std::string(DGAP_SOURCE_DIR) + "/worlds/hospital.yaml"));
  }
}
BENCHMARK(BM_LoadHospital)->Unit(benchmark::kMillisecond);

/// Bottom-right corner of the east corridor to the top-left ward: the longest query.
void BM_PlanHospitalCrossMap(benchmark::State& state) {
  const dgap::sim::StaticMap& map = Hospital();
  for (auto _ : state) {
    benchmark::DoNotOptimize(dgap::sim::PlanGlobalPath(map, {15.6, -11.0}, {-14.9, 11.0}, 0.225));
  }
}
BENCHMARK(BM_PlanHospitalCrossMap)->Unit(benchmark::kMillisecond);

void BM_IsFree(benchmark::State& state) {
  const dgap::sim::StaticMap& map = Hospital();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> x(-17.3, 17.3);
  std::uniform_real_distribution<double> y(-12.3, 12.3);
  for (auto _ : state) benchmark::DoNotOptimize(map.IsFree({x(rng), y(rng)}, 0.4));
}
BENCHMARK(BM_IsFree);

void BM_SegmentClear10m(benchmark::State& state) {
  const dgap::sim::StaticMap& map = Hospital();
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> x(-17.3, 17.3);
  std::uniform_real_distribution<double> y(-12.3, 12.3);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
  for (auto _ : state) {
    const Eigen::Vector2d a(x(rng), y(rng));
    const double t = angle(rng);
    benchmark::DoNotOptimize(
        map.SegmentClear(a, a + 10.0 * Eigen::Vector2d(std::cos(t), std::sin(t)), 0.4));
  }
}
BENCHMARK(BM_SegmentClear10m);

void BM_WallDistance(benchmark::State& state) {
  const dgap::sim::StaticMap& map = Hospital();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-17.3, 17.3);
  std::uniform_real_distribution<double> y(-12.3, 12.3);
  for (auto _ : state) benchmark::DoNotOptimize(map.WallDistance({x(rng), y(rng)}));
}
BENCHMARK(BM_WallDistance);

}  // namespace

BENCHMARK_MAIN();
