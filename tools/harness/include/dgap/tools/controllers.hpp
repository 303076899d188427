// SPDX-License-Identifier: MIT
#pragma once

// The registry of local planners the episode runner can drive: one table of PlannerEntry
// (name, `planner:` sections, factory, description), each entry defined beside its adapter in
// adapters/. The CLI's `--planner(s)` check and help, the override sections check, the bench
// and the Python package's `dgap.planners()` all read it.

#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "dgap/sim/scenario.hpp"
#include "dgap/sim/world.hpp"
#include "dgap/tools/config_section.hpp"
#include "dgap/tools/controller.hpp"
#include "dgap/tools/planner_entry.hpp"

namespace dgap::tools {

/// Every planner, in display order.
const std::vector<PlannerEntry>& Planners();

/// The entries' names, in display order.
std::vector<std::string> ControllerNames();

/// Every section any planner reads, in first-use order (a scenario's `planner:` may name only
/// these).
std::vector<std::string> PlannerSections();

/// "" for a known planner name, else "unknown planner 'x'; available: dgap, pgap, …".
std::string UnknownPlannerMessage(const std::string& name);

/// One line per planner, "name  description", for `--help`.
std::string PlannersHelp();

/// Reads and validates every planner's `planner:` sections of the scenario (all of them,
/// whichever planner later runs), each once. @throws InputError listing every planner's
/// problems, each naming the file, line and key.
void CheckPlannerOverrides(const sim::Scenario& scenario, const sim::SimConfig& sim_config);

/// Builds the named controller for one episode: checks that every top-level `planner:` section
/// is known and reads that planner's sections only. @throws InputError (key `--planner`) for an
/// unknown name, or naming the file, line and key of bad overrides.
std::unique_ptr<Controller> MakeController(const std::string& name, const sim::Scenario& scenario,
                                           const sim::SimConfig& sim_config);

/// The scenario's planner overrides: its file's block with the tools' overrides merged over it
/// (a null node when there are none); keys from the file keep its lines.
/// @throws InputError naming the scenario file.
YAML::Node PlannerOverrides(const sim::Scenario& scenario);

/// The line of `key_path` ("dgap.robot.inf_ratio", below `planner:`) in the scenario file: the
/// deepest of its keys the scenario writes, the `planner:` line when it writes none of them.
int PlannerKeyLine(const sim::Scenario& scenario, const std::string& key_path);

/// @throws InputError listing every violation (keys below `planner:`) at its scenario line.
void ThrowIfPlannerViolated(const sim::Scenario& scenario, const Violations& violations);

/// `config` with the scenario's sections applied by `apply(node, file, &config)`, validated by
/// its Validate (keys below `planner:`, "dwa.sim_time"). @throws InputError.
template <class Config, class ApplyFn>
Config ReadPlannerConfig(const sim::Scenario& scenario, Config config, ApplyFn&& apply) {
  apply(PlannerOverrides(scenario), scenario.source, &config);
  ThrowIfPlannerViolated(scenario, Validate(config));
  return config;
}

/// A baseline's config that is the one section `section` of `planner:` (keys of its Validate
/// below the section): `config` with that section read and validated. @throws InputError.
template <class Config>
Config ReadBaselineConfig(const sim::Scenario& scenario, Config config, const char* section) {
  ReadPlannerSection(PlannerOverrides(scenario), scenario.source, section, &config);
  ThrowIfPlannerViolated(scenario, Prefixed(section, Validate(config)));
  return config;
}

/// A Factory building ControllerT from `kRead`'s config (and the laser's beam count, for the
/// baselines that size their scan buffers by it).
template <class ControllerT, auto kRead>
std::unique_ptr<Controller> MakeFrom(const sim::Scenario& scenario,
                                     const sim::SimConfig& sim_config) {
  if constexpr (std::is_constructible_v<ControllerT, decltype(kRead(scenario, sim_config)), int>) {
    return std::make_unique<ControllerT>(kRead(scenario, sim_config), sim_config.laser.beams);
  } else {
    return std::make_unique<ControllerT>(kRead(scenario, sim_config));
  }
}

/// The entry of a planner whose controller ControllerT is built from `kRead`'s config.
template <class ControllerT, auto kRead>
PlannerEntry EntryOf(std::string name, std::vector<std::string> sections, std::string what) {
  return {std::move(name), std::move(sections), &MakeFrom<ControllerT, kRead>,
          &CheckByReading<kRead>, std::move(what)};
}

}  // namespace dgap::tools
