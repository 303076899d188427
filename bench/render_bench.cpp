// SPDX-License-Identifier: MIT
// Renderer cost per frame on a hospital-sized synthetic map (35 × 25 m, 3000 wall segments),
// 15 pedestrians, 512 laser returns, 5 gaps (3 propagated steps each), 6 candidates, selected
// trajectory and MPC prediction; with and without PNG encoding. Real time is reported because
// llvmpipe may rasterise on worker threads (set LP_NUM_THREADS=1 for the one-core figure).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "dgap/render/png_writer.hpp"
#include "dgap/render/renderer.hpp"

namespace {

using dgap::render::FrameRecord;
using dgap::render::MapRecord;
using dgap::render::Point2;

MapRecord HospitalSizedMap() {
  MapRecord map;
  map.min_W = {0.0, 0.0};
  map.max_W = {35.0, 25.0};
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<double> ux(0.0, 32.0);  // leaves room for the length
  std::uniform_real_distribution<double> uy(0.0, 22.0);
  std::uniform_real_distribution<double> len(0.2, 3.0);
  std::bernoulli_distribution horizontal(0.5);
  map.walls.reserve(3000);
  map.walls.push_back({{0, 0}, {35, 0}});
  map.walls.push_back({{35, 0}, {35, 25}});
  map.walls.push_back({{35, 25}, {0, 25}});
  map.walls.push_back({{0, 25}, {0, 0}});
  while (map.walls.size() < 3000) {
    const Point2 a(ux(rng), uy(rng));
    const double l = len(rng);
    map.walls.push_back({a, horizontal(rng) ? Point2(a + Point2(l, 0)) : Point2(a + Point2(0, l))});
  }
  return map;
}

FrameRecord BusyFrame() {
  FrameRecord f;
  f.time = 12.3;
  f.robot = {.p_W = {17.0, 12.0}, .heading = 0.4, .radius = 0.2, .v_W = {0.5, 0.2}};
  f.speed = 0.54;
  f.status = "running";
  f.goal_W = {32.0, 20.0};
  f.global_path_W = {{17.0, 12.0}, {22.0, 14.0}, {28.0, 18.0}, {32.0, 20.0}};
  for (int i = 0; i < 15; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 15.0;
    f.pedestrians.push_back(
        {.id = i,
         .p_W = f.robot.p_W + (2.0 + 0.3 * i) * Point2(std::cos(a), std::sin(a)),
         .v_W = {std::cos(a + 1.5), std::sin(a + 1.5)},
         .radius = 0.3});
  }
  for (int i = 0; i < 512; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 512.0;
    const double r = 3.0 + 2.0 * std::sin(5.0 * a) + (i % 7 == 0 ? 4.0 : 0.0);
    f.laser.push_back({f.robot.p_W + r * Point2(std::cos(a), std::sin(a)),
                       i % 7 == 0 ? dgap::render::LaserHit::kNoHit : dgap::render::LaserHit::kHit});
  }
  f.has_planner_debug = true;
  for (int g = 0; g < 5; ++g) {
    const double a = 2.0 * std::numbers::pi * g / 5.0;
    dgap::render::GapRecord gap;
    gap.sides.right_W = f.robot.p_W + 3.0 * Point2(std::cos(a), std::sin(a));
    gap.sides.left_W = f.robot.p_W + 3.5 * Point2(std::cos(a + 0.6), std::sin(a + 0.6));
    gap.label = g % 2 ? "swept" : "radial";
    gap.feasibility = g == 3 ? dgap::render::GapFeasibility::kInfeasible
                             : dgap::render::GapFeasibility::kFeasible;
    for (int k = 1; k <= 3; ++k) {
      const double d = 0.1 * k;
      gap.propagated.push_back(
          {gap.sides.left_W + Point2(d, d), gap.sides.right_W + Point2(d, -d)});
    }
    f.planner.gaps.push_back(gap);
  }
  for (int c = 0; c < 6; ++c) {
    dgap::render::CandidateTrajectory cand;
    for (int k = 0; k <= 30; ++k) {
      const double t = 0.1 * k;
      cand.path_W.push_back(f.robot.p_W + Point2(t, 0.15 * (c - 2.5) * t * t));
    }
    cand.status =
        c == 4 ? dgap::render::CandidateStatus::kRejected : dgap::render::CandidateStatus::kKept;
    f.planner.candidates.push_back(cand);
  }
  f.planner.selected_W = f.planner.candidates[2].path_W;
  for (int k = 0; k <= 20; ++k)
    f.planner.mpc_prediction_W.push_back(f.robot.p_W + Point2(0.1 * k, 0.02 * k));
  return f;
}

dgap::render::RenderConfig BenchConfig(bool legend, dgap::render::ViewMode view) {
  dgap::render::RenderConfig config;
  config.legend = legend;
  config.view = view;
  return config;
}

void BM_DrawFrame(benchmark::State& state) {
  dgap::render::Renderer renderer(BenchConfig(true, dgap::render::ViewMode::kFitMap),
                                  HospitalSizedMap());
  const FrameRecord frame = BusyFrame();
  dgap::render::Image image;
  for (auto _ : state) {
    renderer.DrawFrame(frame, &image);
    benchmark::DoNotOptimize(image.rgba.data());
  }
}
BENCHMARK(BM_DrawFrame)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_WritePng(benchmark::State& state) {
  dgap::render::Renderer renderer(BenchConfig(true, dgap::render::ViewMode::kFitMap),
                                  HospitalSizedMap());
  dgap::render::Image image;
  renderer.DrawFrame(BusyFrame(), &image);
  for (auto _ : state) dgap::render::WritePng("/tmp/dgap_render_bench_png.png", image);
}
BENCHMARK(BM_WritePng)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// The figure the target applies to: draw + read back + text + PNG file.
void BM_FrameWithPng(benchmark::State& state) {
  const auto view =
      state.range(0) == 0 ? dgap::render::ViewMode::kFitMap : dgap::render::ViewMode::kFollowRobot;
  dgap::render::Renderer renderer(BenchConfig(true, view), HospitalSizedMap());
  const FrameRecord frame = BusyFrame();
  dgap::render::Image image;
  const std::string path =
      "/tmp/dgap_render_bench_frame_" + std::to_string(state.range(0)) + ".png";
  for (auto _ : state) {
    renderer.DrawFrame(frame, &image);
    dgap::render::WritePng(path, image);
  }
}
BENCHMARK(BM_FrameWithPng)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("follow")
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_DrawSummary(benchmark::State& state) {
  dgap::render::EpisodeRecord episode;
  episode.map = HospitalSizedMap();
  FrameRecord frame = BusyFrame();
  for (int k = 0; k < 600; ++k) {  // a 60 s episode at 10 frames/s
    frame.time = 0.1 * k;
    frame.robot.p_W = Point2(2.0 + 0.05 * k, 2.0 + 0.03 * k);
    for (auto& p : frame.pedestrians) p.p_W += 0.1 * p.v_W;
    dgap::render::AppendToTracks(frame, &episode);
  }
  episode.collisions.push_back({30.0, {17.0, 11.0}});
  dgap::render::Renderer renderer(BenchConfig(true, dgap::render::ViewMode::kFitMap), episode.map);
  dgap::render::Image image;
  for (auto _ : state) {
    renderer.DrawSummary(episode, &image);
    dgap::render::WritePng("/tmp/dgap_render_bench_summary.png", image);
  }
}
BENCHMARK(BM_DrawSummary)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
