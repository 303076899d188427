// SPDX-License-Identifier: MIT
#pragma once

// Robot presets: one word (`--robot turtlebot2`, `dgap.Env(robot="turtlebot2")`) for a documented
// set of `sim.robot.*` values. A preset is applied as `--set`s before the user's own, so any
// `--set sim.robot.…` still wins over it.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "dgap/sim/world.hpp"

namespace dgap::tools {

struct RobotPreset {
  std::string name;  ///< as `--robot` takes it
  /// (key below sim.robot, YAML value), every field of sim::RobotConfig.
  std::vector<std::pair<std::string, std::string>> values;
  std::string source;  ///< where the numbers come from, for --help and the README
};

/// Every preset: rto (Arena's holonomic Robotino, the default), turtlebot2, jackal.
const std::vector<RobotPreset>& RobotPresets();

/// The preset's `--set` assignments ("sim.robot.max_speed=0.4", …).
/// @throws sim::InputError keyed `option` listing the presets when `name` is none of them.
std::vector<std::string> RobotPresetSets(std::string_view name, const std::string& option);

/// The default SimConfig with the preset's robot ("" = the defaults, Arena's rto), as
/// `--robot name` alone makes it. @throws sim::InputError keyed `option` for an unknown name.
sim::SimConfig PresetSimConfig(std::string_view name, const std::string& option);

/// "rto, turtlebot2, jackal".
std::string RobotPresetNames();

}  // namespace dgap::tools
