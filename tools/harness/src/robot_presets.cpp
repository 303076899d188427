// SPDX-License-Identifier: MIT
#include "dgap/tools/robot_presets.hpp"

#include "dgap/sim/input_error.hpp"
#include "dgap/tools/overrides.hpp"

namespace dgap::tools {

const std::vector<RobotPreset>& RobotPresets() {
  // Every preset names every field, so presets never leak into each other.
  static const std::vector<RobotPreset> presets = {
      {"rto",
       {{"model", "holonomic"},
        {"radius", "0.225"},
        {"max_speed", "1.0"},
        {"min_speed", "0.0"},
        {"max_yaw_rate", "1.0"},
        {"velocity_gain", "5.0"},
        {"max_accel", "5.0"},
        {"max_yaw_accel", "5.0"}},
       "Arena's holonomic Festo Robotino with flatland's HoloSecondOrder dynamics "
       "(dynamicgap-ros-notes §13); the simulator's defaults"},
      {"turtlebot2",
       {{"model", "diff_drive"},
        {"radius", "0.15"},
        {"max_speed", "0.4"},
        {"min_speed", "0.0"},
        {"max_yaw_rate", "0.8"},
        {"velocity_gain", "5.0"},
        {"max_accel", "0.5"},
        {"max_yaw_accel", "1.0"}},
       "DynamicGap's TurtleBot2 hardware block (r 0.15 m, 0.4 m/s, 0.8 rad/s; "
       "dynamicgap-ros-notes §13); accelerations and forward-only driving from "
       "turtlebot_apps' turtlebot_navigation DWA and base_local_planner parameters (acc_lim_x 0.5, "
       "acc_lim_theta 1.0, min_vel_x 0)"},
      {"jackal",
       {{"model", "diff_drive"},
        {"radius", "0.333"},
        {"max_speed", "2.0"},
        {"min_speed", "-2.0"},
        {"max_yaw_rate", "4.0"},
        {"velocity_gain", "5.0"},
        {"max_accel", "20.0"},
        {"max_yaw_accel", "25.0"}},
       "Clearpath Jackal: jackal_control's diff_drive_controller limits (2.0 m/s both ways, "
       "4.0 rad/s, 20 m/s², 25 rad/s²); radius 0.333 m, the circle through the corners of "
       "Clearpath's 0.508 × 0.430 m footprint"},
  };
  return presets;
}

std::string RobotPresetNames() {
  std::string names;
  for (const RobotPreset& p : RobotPresets()) names += (names.empty() ? "" : ", ") + p.name;
  return names;
}

std::vector<std::string> RobotPresetSets(std::string_view name, const std::string& option) {
  for (const RobotPreset& p : RobotPresets()) {
    if (p.name != name) continue;
    std::vector<std::string> sets;
    for (const auto& [key, value] : p.values) sets.push_back("sim.robot." + key + "=" + value);
    return sets;
  }
  throw sim::InputError(
      "", 0, option, "unknown robot '" + std::string(name) + "'; available: " + RobotPresetNames());
}

}  // namespace dgap::tools

namespace dgap::tools {

sim::SimConfig PresetSimConfig(std::string_view name, const std::string& option) {
  sim::SimConfig config;
  if (name.empty()) return config;
  Overrides overrides;
  for (const std::string& set : RobotPresetSets(name, option)) {
    overrides.Set(set, option + " " + std::string(name));
  }
  sim::Scenario unused;
  EpisodeConfig episode;
  overrides.Apply(&unused, &config, &episode);
  return config;
}

}  // namespace dgap::tools
