// SPDX-License-Identifier: MIT
#include "vec_env.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dgap/baselines/learned_features.hpp"
#include "dgap/sim/input_error.hpp"

namespace dgap::python {

namespace {

constexpr const char* kVecEnvName = "<VecEnv>";

int FeatureSize(FeatureKind kind) {
  switch (kind) {
    case FeatureKind::kNone:
      return 0;
    case FeatureKind::kRlca:
      return baselines::RlcaLayout::kSize;
    case FeatureKind::kTrail:
      return baselines::TrailLayout::kSize;
  }
  return 0;
}

int RequiredStack(FeatureKind kind) {
  switch (kind) {
    case FeatureKind::kNone:
      return 0;
    case FeatureKind::kRlca:
      return baselines::RlcaLayout::kFrames;
    case FeatureKind::kTrail:
      return baselines::TrailLayout::kFrames;
  }
  return 0;
}

}  // namespace

VecEnv::VecEnv(const VecEnvOptions& options)
    : options_(options), rng_(options.seed), feature_size_(FeatureSize(options.features)) {
  if (options_.features == FeatureKind::kTrail) options_.pedestrians = true;
  if (options_.count < 1) {
    throw sim::InputError(kVecEnvName, 0, "n",
                          "must be at least 1 (got " + std::to_string(options_.count) + ")");
  }
  if (options_.scenarios.empty()) {
    throw sim::InputError(kVecEnvName, 0, "scenarios", "must name at least one scenario file");
  }
  const int stack = RequiredStack(options_.features);
  if (stack != 0 && options_.scan_stack != stack) {
    throw sim::InputError(kVecEnvName, 0, "scan_stack",
                          "the features need " + std::to_string(stack) + " scans (got " +
                              std::to_string(options_.scan_stack) + ")");
  }
  if (!(options_.max_speed > 0.0) || !(options_.range_max > 0.0)) {
    throw sim::InputError(kVecEnvName, 0, "max_speed", "max_speed and range_max must be positive");
  }
  for (const std::string& path : options_.scenarios) {
    const sim::Scenario s = LoadScenarioWithOverrides(path, "", std::nullopt, options_.timeout, "");
    max_pedestrians_ = std::max(max_pedestrians_, static_cast<int>(s.agents.size()));
  }
  cumulative_.resize(options_.scenarios.size());
  for (std::size_t i = 0; i < cumulative_.size(); ++i) cumulative_[i] = static_cast<double>(i + 1);
  idle_.resize(options_.scenarios.size());
  beams_ = sim::SimConfig{}.laser.beams;

  const std::size_t n = static_cast<std::size_t>(options_.count);
  const std::size_t f = static_cast<std::size_t>(feature_size_);
  features_.assign(n * f, 0.0f);
  final_features_.assign(n * f, 0.0f);
  scans_.assign(n * static_cast<std::size_t>(options_.scan_stack * beams_), 0.0);
  goal_.assign(n * 2, 0.0);
  velocity_.assign(n * 3, 0.0);
  subgoal_.assign(n * 2, 0.0);
  pedestrians_.assign(n * static_cast<std::size_t>(max_pedestrians_) * 4, 0.0);
  pedestrian_count_.assign(n, 0);
  scenario_index_.assign(n, 0);
  ended_scenario_.assign(n, -1);
  new_collisions_.assign(n, 0);
  episode_seed_.assign(n, 0);
  status_.assign(n, static_cast<std::int8_t>(EnvStatus::kRunning));
  progress_.assign(n, 0.0);
  distance_.assign(n, 0.0);
  scan_min_.assign(n, 0.0);
  slots_.resize(n);
  for (int i = 0; i < options_.count; ++i) Start(i);
}

VecEnv::~VecEnv() = default;

void VecEnv::SetWeights(const std::vector<double>& weights) {
  if (weights.size() != options_.scenarios.size()) {
    throw std::invalid_argument("weights must have one value per scenario (" +
                                std::to_string(options_.scenarios.size()) + ", got " +
                                std::to_string(weights.size()) + ")");
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (!(weights[i] >= 0.0) || !std::isfinite(weights[i])) {
      throw std::invalid_argument("weights[" + std::to_string(i) + "] must be finite and >= 0");
    }
    sum += weights[i];
    cumulative_[i] = sum;
  }
  if (!(sum > 0.0)) throw std::invalid_argument("weights must not all be zero");
}

std::size_t VecEnv::Pick() {
  // 53 random bits as a double in [0, 1): the draw is the same on every platform.
  const double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53 * cumulative_.back();
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), u);
  return std::min(static_cast<std::size_t>(it - cumulative_.begin()), cumulative_.size() - 1);
}

void VecEnv::Start(int slot) {
  const std::size_t i = static_cast<std::size_t>(slot);
  if (slots_[i])
    idle_[static_cast<std::size_t>(scenario_index_[i])].push_back(std::move(slots_[i]));
  const std::size_t pick = Pick();
  const std::uint64_t seed = rng_();
  std::vector<std::unique_ptr<Env>>& pool = idle_[pick];
  if (pool.empty()) {
    EnvOptions o;
    o.scenario = options_.scenarios[pick];
    o.control_rate = options_.control_rate;
    o.timeout = options_.timeout;
    o.scan_stack = options_.scan_stack;
    o.pedestrians = options_.pedestrians;
    slots_[i] = std::make_unique<Env>(o);
  } else {
    slots_[i] = std::move(pool.back());
    pool.pop_back();
  }
  scenario_index_[i] = static_cast<std::int32_t>(pick);
  episode_seed_[i] = seed;
  slots_[i]->Reset(seed);
  if (slots_[i]->status() != EnvStatus::kRunning) {
    // An episode over before its first step (a start on the goal) cannot be stepped.
    throw sim::InputError(
        options_.scenarios[pick], 0, "robot",
        "the episode ends before its first step (seed " + std::to_string(seed) + ")");
  }
  Observe(slot, &features_[i * static_cast<std::size_t>(feature_size_)]);
}

void VecEnv::Observe(int slot, float* features_row) {
  const std::size_t i = static_cast<std::size_t>(slot);
  const Env& env = *slots_[i];
  const std::size_t scan_size = static_cast<std::size_t>(options_.scan_stack * beams_);
  std::copy(env.scans(), env.scans() + scan_size, &scans_[i * scan_size]);
  std::copy(env.goal(), env.goal() + 2, &goal_[i * 2]);
  std::copy(env.velocity(), env.velocity() + 3, &velocity_[i * 3]);
  std::copy(env.subgoal(), env.subgoal() + 2, &subgoal_[i * 2]);
  const std::size_t peds = static_cast<std::size_t>(env.pedestrian_count());
  const std::size_t row = static_cast<std::size_t>(max_pedestrians_) * 4;
  double* p = &pedestrians_[i * row];
  if (options_.pedestrians) std::copy(env.pedestrians(), env.pedestrians() + peds * 4, p);
  std::fill(p + (options_.pedestrians ? peds * 4 : 0), p + row, 0.0);
  pedestrian_count_[i] = options_.pedestrians ? static_cast<std::int32_t>(peds) : 0;
  const std::span<const double> scans(env.scans(), scan_size);
  const std::span<float> out(features_row, static_cast<std::size_t>(feature_size_));
  switch (options_.features) {
    case FeatureKind::kNone:
      break;
    case FeatureKind::kRlca:
      baselines::EncodeRlca(scans, options_.range_max, env.goal()[0], env.goal()[1],
                            {env.velocity()[0], env.velocity()[1]}, options_.max_speed, out);
      break;
    case FeatureKind::kTrail:
      baselines::EncodeTrail(scans, options_.range_max, {env.pedestrians(), peds * 4},
                             {env.subgoal()[0], env.subgoal()[1]}, out);
      break;
  }
}

void VecEnv::Step(const double* actions) {
  for (int slot = 0; slot < options_.count; ++slot) {
    const std::size_t i = static_cast<std::size_t>(slot);
    Env& env = *slots_[i];
    const double before = env.distance_to_goal();
    const double command[3] = {std::clamp(actions[2 * i], -1.0, 1.0) * options_.max_speed,
                               std::clamp(actions[2 * i + 1], -1.0, 1.0) * options_.max_speed, 0.0};
    env.Step(command);
    progress_[i] = before - env.distance_to_goal();
    distance_[i] = env.distance_to_goal();
    const double* scan = env.scan();
    scan_min_[i] = *std::min_element(scan, scan + beams_);
    new_collisions_[i] = env.new_collisions();
    status_[i] = static_cast<std::int8_t>(env.status());
    if (env.status() == EnvStatus::kRunning) {
      ended_scenario_[i] = -1;
      Observe(slot, &features_[i * static_cast<std::size_t>(feature_size_)]);
    } else {
      ended_scenario_[i] = scenario_index_[i];
      Observe(slot, &final_features_[i * static_cast<std::size_t>(feature_size_)]);
      Start(slot);
    }
  }
}

}  // namespace dgap::python
