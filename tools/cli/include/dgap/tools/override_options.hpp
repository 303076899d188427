// SPDX-License-Identifier: MIT
#pragma once

// The override options shared by run, render, bench and check: --set, --config, --ros-params.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "dgap/tools/overrides.hpp"

namespace dgap::tools {

struct OverrideOptions {
  std::vector<std::string> ros_params;  ///< --ros-params FILE (applied first)
  std::vector<std::string> configs;     ///< --config FILE (then these, in order)
  std::vector<std::string> sets;        ///< --set key=value (last, in order: they win)
};

/// Adds --set, --config and --ros-params to `command`, filling `options`.
void AddOverrideOptions(CLI::App* command, OverrideOptions* options);

/// The overrides the options name: --ros-params files, then --config files, then --set, later
/// ones winning. Warnings (ROS names without an equivalent) go to stderr.
/// @throws InputError naming the option or file.
Overrides ResolveOverrides(const OverrideOptions& options);

/// The same options for a worker `dgap run` (file paths made absolute), so that it builds the
/// same overrides.
std::vector<std::string> WorkerOverrideArgs(const OverrideOptions& options);

}  // namespace dgap::tools
