// SPDX-License-Identifier: MIT
// Closed-loop speed: whole episodes of a committed scenario with the dynamic gap controller,
// on one core. Reports the real-time factor (simulated / wall time) and the wall-time split by
// stage: perception (OnScan), planning (Plan), control (MPC + filter; MPC solve alone), and the
// rest (simulator stepping and laser ray casting, episode bookkeeping), with the simulator's step
// (crowd, Box2D, contact check) apart. BM_Empty200EpisodeDgap is issue 29's dense crowd: 200
// pedestrians in the open room for its 120 s (target: real_time_factor ≥ 20).
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <string>

#include "dgap/sim/scenario.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/tools/controllers.hpp"
#include "dgap/tools/episode.hpp"

namespace {

using dgap::tools::EpisodeResult;

double Total(const dgap::tools::TimingStats& t) { return t.mean * t.count; }

void RunScenario(benchmark::State& state, const std::string& relative, const char* planner) {
  const dgap::sim::Scenario scenario =
      dgap::sim::LoadScenario(std::string(DGAP_SOURCE_DIR) + "/" + relative);
  const dgap::sim::StaticMap map = dgap::sim::LoadWorld(scenario.world);
  const dgap::sim::SimConfig sim_config;
  const dgap::tools::EpisodeConfig config;
  double sim_time = 0.0, wall = 0.0, perception = 0.0, plan = 0.0, control = 0.0, mpc = 0.0;
  double physics = 0.0;
  int episodes = 0;
  for (auto _ : state) {
    auto controller = dgap::tools::MakeController(planner, scenario, sim_config);
    const auto start = std::chrono::steady_clock::now();
    const EpisodeResult r = dgap::tools::RunEpisode(map, scenario, sim_config, config, *controller);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    sim_time += r.duration;
    physics += r.stage_seconds.physics;
    plan += Total(r.planner_time);
    control += Total(r.control_time);
    if (const auto it = r.controller_timings.find("perception"); it != r.controller_timings.end()) {
      perception += Total(it->second);
    }
    if (const auto it = r.controller_timings.find("mpc_solve"); it != r.controller_timings.end()) {
      mpc += Total(it->second);
    }
    ++episodes;
    benchmark::DoNotOptimize(r.trajectory_hash);
  }
  state.counters["real_time_factor"] = sim_time / wall;
  state.counters["sim_seconds_per_episode"] = sim_time / episodes;
  state.counters["share_perception"] = perception / wall;
  state.counters["share_planner"] = plan / wall;
  state.counters["share_control"] = control / wall;
  state.counters["share_mpc_solve"] = mpc / wall;
  state.counters["share_sim_and_rest"] = (wall - perception - plan - control) / wall;
  state.counters["share_sim_step"] = physics / wall;
}

void BM_HospitalEpisodeDgap(benchmark::State& state) {
  RunScenario(state, "scenarios/hospital/hospital_00.yaml", "dgap");
}
BENCHMARK(BM_HospitalEpisodeDgap)->Unit(benchmark::kSecond)->Iterations(1);

void BM_HospitalEpisodePath(benchmark::State& state) {
  RunScenario(state, "scenarios/hospital/hospital_00.yaml", "path");
}
BENCHMARK(BM_HospitalEpisodePath)->Unit(benchmark::kSecond)->Iterations(1);

void BM_Empty200EpisodeDgap(benchmark::State& state) {
  RunScenario(state, "bench/empty_200.yaml", "dgap");
}
BENCHMARK(BM_Empty200EpisodeDgap)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
