// SPDX-License-Identifier: MIT
#include "dgap/tools/override_options.hpp"

#include <cstdio>
#include <filesystem>
#include <set>

#include "dgap/tools/robot_presets.hpp"

namespace dgap::tools {

void AddOverrideOptions(CLI::App* command, OverrideOptions* options) {
  std::string presets;
  for (const RobotPreset& p : RobotPresets()) presets += "\n  " + p.name + ": " + p.source;
  command->add_option("--robot", options->robot,
                      "Robot preset, a set of sim.robot.* values applied before --ros-params, "
                      "--config and --set:" +
                          presets);
  command
      ->add_option("--set", options->sets,
                   "Override one config key, KEY=VALUE with a full key path (repeatable): "
                   "dgap.robot.inf_ratio=1.5, sim.pedestrians.react_to_robot=true, "
                   "episode.goal_radius=0.5; the value is YAML ([1, 2] is a list)")
      ->allow_extra_args(false);
  command
      ->add_option("--config", options->configs,
                   "YAML file of overrides, the same tree (dgap: {robot: {inf_ratio: 1.5}}); "
                   "--set wins over it")
      ->allow_extra_args(false);
  command
      ->add_option("--ros-params", options->ros_params,
                   "DynamicGap ROS parameter YAML (the original package's names, mapped onto "
                   "ours; the others are warned about); --config and --set win over it")
      ->allow_extra_args(false);
  command->add_flag("--allow-long", options->allow_long,
                    "Run episodes whose predicted work exceeds the cost guard (see the README's "
                    "input contract)");
}

Overrides ResolveOverrides(const OverrideOptions& options) {
  Overrides overrides;
  if (!options.robot.empty()) {
    for (const auto& set : RobotPresetSets(options.robot, "--robot")) {
      overrides.Set(set, "--robot " + options.robot);
    }
  }
  std::vector<std::string> warnings;
  for (const auto& file : options.ros_params) overrides.AddRosParams(file, &warnings);
  for (const auto& w : warnings) std::fprintf(stderr, "dgap: warning: %s\n", w.c_str());
  for (const auto& file : options.configs) overrides.AddFile(file);
  for (const auto& set : options.sets) overrides.Set(set);
  return overrides;
}

namespace {

/// sim::CheckEpisodeCost with its refusal keyed as the overrides name the field
/// ("sim.physics_dt"), so that Overrides::Guard names the `--set`/`--config` that set it.
std::string CheckCost(const sim::Scenario& scenario, const sim::SimConfig& sim_config,
                      bool allow_long) {
  try {
    return sim::CheckEpisodeCost(scenario, sim_config.physics_dt, allow_long);
  } catch (const sim::InputError& e) {
    throw sim::InputError(e.file(), e.line(), "sim." + e.key(), e.message());
  }
}

}  // namespace

void GuardEpisodeCost(const sim::Scenario& scenario, const sim::SimConfig& sim_config,
                      const OverrideOptions& options) {
  const std::string warning = CheckCost(scenario, sim_config, options.allow_long);
  if (!warning.empty()) std::fprintf(stderr, "dgap: warning: %s\n", warning.c_str());
}

void GuardBatchCost(const std::vector<std::pair<std::string, std::string>>& scenario_maps,
                    const Overrides& overrides, const OverrideOptions& options) {
  std::set<std::pair<std::string, std::string>> seen;
  std::string first_warning;
  int warned = 0;
  for (const auto& [file, map] : scenario_maps) {
    if (!seen.insert({file, map}).second) continue;
    sim::Scenario scenario = sim::LoadScenario(file, map);
    sim::SimConfig sim_config;
    EpisodeConfig config;
    overrides.Apply(&scenario, &sim_config, &config);
    const std::string warning =
        overrides.Guard([&] { return CheckCost(scenario, sim_config, options.allow_long); });
    if (warning.empty()) continue;
    if (warned++ == 0) first_warning = warning;
  }
  if (warned == 0) return;
  const std::string more =
      warned > 1 ? " (and " + std::to_string(warned - 1) + " more scenarios)" : "";
  std::fprintf(stderr, "dgap: warning: %s%s\n", first_warning.c_str(), more.c_str());
}

std::vector<std::string> WorkerOverrideArgs(const OverrideOptions& options) {
  std::vector<std::string> args;
  if (!options.robot.empty()) {
    args.push_back("--robot");
    args.push_back(options.robot);
  }
  const auto add_files = [&args](const char* option, const std::vector<std::string>& files) {
    for (const auto& file : files) {
      args.push_back(option);
      args.push_back(std::filesystem::absolute(file).string());
    }
  };
  add_files("--ros-params", options.ros_params);
  add_files("--config", options.configs);
  for (const auto& set : options.sets) {
    args.push_back("--set");
    args.push_back(set);
  }
  if (options.allow_long) args.push_back("--allow-long");
  return args;
}

}  // namespace dgap::tools
