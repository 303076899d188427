// SPDX-License-Identifier: MIT
#include "dgap/tools/arena_suite.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "dgap/sim/input_error.hpp"

namespace dgap::tools {

namespace fs = std::filesystem;

namespace {

fs::path MapFile(const std::string& dir, const std::string& name) {
  return fs::path(dir) / "maps" / name / "map.yaml";
}

fs::path ScenarioDir(const std::string& dir, const std::string& name) {
  return fs::path(dir) / "scenarios" / name;
}

sim::InputError NoSuite(const std::string& dir, const std::string& what) {
  return sim::InputError(
      dir, 0, "--arena-dir",
      "no Arena-Rosnav suite here (" + what + "); give --arena-dir DIR or set DGAP_ARENA_DIR");
}

}  // namespace

std::string ArenaDir(const std::string& option) {
  if (!option.empty()) return option;
  if (const char* env = std::getenv("DGAP_ARENA_DIR"); env != nullptr && *env != '\0') return env;
  return (fs::path(DGAP_SOURCE_DIR) / ".." / "shared" / "arena").lexically_normal().string();
}

bool HasArenaSuite(const std::string& dir) {
  return std::all_of(kArenaMaps.begin(), kArenaMaps.end(), [&](const char* name) {
    return fs::is_regular_file(MapFile(dir, name)) && fs::is_directory(ScenarioDir(dir, name));
  });
}

std::vector<ScenarioSource> ArenaSuiteSources(const std::string& dir) {
  if (!fs::is_directory(dir)) throw NoSuite(dir, "no such folder");
  std::vector<ScenarioSource> sources;
  for (const char* name : kArenaMaps) {
    const fs::path map = MapFile(dir, name);
    const fs::path scenarios = ScenarioDir(dir, name);
    if (!fs::is_regular_file(map)) throw NoSuite(dir, "no " + map.string());
    if (!fs::is_directory(scenarios)) throw NoSuite(dir, "no folder " + scenarios.string());
    sources.push_back({scenarios.string(), map.string()});
  }
  return sources;
}

EpisodeSpec ArenaEpisode(const std::string& dir, const std::string& planner,
                         const std::string& world, const std::string& scenario) {
  if (std::find_if(kArenaMaps.begin(), kArenaMaps.end(),
                   [&](const char* name) { return world == name; }) == kArenaMaps.end()) {
    throw sim::InputError("", 0, "world", "'" + world + "' is not a map of the Arena suite");
  }
  const fs::path file = ScenarioDir(dir, world) / (scenario + ".json");
  if (!fs::is_regular_file(file)) throw NoSuite(dir, "no " + file.string());
  return {planner, world, scenario, file.string(), MapFile(dir, world).string(), "", {}};
}

}  // namespace dgap::tools
