// SPDX-License-Identifier: MIT
#pragma once

// The two world-file readers behind LoadWorld (internal header).

#include <yaml-cpp/yaml.h>

#include <string>

#include "dgap/sim/static_map.hpp"

namespace dgap::sim {

/// Our YAML world format (top-level `walls`); `root` was parsed from `path`.
StaticMap LoadDgapWorld(const YAML::Node& root, const std::string& path);

/// A ROS map_server YAML (top-level `image`) and its PGM/PNG image.
StaticMap LoadRosMap(const YAML::Node& root, const std::string& path);

}  // namespace dgap::sim
