// SPDX-License-Identifier: MIT
// MPC solve time on a realistic receding-horizon sequence: a 2.4 m corridor (scan points on
// both walls), two pedestrians forming the selected gap ahead, a third one past it; the
// robot executes each command for Δt = 0.1 s, so every problem is the previous one shifted.
// Each benchmark iteration is one Solve; episodes restart (cold) after 100 steps. Counters
// report median / p95 / max solve time over all solves, mean iterations and failures.
//
//   build/bench/mpc_bench --benchmark_filter=BM_MpcSolve [--ipopt=name=value ...]
// WarmTuned and Cold use the defaults (the exact active-set shortcut first, Ipopt when it does
// not settle); the IpoptOnly variants send every solve to Ipopt.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "dgap/config.hpp"
#include "dgap/mpc/mpc_solver.hpp"

namespace {

using dgap::mpc::MpcInputs;
using dgap::mpc::MpcResult;
using dgap::mpc::MpcSolver;
using dgap::mpc::State;

constexpr double kDtControl = 0.1;  // [s]
constexpr int kStepsPerEpisode = 100;

// Static scene in the odometry frame, as the perception stack would hand it over.
struct Scene {
  std::vector<Eigen::Vector2d> points;
  dgap::mpc::GapCone gap{.p_left = {6.0, 0.65}, .p_right = {6.0, -0.55}};

  Scene() {
    for (double x = -2.0; x <= 16.0; x += 0.05) {  // walls at y = ±1.2, 5 cm beam spacing
      points.emplace_back(x, 1.2);
      points.emplace_back(x, -1.2);
    }
    const std::pair<Eigen::Vector2d, double> people[] = {
        {{6.0, 0.9}, 0.25}, {{6.0, -0.8}, 0.25}, {{9.5, 0.4}, 0.25}};
    for (const auto& [centre, radius] : people) {
      for (int i = 0; i < 24; ++i) {
        const double a = 2.0 * M_PI * i / 24;
        points.push_back(centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
      }
    }
  }
};

// Closed-loop replay. The "gap planner" replans at 5 Hz (every second control step): a
// constant-velocity trajectory at 0.9 m/s from the current position toward the goal, which
// the MPC tracks by time, p_k^des = τ(t + k·dt); the gap cone applies before the gap.
class Episode {
 public:
  explicit Episode(const dgap::mpc::MpcConfig& config) : config_(config) { Restart(); }

  void Restart() {
    x_ = State(0.0, 0.1, 0.0, 0.0);
    v_prev_ = Eigen::Vector2d::Zero();
    step_ = 0;
  }
  bool done() const { return step_ >= kStepsPerEpisode; }
  double progress() const { return x_.x(); }

  MpcInputs Inputs() {
    const Eigen::Vector2d goal(14.0, 0.0);
    if (step_ % kStepsPerPlan == 0) plan_origin_ = x_.head<2>();
    const double t_plan = (step_ % kStepsPerPlan) * kDtControl;
    const Eigen::Vector2d to_goal = goal - plan_origin_;
    p_des_.clear();
    for (int k = 1; k <= config_.horizon_steps; ++k) {
      const double along = std::min(kPlanSpeed * (t_plan + k * config_.dt), to_goal.norm());
      p_des_.push_back(plan_origin_ + to_goal.normalized() * along);
    }
    MpcInputs in;
    in.x0 = x_;
    in.p_des = p_des_;
    in.obstacles = scene_.points;
    if (x_.x() < scene_.gap.p_left.x()) in.gap = scene_.gap;
    in.v_prev_cmd = v_prev_;
    in.dt_control = kDtControl;
    return in;
  }

  void Apply(const MpcResult& r) {
    // The robot reaches the command within the control period at constant acceleration.
    const Eigen::Vector2d a = (r.v_cmd - x_.tail<2>()) / kDtControl;
    x_.head<2>() += kDtControl * x_.tail<2>() + 0.5 * kDtControl * kDtControl * a;
    x_.tail<2>() = r.v_cmd;
    v_prev_ = r.v_cmd;
    ++step_;
  }

 private:
  static constexpr int kStepsPerPlan = 2;
  static constexpr double kPlanSpeed = 0.9;  // [m/s]
  dgap::mpc::MpcConfig config_;
  Scene scene_;
  State x_;
  Eigen::Vector2d v_prev_;
  Eigen::Vector2d plan_origin_{Eigen::Vector2d::Zero()};
  std::vector<Eigen::Vector2d> p_des_;
  int step_{0};
};

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())) - 1);
  return v[std::min(i, v.size() - 1)];
}

// Ipopt overrides from the command line (--ipopt=name=value), applied to every benchmark.
std::vector<std::pair<std::string, std::string>>& CommandLineOptions() {
  static std::vector<std::pair<std::string, std::string>> options;
  return options;
}

// Runs the replay; `cold` resets the warm start (and the shortcut's working set) before every
// solve; `ipopt_only` switches the exact active-set shortcut off; `options` are Ipopt
// overrides applied on top of the solver's tuned defaults.
void RunReplay(benchmark::State& state, bool cold, bool ipopt_only,
               const std::vector<std::pair<std::string, std::string>>& options) {
  dgap::mpc::MpcConfig config;
  if (ipopt_only) config.active_set_changes = 0;
  MpcSolver solver(config, dgap::InflatedRadius(dgap::PlannerConfig{}));
  auto all = options;
  all.insert(all.begin(), CommandLineOptions().begin(), CommandLineOptions().end());
  for (const auto& [name, value] : all) {
    if (!solver.SetIpoptOption(name, value)) {
      state.SkipWithError(("Ipopt rejected option " + name).c_str());
      return;
    }
  }
  Episode episode(config);
  std::vector<double> times, warm_times, ipopt_times;
  times.reserve(20000);
  warm_times.reserve(20000);
  ipopt_times.reserve(20000);
  long shortcut_solves = 0, shortcut_changes = 0;
  long iterations = 0, failures = 0, barrier_points = 0, cone_solves = 0, episodes = 0;
  double progress = 0.0;
  long by_status[dgap::mpc::kNumMpcStatus] = {};
  for (auto _ : state) {
    if (episode.done()) {
      progress += episode.progress();
      ++episodes;
      episode.Restart();
      solver.Reset();
    }
    if (cold) solver.Reset();
    const MpcInputs in = episode.Inputs();
    const MpcResult& r = solver.Solve(in);
    benchmark::DoNotOptimize(r.v_cmd.data());
    times.push_back(r.solve_time);
    if (r.warm_started) warm_times.push_back(r.solve_time);
    if (!r.active_set) ipopt_times.push_back(r.solve_time);
    shortcut_solves += r.active_set ? 1 : 0;
    shortcut_changes += r.active_set ? r.active_set_changes : 0;
    iterations += r.iterations;
    failures += dgap::mpc::HasSolution(r.status) ? 0 : 1;
    ++by_status[static_cast<int>(r.status)];
    barrier_points += r.barrier_points;
    cone_solves += r.cone_steps > 0 ? 1 : 0;
    episode.Apply(r);
  }
  const double n = static_cast<double>(times.size());
  state.counters["median_ms"] = 1e3 * Percentile(times, 0.5);
  state.counters["p95_ms"] = 1e3 * Percentile(times, 0.95);
  state.counters["max_ms"] = 1e3 * Percentile(times, 1.0);
  state.counters["warm_median_ms"] = 1e3 * Percentile(warm_times, 0.5);
  state.counters["ipopt_median_ms"] = 1e3 * Percentile(ipopt_times, 0.5);
  state.counters["shortcut_frac"] = static_cast<double>(shortcut_solves) / n;
  state.counters["shortcut_changes"] =
      shortcut_solves > 0 ? static_cast<double>(shortcut_changes) / shortcut_solves : 0.0;
  state.counters["mean_iter"] = static_cast<double>(iterations) / n;
  state.counters["failures"] = static_cast<double>(failures);
  state.counters["mean_barriers"] = static_cast<double>(barrier_points) / n;
  state.counters["cone_frac"] = static_cast<double>(cone_solves) / n;
  state.counters["x_end"] = episodes > 0 ? progress / static_cast<double>(episodes) : 0.0;
  for (int i = 1; i < dgap::mpc::kNumMpcStatus; ++i) {  // every non-kSolved outcome seen
    if (by_status[i] == 0) continue;
    const auto name = dgap::mpc::ToString(static_cast<dgap::mpc::MpcStatus>(i));
    state.counters[std::string(name)] = static_cast<double>(by_status[i]);
  }
}

void BM_MpcSolve_WarmTuned(benchmark::State& state) { RunReplay(state, false, false, {}); }
void BM_MpcSolve_Cold(benchmark::State& state) { RunReplay(state, true, false, {}); }
void BM_MpcSolve_IpoptOnly(benchmark::State& state) { RunReplay(state, false, true, {}); }
void BM_MpcSolve_IpoptOnlyCold(benchmark::State& state) { RunReplay(state, true, true, {}); }

}  // namespace

BENCHMARK(BM_MpcSolve_WarmTuned)->Iterations(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MpcSolve_Cold)->Iterations(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MpcSolve_IpoptOnly)->Iterations(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MpcSolve_IpoptOnlyCold)->Iterations(1000)->Unit(benchmark::kMillisecond);
// Ipopt tuning alternatives (shortcut off), each one change against the tuned defaults;
// registered in main().
using Options = std::vector<std::pair<std::string, std::string>>;
const std::pair<const char*, Options> kAlternatives[] = {
    {"tol_1e6", {{"tol", "1e-6"}}},
    {"mu_adaptive", {{"mu_strategy", "adaptive"}}},
    {"mumps_default_mem", {{"mumps_mem_percent", "1000"}}},
    {"nlp_noscale", {{"nlp_scaling_method", "none"}}},
    {"warm_mu_1e6", {{"warm_mu_init", "1e-6"}}},
    {"refine_once", {{"min_refinement_steps", "1"}}},
    {"warm_mu_1e3", {{"warm_mu_init", "1e-3"}}},
    {"warm_mu_1e8", {{"warm_mu_init", "1e-8"}}},
    {"mehrotra", {{"mehrotra_algorithm", "yes"}, {"mu_strategy", "adaptive"}}},
};

int main(int argc, char** argv) {
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const std::string prefix = "--ipopt=";
    const auto eq = arg.find('=', prefix.size());
    if (arg.rfind(prefix, 0) == 0 && eq != std::string::npos) {
      CommandLineOptions().emplace_back(arg.substr(prefix.size(), eq - prefix.size()),
                                        arg.substr(eq + 1));
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  for (const auto& [name, options] : kAlternatives) {
    benchmark::RegisterBenchmark(
        (std::string("RunReplay/") + name).c_str(),
        [options = options](benchmark::State& state) { RunReplay(state, false, true, options); })
        ->Iterations(1000)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
