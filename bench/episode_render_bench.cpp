// SPDX-License-Identifier: MIT
// The cost of drawing an episode: one full hospital episode (scenarios/hospital/hospital_00.yaml,
// path follower) run plainly and with RunRenderedEpisode at 10 frames per simulated second,
// 800 × 800 px, frames written as PNG to a temporary directory. The ratio of the two real times
// is the rendering overhead (issue 6 target: ≤ 3×). Real time is reported because llvmpipe may
// rasterise on worker threads (set LP_NUM_THREADS=1 for the one-core figure).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "dgap/sim/scenario.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/tools/adapters/path_follower.hpp"
#include "dgap/tools/render_episode.hpp"

namespace {

using dgap::tools::EpisodeConfig;
using dgap::tools::EpisodeResult;

const std::string kScenario = std::string(DGAP_SOURCE_DIR) + "/scenarios/hospital/hospital_00.yaml";

void BM_HospitalEpisode(benchmark::State& state) {
  const bool render = state.range(0) != 0;
#if !defined(DGAP_HAVE_RENDER)
  if (render) {
    state.SkipWithError("built without the renderer (DGAP_BUILD_RENDER=OFF)");
    return;
  }
#endif
  const dgap::sim::Scenario scenario = dgap::sim::LoadScenario(kScenario);
  const dgap::sim::StaticMap map = dgap::sim::LoadWorld(scenario.world);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "dgap_episode_render_bench";
  dgap::tools::RenderOptions options;
  options.out_dir = dir.string();
  double simulated = 0.0;
  for (auto _ : state) {
    dgap::tools::PathFollower follower;
    std::ostringstream log;
    const EpisodeResult result =
        render ? dgap::tools::RunRenderedEpisode(map, scenario, dgap::sim::SimConfig{},
                                                 EpisodeConfig{}, follower, options, log)
               : dgap::tools::RunEpisode(map, scenario, dgap::sim::SimConfig{}, EpisodeConfig{},
                                         follower);
    simulated = result.duration;
    benchmark::DoNotOptimize(result.trajectory_hash);
  }
  state.counters["simulated_s"] = simulated;
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_HospitalEpisode)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("render")
    ->Iterations(3)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
