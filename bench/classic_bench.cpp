// SPDX-License-Identifier: MIT
// CPU time per planning call of the classical baselines (MPC local planner "mpc", TEB "teb")
// in closed loop on committed scenarios: each benchmark iteration runs one whole episode
// (real scans, pedestrians), and only the controller's Plan calls are timed, with the
// thread's CPU clock, so simulator stepping and other processes' load do not count.
// Counters: median / p95 / max CPU ms per call, mean Ipopt iterations and active-set
// working-set changes per call, the share of calls without a solution, and the episode
// outcome.
//
//   build/bench/classic_bench [--planner-yaml='teb: {no_outer_iterations: 1}']
//                             [--ipopt=name=value ...] [gbench flags]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "dgap/sim/scenario.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/sim/yaml_reader.hpp"
#include "dgap/tools/adapters/mpc_local_controller.hpp"
#include "dgap/tools/adapters/teb_controller.hpp"
#include "dgap/tools/controllers.hpp"
#include "dgap/tools/episode.hpp"

namespace {

using dgap::tools::Controller;
using dgap::tools::Observation;

std::string& PlannerYaml() {
  static std::string yaml;
  return yaml;
}

// Ipopt overrides from the command line (--ipopt=name=value), for tuning.
std::vector<std::pair<std::string, std::string>>& IpoptOptions() {
  static std::vector<std::pair<std::string, std::string>> options;
  return options;
}

// The registry's controller, or (with --ipopt options) the same one built directly so the
// options can be applied to its solver.
std::unique_ptr<Controller> Make(const std::string& planner, const dgap::sim::Scenario& scenario,
                                 const dgap::sim::SimConfig& sim_config) {
  // TEB solves with Ceres: --ipopt options apply to the MPC planner only.
  if (IpoptOptions().empty() || planner == "teb") {
    return dgap::tools::MakeController(planner, scenario, sim_config);
  }
  if (planner == "mpc") {
    auto config = dgap::tools::DefaultMpcLocalConfig(sim_config);
    dgap::tools::ApplyMpcLocalOverrides(dgap::tools::PlannerOverrides(scenario), scenario.source,
                                        &config);
    auto c = std::make_unique<dgap::tools::MpcLocalController>(config, sim_config.laser.beams);
    for (const auto& [k, v] : IpoptOptions()) c->planner().SetIpoptOption(k, v);
    return c;
  }
  return nullptr;  // not reached
}

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Forwards to a controller and records the CPU time of every Plan call.
class CpuTimedController final : public Controller {
 public:
  CpuTimedController(std::unique_ptr<Controller> inner, std::vector<double>* times)
      : inner_(std::move(inner)), times_(times) {}
  void OnScan(const Observation& obs) override { inner_->OnScan(obs); }
  dgap::tools::PlanOutcome Plan(const Observation& obs) override {
    const double start = ThreadCpuSeconds();
    const dgap::tools::PlanOutcome status = inner_->Plan(obs);
    times_->push_back(ThreadCpuSeconds() - start);
    return status;
  }
  dgap::sim::VelocityCommand Control(const Observation& obs) override {
    return inner_->Control(obs);
  }
  void Report(dgap::tools::EpisodeResult* result) const override { inner_->Report(result); }
  std::string_view name() const override { return inner_->name(); }

 private:
  std::unique_ptr<Controller> inner_;
  std::vector<double>* times_;
};

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())) - 1);
  return v[std::min(i, v.size() - 1)];
}

void RunScenario(benchmark::State& state, const std::string& relative, const std::string& planner,
                 double timeout) {
  dgap::sim::Scenario scenario =
      dgap::sim::LoadScenario(std::string(DGAP_SOURCE_DIR) + "/" + relative);
  scenario.timeout = timeout;
  if (!PlannerYaml().empty()) {
    scenario.planner_yaml = PlannerYaml();
  }
  const dgap::sim::StaticMap map = dgap::sim::LoadWorld(scenario.world);
  const dgap::sim::SimConfig sim_config;
  std::vector<double> times;
  times.reserve(100000);
  long iterations = 0, changes = 0, calls = 0, unconverged = 0, fallbacks = 0, successes = 0,
       collisions = 0, episodes = 0;
  const std::string prefix = planner == "mpc" ? "mpc_local" : planner;
  for (auto _ : state) {
    CpuTimedController controller(Make(planner, scenario, sim_config), &times);
    const dgap::tools::EpisodeResult r = dgap::tools::RunEpisode(
        map, scenario, sim_config, dgap::tools::EpisodeConfig{}, controller);
    iterations += r.counters.at(prefix + "_iterations");
    if (const auto it = r.counters.find(prefix + "_active_set_changes"); it != r.counters.end()) {
      changes += it->second;
    }
    for (const auto& [name, count] : r.counters) {
      if (!name.starts_with(prefix + "_status.")) continue;
      calls += count;
      if (!name.ends_with(".solved") && !name.ends_with(".acceptable")) unconverged += count;
    }
    fallbacks += r.plan_fallbacks;
    successes += r.outcome == dgap::tools::Outcome::kSuccess ? 1 : 0;
    collisions += r.collisions;
    ++episodes;
  }
  state.counters["cpu_median_ms"] = 1e3 * Percentile(times, 0.5);
  state.counters["cpu_p95_ms"] = 1e3 * Percentile(times, 0.95);
  state.counters["cpu_max_ms"] = 1e3 * Percentile(times, 1.0);
  state.counters["calls"] = static_cast<double>(calls);
  state.counters["mean_iter"] = calls > 0 ? static_cast<double>(iterations) / calls : 0.0;
  // Working-set changes of the MPC planner's active-set QP per call.
  state.counters["mean_changes"] = calls > 0 ? static_cast<double>(changes) / calls : 0.0;
  // Not converged to tol (TEB still follows a band after its inner budget), and braked.
  state.counters["unconverged_frac"] = calls > 0 ? static_cast<double>(unconverged) / calls : 0.0;
  state.counters["fallback_frac"] = calls > 0 ? static_cast<double>(fallbacks) / calls : 0.0;
  state.counters["success_frac"] = static_cast<double>(successes) / static_cast<double>(episodes);
  state.counters["collisions"] = static_cast<double>(collisions);
}

}  // namespace

// Empty world with its pedestrians, and the hospital (doors, corridors, a crowd).
BENCHMARK_CAPTURE(RunScenario, mpc_empty, "scenarios/empty/empty_00.yaml", "mpc", 120.0)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(RunScenario, teb_empty, "scenarios/empty/empty_00.yaml", "teb", 120.0)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(RunScenario, mpc_hospital, "scenarios/hospital/hospital_00.yaml", "mpc", 90.0)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(RunScenario, teb_hospital, "scenarios/hospital/hospital_00.yaml", "teb", 90.0)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
// The factory: TEB's slowest world in episodes (shelves: many scan points near the band).
BENCHMARK_CAPTURE(RunScenario, teb_factory, "scenarios/factory/factory_00.yaml", "teb", 90.0)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

int main(int argc, char** argv) {
  int kept = 1;
  const std::string flag = "--planner-yaml=";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const std::string ipopt = "--ipopt=";
    const auto eq = arg.find('=', ipopt.size());
    if (arg.rfind(flag, 0) == 0) {
      PlannerYaml() = arg.substr(flag.size());
    } else if (arg.rfind(ipopt, 0) == 0 && eq != std::string::npos) {
      IpoptOptions().emplace_back(arg.substr(ipopt.size(), eq - ipopt.size()), arg.substr(eq + 1));
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
