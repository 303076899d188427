// SPDX-License-Identifier: MIT
#include "dgap/tools/controllers.hpp"

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/yaml_reader.hpp"
#include "dgap/tools/dgap_controller.hpp"
#include "dgap/tools/dwa_controller.hpp"
#include "dgap/tools/mpc_local_controller.hpp"
#include "dgap/tools/path_follower.hpp"
#include "dgap/tools/teb_controller.hpp"

namespace dgap::tools {

std::vector<std::string> ControllerNames() { return {"dgap", "pgap", "dwa", "teb", "mpc", "path"}; }

namespace {

/// The top-level sections of a scenario's `planner:` overrides, whichever planner runs: a
/// scenario may tune several planners, and a misspelt section is an error for all of them.
constexpr const char* kPlannerSections[] = {"dgap", "mpc", "projection", "controller",
                                            "dwa",  "teb", "mpc_local"};

void CheckPlannerSections(const sim::Scenario& scenario) {
  if (!scenario.planner || scenario.planner.IsNull()) return;
  sim::YamlMap root(scenario.planner, scenario.source, "planner");
  for (const char* section : kPlannerSections) {
    if (root.Has(section)) root.Node(section);
  }
  root.Finish();
}

/// Every violated constraint of a planner's config in one InputError, each with its full key
/// path below the scenario's `planner:` mapping ("planner.projection.r_zero: must be > …").
void ThrowIfInvalid(const std::vector<std::string>& errors, const sim::Scenario& scenario) {
  if (errors.empty()) return;
  std::string all;
  for (const auto& e : errors) all += (all.empty() ? "" : "; ") + ("planner." + e);
  throw sim::InputError(scenario.source, 0, "", all);
}

}  // namespace

std::unique_ptr<Controller> MakeController(const std::string& name, const sim::Scenario& scenario,
                                           const sim::SimConfig& sim_config) {
  CheckPlannerSections(scenario);
  if (name == "path") {
    PathFollowerConfig config;
    config.speed = sim_config.robot.max_speed;
    return std::make_unique<PathFollower>(config);
  }
  if (name == "dgap" || name == "pgap") {
    // Potential gap is the same pipeline with static gaps; it reads the same override sections.
    DgapControllerConfig config = DefaultDgapConfig(sim_config);
    if (name == "pgap") config.planner.gap_model = GapModel::kStatic;
    ApplyOverrides(scenario.planner, scenario.source, &config);
    ThrowIfInvalid(Validate(config), scenario);
    return std::make_unique<DgapController>(config);
  }
  if (name == "dwa") return MakeDwaController(scenario, sim_config);
  if (name == "mpc") {
    baselines::MpcLocalConfig config = DefaultMpcLocalConfig(sim_config);
    ApplyMpcLocalOverrides(scenario.planner, scenario.source, &config);
    ThrowIfInvalid(baselines::Validate(config), scenario);
    return std::make_unique<MpcLocalController>(config, sim_config.laser.beams);
  }
  if (name == "teb") {
    baselines::TebConfig config = DefaultTebConfig(sim_config);
    ApplyTebOverrides(scenario.planner, scenario.source, &config);
    ThrowIfInvalid(baselines::Validate(config), scenario);
    return std::make_unique<TebController>(config, sim_config.laser.beams);
  }
  std::string known;
  for (const auto& n : ControllerNames()) known += (known.empty() ? "" : ", ") + n;
  throw sim::InputError(scenario.source, 0, "--planner",
                        "unknown planner '" + name + "' (known: " + known + ")");
}

}  // namespace dgap::tools
