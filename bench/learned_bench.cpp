// SPDX-License-Identifier: MIT
// One control call of the learned baselines: the forward pass of the committed weights
// (planner/weights/{rlca,trail}.json) on the committed test inputs, and the whole controller
// call (encoding + forward pass) on a scan of the empty world. Target: ≤ 1 ms per call.
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>
#include <vector>

#include "dgap/baselines/learned_policies.hpp"
#include "dgap/tools/adapters/learned_controller.hpp"

namespace {

std::vector<float> FirstInput(const std::string& name) {
  std::ifstream in(std::string(DGAP_SOURCE_DIR) + "/tests/planner/data/" + name + "_vectors.txt");
  std::string comment;
  std::getline(in, comment);
  int cases = 0, inputs = 0, outputs = 0;
  in >> cases >> inputs >> outputs;
  std::vector<float> x(static_cast<std::size_t>(inputs));
  for (float& f : x) in >> f;
  return x;
}

template <class Policy>
void BM_Forward(benchmark::State& state, const std::string& name) {
  const dgap::tools::WeightFile w = dgap::tools::LoadWeightFile(
      std::string(DGAP_SOURCE_DIR) + "/planner/weights/" + name + ".json", name);
  Policy policy(w.tensors);
  const std::vector<float> x = FirstInput(name);
  for (auto _ : state) {
    Eigen::Vector2f a = policy.Act(x);
    benchmark::DoNotOptimize(a);
  }
}

void BM_RlcaForward(benchmark::State& state) {
  BM_Forward<dgap::baselines::RlcaPolicy>(state, "rlca");
}
void BM_TrailForward(benchmark::State& state) {
  BM_Forward<dgap::baselines::TrailPolicy>(state, "trail");
}

void BM_Controller(benchmark::State& state, dgap::tools::LearnedPolicy policy) {
  const std::string name = dgap::tools::ToString(policy);
  const dgap::tools::WeightFile w = dgap::tools::LoadWeightFile(
      std::string(DGAP_SOURCE_DIR) + "/planner/weights/" + name + ".json", name);
  const dgap::sim::SimConfig sim_config;
  dgap::tools::LearnedController controller(policy, w, sim_config, 15);
  dgap::sim::LaserScan scan;
  scan.range_max = sim_config.laser.range_max;
  scan.ranges.assign(512, 5.0);
  for (int i = 200; i < 260; ++i) scan.ranges[static_cast<std::size_t>(i)] = 1.5;
  dgap::sim::RobotState robot;
  robot.p_W = {2.0, 3.0};
  robot.v_W = {0.4, 0.1};
  std::vector<dgap::sim::PedestrianState> peds(15);
  for (int k = 0; k < 15; ++k) {
    peds[static_cast<std::size_t>(k)].p_W = {2.0 + 0.5 * k, 3.0 - 0.3 * k};
    peds[static_cast<std::size_t>(k)].v_W = {0.5, -0.2};
  }
  const std::vector<Eigen::Vector2d> path = {{2.0, 3.0}, {10.0, 3.0}, {10.0, 12.0}};
  dgap::tools::Observation obs{.time = 0.0,
                               .robot = &robot,
                               .scan = &scan,
                               .global_path = path,
                               .goal = {10.0, 12.0},
                               .pedestrians = peds};
  for (auto _ : state) {
    controller.OnScan(obs);
    dgap::sim::VelocityCommand c = controller.Control(obs);
    benchmark::DoNotOptimize(c);
  }
}

void BM_RlcaControl(benchmark::State& state) {
  BM_Controller(state, dgap::tools::LearnedPolicy::kRlca);
}
void BM_TrailControl(benchmark::State& state) {
  BM_Controller(state, dgap::tools::LearnedPolicy::kTrail);
}

BENCHMARK(BM_RlcaForward)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TrailForward)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RlcaControl)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TrailControl)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
