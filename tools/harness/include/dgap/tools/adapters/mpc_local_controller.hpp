// SPDX-License-Identifier: MIT
#pragma once

// The MPC local planner baseline behind the Controller interface (registry name "mpc").
// OnScan turns the scan into world points, Plan solves the MPC at the planning rate (world
// frame W: the robot's per-axis speed limit is per world axis), Control sends the planned
// control of the stage the current time falls in. Sees only the scan, the robot state and
// the global path. Solver failures brake (see MpcLocalPlanner) and are counted.

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dgap/baselines/mpc_local_planner.hpp"
#include "dgap/tools/adapters/baseline_support.hpp"
#include "dgap/tools/controller.hpp"
#include "dgap/tools/planner_entry.hpp"

namespace dgap::tools {

/// The planner defaults, adapted to the simulated robot (radius, speed and acceleration
/// limits).
baselines::MpcLocalConfig DefaultMpcLocalConfig(const sim::SimConfig& sim_config);

/// Applies the `mpc_local` section of the scenario's `planner:` mapping (other sections are
/// ignored). Unknown keys and wrong types inside it are errors.
/// @throws sim::InputError naming file, line and key.
void ApplyMpcLocalOverrides(const YAML::Node& planner, const std::string& file,
                            baselines::MpcLocalConfig* config);

/// The registry's entry for mpc.
PlannerEntry MpcPlannerEntry();

class MpcLocalController final : public Controller {
 public:
  /// `max_scan_points` sizes the scan buffer (the laser's beam count).
  /// @throws std::invalid_argument when `config` is invalid.
  MpcLocalController(const baselines::MpcLocalConfig& config, int max_scan_points,
                     int max_timing_samples = 1 << 15);

  void OnScan(const Observation& obs) override;
  PlanOutcome Plan(const Observation& obs) override;
  sim::VelocityCommand Control(const Observation& obs) override;
  void Report(EpisodeResult* result) const override;
  std::string_view name() const override { return "mpc"; }
  std::span<const Eigen::Vector2d> mpc_prediction_W() const override { return prediction_W_; }

  /// Access for tests and benchmarks.
  baselines::MpcLocalPlanner& planner() { return planner_; }

 private:
  baselines::MpcLocalPlanner planner_;
  std::vector<Eigen::Vector2d> points_W_;
  std::vector<Eigen::Vector2d> prediction_W_;
  const baselines::MpcLocalResult* result_{nullptr};
  double solve_time_{0.0};  ///< simulated time of the last solve [s]
  SolveStatusCounts status_counts_;
  int nonfinite_commands_{0};
  long total_iterations_{0};
  long total_ipopt_solves_{0};        ///< QPs the active-set solver handed to Ipopt
  long total_active_set_changes_{0};  ///< working-set changes over all QPs
  std::vector<double> solve_times_;
};

}  // namespace dgap::tools
