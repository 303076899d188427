// SPDX-License-Identifier: MIT
#include "dgap/tools/override_options.hpp"

#include <cstdio>
#include <filesystem>

namespace dgap::tools {

void AddOverrideOptions(CLI::App* command, OverrideOptions* options) {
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
}

Overrides ResolveOverrides(const OverrideOptions& options) {
  Overrides overrides;
  std::vector<std::string> warnings;
  for (const auto& file : options.ros_params) overrides.AddRosParams(file, &warnings);
  for (const auto& w : warnings) std::fprintf(stderr, "dgap: warning: %s\n", w.c_str());
  for (const auto& file : options.configs) overrides.AddFile(file);
  for (const auto& set : options.sets) overrides.Set(set);
  return overrides;
}

std::vector<std::string> WorkerOverrideArgs(const OverrideOptions& options) {
  std::vector<std::string> args;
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
  return args;
}

}  // namespace dgap::tools
