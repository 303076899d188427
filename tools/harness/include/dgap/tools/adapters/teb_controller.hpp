// SPDX-License-Identifier: MIT
#pragma once

// The TEB baseline behind the Controller interface (registry name "teb"). OnScan turns the
// scan into world points, Plan updates and optimises the band at the planning rate (world
// frame W, per-axis limits), Control sends the velocity of the band segment the current
// time falls in (the first segment right after planning). Sees only the scan, the robot
// state and the global path. Solver failures brake (see TebPlanner) and are counted.

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dgap/baselines/teb_planner.hpp"
#include "dgap/tools/adapters/baseline_support.hpp"
#include "dgap/tools/controller.hpp"
#include "dgap/tools/planner_entry.hpp"

namespace dgap::tools {

/// The planner defaults, adapted to the simulated robot (radius, speed and acceleration
/// limits, laser range as the lookahead).
baselines::TebConfig DefaultTebConfig(const sim::SimConfig& sim_config);

/// Applies the `teb` section of the scenario's `planner:` mapping (other sections are
/// ignored). Unknown keys and wrong types inside it are errors.
/// @throws sim::InputError naming file, line and key.
void ApplyTebOverrides(const YAML::Node& planner, const std::string& file,
                       baselines::TebConfig* config);

/// The registry's entry for teb.
PlannerEntry TebPlannerEntry();

class TebController final : public Controller {
 public:
  /// `max_scan_points` sizes the scan buffer (the laser's beam count).
  /// @throws std::invalid_argument when `config` is invalid.
  TebController(const baselines::TebConfig& config, int max_scan_points,
                int max_timing_samples = 1 << 15);

  void OnScan(const Observation& obs) override;
  PlanOutcome Plan(const Observation& obs) override;
  sim::VelocityCommand Control(const Observation& obs) override;
  void Report(EpisodeResult* result) const override;
  std::string_view name() const override { return "teb"; }
  /// The band's poses, shown where the renderer draws the MPC prediction.
  std::span<const Eigen::Vector2d> mpc_prediction_W() const override {
    return result_ ? std::span<const Eigen::Vector2d>(result_->poses)
                   : std::span<const Eigen::Vector2d>();
  }

  baselines::TebPlanner& planner() { return planner_; }

 private:
  baselines::TebPlanner planner_;
  std::vector<Eigen::Vector2d> points_W_;
  const baselines::TebResult* result_{nullptr};
  double plan_time_{0.0};  ///< simulated time of the last Plan [s]
  SolveStatusCounts status_counts_;
  int nonfinite_commands_{0};
  int reinitialisations_{0};
  long total_iterations_{0};
  long total_classes_{0};  ///< bands optimised, summed over calls
  int switches_{0};        ///< calls that changed the followed homotopy class
  std::vector<double> solve_times_;
};

}  // namespace dgap::tools
