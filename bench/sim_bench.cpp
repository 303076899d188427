// SPDX-License-Identifier: MIT
// Simulator micro-benchmarks on the hospital geometry: physics step with 15 pedestrians, laser
// scan (own grid traversal and, for comparison, Box2D's ray cast), wall-index construction.
// Run: build/bench/sim_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "../sim/src/box2d_backend.hpp"
#include "../sim/src/laser.hpp"
#include "dgap/sim/input_error.hpp"
#include "dgap/sim/random.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/sim/world.hpp"

namespace dgap::sim {
namespace {

/// ~3000 short random segments in a 35 × 25 m box, for when no hospital map can be loaded.
StaticMap SyntheticHospital() {
  StaticMap map;
  map.name = "synthetic";
  map.min = {-17.5, -12.5};
  map.max = {17.5, 12.5};
  const Eigen::Vector2d p00(-17.5, -12.5), p10(17.5, -12.5), p11(17.5, 12.5), p01(-17.5, 12.5);
  map.walls = {{p00, p10}, {p10, p11}, {p11, p01}, {p01, p00}};
  Rng rng(SplitSeed(1, Stream::kScenario));
  while (map.walls.size() < 3000) {
    const Eigen::Vector2d a(rng.Uniform(-17, 17), rng.Uniform(-12, 12));
    const bool horizontal = rng.Bernoulli(0.5);
    const double length = rng.Uniform(0.05, 0.6);
    map.walls.push_back(
        {a, a + length * (horizontal ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1))});
  }
  map.BuildIndex();
  return map;
}

enum class Geometry { kAuthored, kArenaRos };

/// The hospital: our authored world (~300 segments) or Arena's ROS map (~3000 pixel-edge
/// segments); the synthetic stand-in when that file cannot be loaded.
const StaticMap& Hospital(Geometry geometry) {
  const auto load = [](const std::string& path) {
    if (std::filesystem::exists(path)) {
      try {
        StaticMap loaded = LoadWorld(path);
        std::fprintf(stderr, "hospital geometry: %s (%zu segments)\n", path.c_str(),
                     loaded.walls.size());
        return loaded;
      } catch (const InputError& e) {
        std::fprintf(stderr, "cannot load %s: %s\n", path.c_str(), e.what());
      }
    }
    StaticMap synthetic = SyntheticHospital();
    std::fprintf(stderr, "%s missing: synthetic geometry (%zu segments)\n", path.c_str(),
                 synthetic.walls.size());
    return synthetic;
  };
  const std::string source = DGAP_SOURCE_DIR;
  static const StaticMap authored = load(source + "/worlds/hospital.yaml");
  static const StaticMap arena =
      load(source + "/../shared/arena/maps/arena_hospital_large/map.yaml");
  return geometry == Geometry::kAuthored ? authored : arena;
}

Eigen::Vector2d FreePoint(const StaticMap& map, Rng* rng, double clearance) {
  for (;;) {
    const Eigen::Vector2d p(rng->Uniform(map.min.x(), map.max.x()),
                            rng->Uniform(map.min.y(), map.max.y()));
    if (map.IsFree(p, clearance)) return p;
  }
}

/// Robot start plus 15 pedestrians, each shuttling along a clear 3–8 m line.
Scenario HospitalScenario(const StaticMap& map) {
  Scenario s;
  s.name = "bench";
  s.seed = 7;
  Rng rng(SplitSeed(s.seed, Stream::kScenario));
  s.start = FreePoint(map, &rng, 0.5);
  s.goal = s.start;
  while (s.agents.size() < 15) {
    const Eigen::Vector2d a = FreePoint(map, &rng, 0.5);
    const double angle = rng.Uniform(0, 2 * std::numbers::pi);
    const Eigen::Vector2d b =
        a + rng.Uniform(3, 8) * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    if (map.IsFree(b, 0.5) && map.SegmentClear(a, b, 0.35)) s.agents.push_back(AgentSpec{{a, b}});
  }
  return s;
}

void BM_Step15Peds_Hospital(benchmark::State& state, Geometry geometry) {
  const StaticMap& map = Hospital(geometry);
  World world(map, HospitalScenario(map), SimConfig{});
  for (int k = 0; k < 400; ++k) world.Step({});  // pedestrians up to speed
  std::int64_t k = 0;
  for (auto _ : state) {
    const double t = 0.002 * static_cast<double>(k++);
    world.Step(VelocityCommand{Eigen::Vector2d(0.5 * std::cos(t), 0.5 * std::sin(t)), 0.3});
  }
  benchmark::DoNotOptimize(world.StateHash());
}
BENCHMARK_CAPTURE(BM_Step15Peds_Hospital, authored, Geometry::kAuthored);
BENCHMARK_CAPTURE(BM_Step15Peds_Hospital, arena_ros, Geometry::kArenaRos);

/// Scan poses in free space and pedestrian circles, shared by both laser benchmarks.
struct ScanScene {
  std::vector<Eigen::Vector2d> poses;
  std::vector<double> yaws;
  std::vector<Circle> circles;
  std::vector<PedestrianState> pedestrians;
};

ScanScene MakeScene(const StaticMap& map) {
  ScanScene s;
  Rng rng(SplitSeed(3, Stream::kScenario));
  for (int i = 0; i < 64; ++i) {
    s.poses.push_back(FreePoint(map, &rng, 0.3));
    s.yaws.push_back(rng.Uniform(-std::numbers::pi, std::numbers::pi));
  }
  for (int i = 0; i < 15; ++i) {
    PedestrianState p;
    p.p_W = FreePoint(map, &rng, 0.4);
    s.pedestrians.push_back(p);
    s.circles.push_back(Circle{p.p_W, 0.3});
  }
  return s;
}

void BM_Scan512_Hospital(benchmark::State& state, Geometry geometry) {
  const StaticMap& map = Hospital(geometry);
  const ScanScene scene = MakeScene(map);
  const WallIndex walls(map.walls, map.min, map.max, state.range(0) / 100.0);
  Laser laser(LaserConfig{}, 1);
  LaserScan scan;
  std::size_t i = 0;
  for (auto _ : state) {
    laser.Scan(walls, scene.circles, scene.poses[i], scene.yaws[i], &scan);
    benchmark::DoNotOptimize(scan.ranges.data());
    i = (i + 1) % scene.poses.size();
  }
  state.SetLabel("cell " + std::to_string(state.range(0)) + " cm");
}
BENCHMARK_CAPTURE(BM_Scan512_Hospital, authored, Geometry::kAuthored)->Arg(25)->Arg(50)->Arg(100);
BENCHMARK_CAPTURE(BM_Scan512_Hospital, arena_ros, Geometry::kArenaRos)->Arg(25)->Arg(50)->Arg(100);

/// The reference: 512 b2World::RayCast calls per scan.
void BM_Scan512_Box2D_Hospital(benchmark::State& state, Geometry geometry) {
  const StaticMap& map = Hospital(geometry);
  const ScanScene scene = MakeScene(map);
  const Box2DBackend physics(map.walls, RobotConfig{}, scene.poses[0], PedestrianConfig{},
                             scene.pedestrians);
  std::vector<double> ranges(512);
  std::size_t i = 0;
  for (auto _ : state) {
    for (int b = 0; b < 512; ++b) {
      const double angle = scene.yaws[i] - std::numbers::pi + b * (2 * std::numbers::pi / 512);
      const double t = physics.RayCast(scene.poses[i], {std::cos(angle), std::sin(angle)}, 5.0);
      ranges[static_cast<std::size_t>(b)] = t <= 5.0 ? t : 5.0;
    }
    benchmark::DoNotOptimize(ranges.data());
    i = (i + 1) % scene.poses.size();
  }
}
BENCHMARK_CAPTURE(BM_Scan512_Box2D_Hospital, authored, Geometry::kAuthored);
BENCHMARK_CAPTURE(BM_Scan512_Box2D_Hospital, arena_ros, Geometry::kArenaRos);

void BM_BuildWallIndex_Hospital(benchmark::State& state, Geometry geometry) {
  const StaticMap& map = Hospital(geometry);
  for (auto _ : state) {
    const WallIndex walls(map.walls, map.min, map.max, 0.5);
    benchmark::DoNotOptimize(walls.segment_count());
  }
  const WallIndex walls(map.walls, map.min, map.max, 0.5);
  state.counters["candidates_per_cell"] = walls.MeanCandidates();
  state.counters["segments"] = static_cast<double>(walls.segment_count());
}
BENCHMARK_CAPTURE(BM_BuildWallIndex_Hospital, authored, Geometry::kAuthored)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildWallIndex_Hospital, arena_ros, Geometry::kArenaRos)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dgap::sim

BENCHMARK_MAIN();
