// SPDX-License-Identifier: MIT
#pragma once

// The dynamic gap controller: dgap::Navigator (the whole pipeline, planner library) behind the
// Controller interface. This adapter only converts the simulator's frames and types, reads the
// scenario's overrides and turns the navigator's typed statistics into the record's counters.

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
#include <string>

#include "dgap/navigator.hpp"
#include "dgap/tools/controller.hpp"
#include "dgap/tools/planner_entry.hpp"

namespace dgap::tools {

/// The navigator's configuration under the harness's name.
using DgapControllerConfig = NavigatorConfig;

/// The defaults, adapted to the simulated robot (radius, speed and acceleration limits).
DgapControllerConfig DefaultDgapConfig(const sim::SimConfig& sim_config);

/// Applies the scenario's `planner:` overrides, a mapping with the optional sections `dgap`
/// (PlannerConfig, nested by section), `mpc`, `projection` and `controller`. Unknown keys and
/// wrong types inside them are errors; other top-level sections are left to other planners. @throws
/// sim::InputError naming file, line and key.
void ApplyOverrides(const YAML::Node& overrides, const std::string& file,
                    DgapControllerConfig* config);

/// The effective configuration, as written into the episode record.
nlohmann::json ToJson(const DgapControllerConfig& config);

/// The registry's entries for dgap and pgap (its static-gap variant).
PlannerEntry DgapPlannerEntry();
PlannerEntry PgapPlannerEntry();

class DgapController final : public Controller {
 public:
  /// @throws std::invalid_argument when `config` is invalid (see Validate).
  explicit DgapController(const DgapControllerConfig& config) : navigator_(config) {}

  ControllerRates rates() const override;
  void OnScan(const Observation& obs) override;
  PlanOutcome Plan(const Observation& obs) override;
  sim::VelocityCommand Control(const Observation& obs) override;
  void Report(EpisodeResult* result) const override;
  /// "dgap", or "pgap" for the potential gap baseline (planner.gap_model == kStatic).
  std::string_view name() const override;
  const dgap::PlanResult* last_plan() const override { return navigator_.last_plan(); }
  std::span<const Eigen::Vector2d> mpc_prediction_W() const override {
    return navigator_.mpc_prediction_W();
  }

  using CommandSource = dgap::CommandSource;
  CommandSource last_source() const { return navigator_.last_source(); }
  const Navigator& navigator() const { return navigator_; }

 private:
  Navigator navigator_;
};

}  // namespace dgap::tools
