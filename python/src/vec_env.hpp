// SPDX-License-Identifier: MIT
#pragma once

// N episodes stepped in one call, for the trainers (python/train/): each slot runs an Env over
// a scenario drawn from a weighted pool, restarts with a fresh scenario and seed when its
// episode ends, and after every step the observations, the encoded network inputs (the same
// encoders the C++ controllers use) and the facts a reward is made of are written into flat
// buffers the binding exposes as NumPy views. Free of Python types.

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "env.hpp"

namespace dgap::python {

/// Which network input VecEnv encodes into `features`.
enum class FeatureKind { kNone, kRlca, kTrail };

/// What VecEnv is built from (the keyword arguments of dgap.VecEnv).
struct VecEnvOptions {
  std::vector<std::string> scenarios;  ///< our YAML scenario files, the pool [-]
  int count{8};                        ///< episodes stepped together [-]
  std::uint64_t seed{1};               ///< seed of the scenario and episode-seed draws [-]
  double control_rate{10.0};           ///< steps per simulated second [Hz]
  std::optional<double> timeout;       ///< overrides every scenario's timeout [s]
  int scan_stack{1};                   ///< scans kept per slot (newest last) [-]
  bool pedestrians{false};             ///< fill the pedestrian buffer
  FeatureKind features{FeatureKind::kNone};
  double range_max{5.0};  ///< laser range the encoders normalise by [m]
  double max_speed{1.0};  ///< an action in [−1, 1]² times this is the command [m/s]
};

class VecEnv {
 public:
  /// Loads every scenario once (to check it and size the pedestrian buffer) and starts all
  /// slots. @throws sim::InputError on bad input.
  explicit VecEnv(const VecEnvOptions& options);
  ~VecEnv();

  /// Sampling weights of the pool for the episodes started from now on (≥ 0, not all zero).
  /// @throws std::invalid_argument.
  void SetWeights(const std::vector<double>& weights);
  /// Steps every slot with `actions` (count × 2, clipped to [−1, 1] and scaled to max_speed);
  /// a slot whose episode ended has its terminal facts written and starts a new episode.
  void Step(const double* actions);

  int count() const { return options_.count; }
  int beams() const { return beams_; }
  int scan_stack() const { return options_.scan_stack; }
  int feature_size() const { return feature_size_; }
  int max_pedestrians() const { return max_pedestrians_; }
  int scenario_count() const { return static_cast<int>(options_.scenarios.size()); }
  const VecEnvOptions& options() const { return options_; }

  // The observation of each slot's current episode (after a restart, its first), row per slot.
  float* features() { return features_.data(); }   ///< count × feature_size
  double* scans() { return scans_.data(); }        ///< count × scan_stack × beams
  double* goal() { return goal_.data(); }          ///< count × (distance [m], bearing [rad])
  double* velocity() { return velocity_.data(); }  ///< count × (v_x, v_y, yaw rate) in R
  double* subgoal() { return subgoal_.data(); }    ///< count × (x, y) in R [m]
  /// count × max_pedestrians × (x, y, v_x, v_y) in R, zero beyond pedestrian_count.
  double* pedestrians() { return pedestrians_.data(); }
  std::int32_t* pedestrian_count() { return pedestrian_count_.data(); }
  std::int32_t* scenario_index() { return scenario_index_.data(); }  ///< into the pool
  std::uint64_t* episode_seed() { return episode_seed_.data(); }     ///< root seed of the episode

  // What the last step did, per slot (for a slot that restarted: the ended episode's).
  std::int8_t* status() { return status_.data(); }  ///< EnvStatus of the step's end
  double* progress() { return progress_.data(); }   ///< decrease of the goal distance [m]
  double* distance() { return distance_.data(); }   ///< goal distance after the step [m]
  double* scan_min() { return scan_min_.data(); }   ///< nearest return after the step [m]
  std::int32_t* new_collisions() { return new_collisions_.data(); }
  /// The encoded terminal observation of a slot that ended in the last step (else stale).
  float* final_features() { return final_features_.data(); }
  std::int32_t* ended_scenario() { return ended_scenario_.data(); }  ///< pool index that ended

 private:
  std::size_t Pick();
  void Start(int slot);
  void Observe(int slot, float* features_row);

  VecEnvOptions options_;
  std::mt19937_64 rng_;
  std::vector<double> cumulative_;  ///< cumulative sampling weights of the pool
  std::vector<std::unique_ptr<Env>> slots_;
  /// Finished Envs per pool index, reused by the next episode on that scenario.
  std::vector<std::vector<std::unique_ptr<Env>>> idle_;
  int beams_{0};
  int feature_size_{0};
  int max_pedestrians_{0};
  std::vector<float> features_, final_features_;
  std::vector<double> scans_, goal_, velocity_, subgoal_, pedestrians_;
  std::vector<std::int32_t> pedestrian_count_, scenario_index_, ended_scenario_, new_collisions_;
  std::vector<std::uint64_t> episode_seed_;
  std::vector<std::int8_t> status_;
  std::vector<double> progress_, distance_, scan_min_;
};

}  // namespace dgap::python
