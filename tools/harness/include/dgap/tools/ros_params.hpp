// SPDX-License-Identifier: MIT
#pragma once

// DynamicGap ROS parameter files (the original package's flat names, dynamicgap-ros-notes §10)
// read as overrides of our config tree: `dgap run --ros-params dynamic_gap.yaml`.

#include <string>
#include <vector>

#include "dgap/tools/overrides.hpp"

namespace dgap::tools {

/// One ROS parameter: the key paths it sets here (none: no equivalent, `note` says why).
struct RosParam {
  const char* name;               ///< as in the ROS package, e.g. "inf_ratio", "estimation/Q"
  std::vector<const char*> keys;  ///< our full key paths
  const char* note;               ///< why there is no equivalent, or "" when mapped
};

/// Every ROS parameter name we know, in the notes' order.
const std::vector<RosParam>& RosParamTable();

/// The overrides of a ROS parameter file: a mapping of names, optionally inside namespaces
/// (`DynamicGapPlanner: {robot_radius: 0.225}`, nested names joined with '/'). Each name
/// without an equivalent adds one warning (`file:line: name: ...`) to `warnings`, once per
/// name. @throws InputError for a missing or malformed file.
std::vector<OverrideEntry> ReadRosParams(const std::string& path,
                                         std::vector<std::string>* warnings);

}  // namespace dgap::tools
