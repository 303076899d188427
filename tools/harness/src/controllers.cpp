// SPDX-License-Identifier: MIT
#include "dgap/tools/controllers.hpp"

#include <string>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/yaml_reader.hpp"
#include "dgap/tools/adapters/dgap_controller.hpp"
#include "dgap/tools/adapters/dwa_controller.hpp"
#include "dgap/tools/adapters/learned_controller.hpp"
#include "dgap/tools/adapters/mpc_local_controller.hpp"
#include "dgap/tools/adapters/path_follower.hpp"
#include "dgap/tools/adapters/teb_controller.hpp"

namespace dgap::tools {

std::vector<std::string> ControllerNames() {
  return {"dgap", "pgap", "dwa", "teb", "mpc", "path", "rlca", "trail"};
}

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

/// The line of the deepest key of `key_path` ("projection.r_zero") written below the scenario's
/// `planner:` mapping: the key itself when the scenario sets it, else its section (a violation
/// between an override and a default); `line` when neither is written.
int KeyPathLine(const YAML::Node& map, const std::string& key_path, int line) {
  const std::size_t dot = key_path.find('.');
  const std::string key = key_path.substr(0, dot);
  const int key_line = sim::LineOfKey(map, key);
  if (key_line == 0) return line;
  if (dot == std::string::npos) return key_line;
  // (Assigning YAML::Node would overwrite the referenced node: recurse on const nodes only.)
  const YAML::Node child = map[key];
  return KeyPathLine(child, key_path.substr(dot + 1), key_line);
}

/// Every violated constraint of a planner's config in one InputError, each with its full key
/// path below the scenario's `planner:` mapping ("planner.projection.r_zero: must be > …"), at
/// the line of the first violation's key.
void ThrowIfInvalid(const std::vector<std::string>& errors, const sim::Scenario& scenario) {
  if (errors.empty()) return;
  std::string all;
  for (const auto& e : errors) all += (all.empty() ? "" : "; ") + ("planner." + e);
  const std::string key_path = errors.front().substr(0, errors.front().find_first_of(":[ "));
  const int line = scenario.planner && scenario.planner.IsMap()
                       ? KeyPathLine(scenario.planner, key_path, sim::LineOf(scenario.planner))
                       : 0;
  throw sim::InputError(scenario.source, line, "", all);
}

/// Reads and validates every planner's sections, whichever planner runs, so a scenario's
/// overrides are checked the same way by `run --planner path` and by `scenarios check`.
void CheckAllPlannerOverrides(const sim::Scenario& scenario, const sim::SimConfig& sim_config) {
  CheckPlannerSections(scenario);
  if (!scenario.planner || scenario.planner.IsNull()) return;
  DgapControllerConfig dgap = DefaultDgapConfig(sim_config);
  ApplyOverrides(scenario.planner, scenario.source, &dgap);
  ThrowIfInvalid(Validate(dgap), scenario);
  baselines::MpcLocalConfig mpc = DefaultMpcLocalConfig(sim_config);
  ApplyMpcLocalOverrides(scenario.planner, scenario.source, &mpc);
  ThrowIfInvalid(baselines::Validate(mpc), scenario);
  baselines::TebConfig teb = DefaultTebConfig(sim_config);
  ApplyTebOverrides(scenario.planner, scenario.source, &teb);
  ThrowIfInvalid(baselines::Validate(teb), scenario);
  DwaControllerConfig dwa = DefaultDwaConfig(sim_config);
  ApplyDwaOverrides(scenario.planner, scenario.source, &dwa);
  ThrowIfInvalid(Validate(dwa), scenario);
}

}  // namespace

void CheckPlannerOverrides(const sim::Scenario& scenario, const sim::SimConfig& sim_config) {
  CheckAllPlannerOverrides(scenario, sim_config);
}

std::unique_ptr<Controller> MakeController(const std::string& name, const sim::Scenario& scenario,
                                           const sim::SimConfig& sim_config) {
  CheckAllPlannerOverrides(scenario, sim_config);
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
  if (name == "dwa") {
    DwaControllerConfig config = DefaultDwaConfig(sim_config);
    ApplyDwaOverrides(scenario.planner, scenario.source, &config);
    ThrowIfInvalid(Validate(config), scenario);
    return std::make_unique<DwaController>(config);
  }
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
  if (name == "rlca") return MakeLearnedController(LearnedPolicy::kRlca, scenario, sim_config);
  if (name == "trail") return MakeLearnedController(LearnedPolicy::kTrail, scenario, sim_config);
  std::string known;
  for (const auto& n : ControllerNames()) known += (known.empty() ? "" : ", ") + n;
  throw sim::InputError(scenario.source, 0, "--planner",
                        "unknown planner '" + name + "' (known: " + known + ")");
}

}  // namespace dgap::tools
