// SPDX-License-Identifier: MIT
#pragma once

// The worlds a process has loaded, so that a batch worker running many episodes of one world
// parses its file, rasterises it and indexes its walls once. An entry is served only while
// every file it was read from (the world file, a ROS map's image) still holds the same bytes:
// an edited world is loaded again, never served stale.

#include <string>

#include "dgap/sim/static_map.hpp"

namespace dgap::tools {

/// sim::LoadWorld(path), from the cache when its files are unchanged. The reference stays valid
/// until the next call for the same path. @throws InputError as LoadWorld does.
const sim::StaticMap& CachedWorld(const std::string& path);

}  // namespace dgap::tools
