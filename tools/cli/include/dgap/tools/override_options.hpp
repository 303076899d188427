// SPDX-License-Identifier: MIT
#pragma once

// The override options shared by run, render, bench and check: --robot, --set, --config,
// --ros-params.

#include <CLI/CLI.hpp>
#include <string>
#include <utility>
#include <vector>

#include "dgap/tools/overrides.hpp"

namespace dgap::tools {

struct OverrideOptions {
  std::string robot;                    ///< --robot PRESET ("" = none): its sets come first
  std::vector<std::string> ros_params;  ///< --ros-params FILE (applied first)
  std::vector<std::string> configs;     ///< --config FILE (then these, in order)
  std::vector<std::string> sets;        ///< --set key=value (last, in order: they win)
  bool allow_long{false};               ///< --allow-long: run episodes the cost guard refuses
};

/// Adds --robot, --set, --config, --ros-params and --allow-long to `command`, filling `options`.
void AddOverrideOptions(CLI::App* command, OverrideOptions* options);

/// The overrides the options name: the --robot preset's values, then --ros-params files, then
/// --config files, then --set, later ones winning. Warnings (ROS names without an equivalent) go to
/// stderr.
/// @throws InputError naming the option or file.
Overrides ResolveOverrides(const OverrideOptions& options);

/// The cost guard (sim::CheckEpisodeCost) for `scenario` with the overrides applied: prints
/// its warning to stderr. @throws InputError when refused (no --allow-long).
void GuardEpisodeCost(const sim::Scenario& scenario, const sim::SimConfig& sim_config,
                      const OverrideOptions& options);

/// GuardEpisodeCost for a batch before any worker starts: every distinct (scenario file, map)
/// with `overrides` applied; one warning line for all that warn. @throws InputError when one
/// is refused.
void GuardBatchCost(const std::vector<std::pair<std::string, std::string>>& scenario_maps,
                    const Overrides& overrides, const OverrideOptions& options);

/// The same options for a worker `dgap run` (file paths made absolute), so that it builds the
/// same overrides.
std::vector<std::string> WorkerOverrideArgs(const OverrideOptions& options);

}  // namespace dgap::tools
