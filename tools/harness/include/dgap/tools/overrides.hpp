// SPDX-License-Identifier: MIT
#pragma once

// Overrides of an episode's configuration from outside the scenario file: `--set key=value`,
// `--config FILE` (a YAML tree of overrides) and `--ros-params FILE` (a DynamicGap ROS
// parameter file). One tree with the scenario's: the top-level keys `sim` and `episode` are
// the simulator's and the episode loop's config, every other one is a planner section
// (`dgap`, `mpc`, `projection`, `controller`, `dwa`, `teb`, `mpc_local`) merged into the
// scenario's `planner:` mapping before the planners' strict readers see it. So a bad key or
// value is rejected by the same code with the same wording; Guard() then names the override's
// origin instead of the scenario file (`--set dgap.robot.inf_ratio=abc: ...`,
// `overrides.yaml:3: ...`).

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dgap/sim/input_error.hpp"
#include "dgap/sim/scenario.hpp"
#include "dgap/sim/world.hpp"
#include "dgap/tools/episode.hpp"

namespace dgap::tools {

/// One overridden leaf: a full key path and its YAML value, with where it came from.
struct OverrideEntry {
  std::string path;    ///< "dgap.robot.inf_ratio"
  YAML::Node value;    ///< a scalar, a sequence or a mapping
  std::string origin;  ///< "--set dgap.robot.inf_ratio=1.5", or the file it was read from
  int line{0};         ///< line in `origin` when it is a file, else 0
};

class Overrides {
 public:
  /// `--set key=value`: the value parses as YAML (scalars, flow lists and maps: `[1, 2]`).
  /// Errors about it name `origin` ("--set key=value" when empty; "--robot turtlebot2" for a
  /// preset's values). @throws InputError (naming the option) for a malformed key path or value.
  void Set(const std::string& assignment, const std::string& origin = "");
  /// `--config FILE`: every leaf of the file's mapping, with its line.
  /// @throws InputError for a missing or malformed file.
  void AddFile(const std::string& path);
  /// `--ros-params FILE` (see ros_params.hpp). Each name without an equivalent here adds one
  /// line to `warnings`. @throws InputError for a missing or malformed file.
  void AddRosParams(const std::string& path, std::vector<std::string>* warnings);
  /// Appends an entry (later entries win over earlier ones on the same key).
  void Add(OverrideEntry entry);

  bool empty() const { return entries_.empty(); }
  const std::vector<OverrideEntry>& entries() const { return entries_; }

  /// The overrides as one tree, later entries replacing earlier ones.
  YAML::Node Tree() const;
  /// Tree() as JSON (numbers and booleans as YAML reads plain scalars), written into records.
  nlohmann::json ToJson() const;
  /// Every distinct origin in order ("--set k=v", "overrides.yaml", ...), for provenance.
  std::vector<std::string> Origins() const;

  /// Merges the planner sections into `scenario->planner`, reads the `sim` and `episode`
  /// sections (strictly: unknown keys and wrong types are errors) into the configs and
  /// validates both (every violation). Does nothing when empty. @throws InputError located at
  /// the origin (see Guard).
  void Apply(sim::Scenario* scenario, sim::SimConfig* sim_config, EpisodeConfig* config) const;

  /// `error` with each of its problems whose key path an override set (the key itself, a
  /// mapping above it or a key below it; the latest such override) located at that override's
  /// origin and line; the others as they were.
  sim::InputError AtOrigin(const sim::InputError& error) const;

  /// Runs `f`, locating the InputErrors it throws at their overrides (see AtOrigin).
  template <class F>
  auto Guard(F&& f) const -> decltype(f()) {
    try {
      return f();
    } catch (const sim::InputError& e) {
      throw AtOrigin(e);
    }
  }

 private:
  std::vector<OverrideEntry> entries_;
};

/// Validates the overrides against one scenario as `dgap run` would, before a batch starts:
/// applies them, reads every planner's sections, builds each of `planners` and the world.
/// @throws InputError located at the origin.
void CheckOverrides(const Overrides& overrides, const std::string& scenario_file,
                    const std::string& map, const std::vector<std::string>& planners);

/// The `config` part of a record that `dgap run` with these overrides writes for the sim and
/// the episode loop ({"sim", "episode"} and, when not empty, "overrides"), for --resume checks.
nlohmann::json RunConfigWith(const Overrides& overrides);

}  // namespace dgap::tools
