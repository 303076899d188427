// SPDX-License-Identifier: MIT
#pragma once

// One entry of the planner registry (controllers.hpp), defined beside its adapter: the name
// `--planner` takes, what it is, the `planner:` sections it reads and how to build it.

#include <memory>
#include <string>
#include <vector>

#include "dgap/sim/scenario.hpp"
#include "dgap/sim/world.hpp"
#include "dgap/tools/controller.hpp"

namespace dgap::tools {

struct PlannerEntry {
  /// Reads the entry's sections of the scenario's `planner:` mapping over the defaults for
  /// the simulated robot, validates them and builds one controller.
  /// @throws sim::InputError naming the file, line and key of every problem.
  using Factory = std::unique_ptr<Controller> (*)(const sim::Scenario& scenario,
                                                  const sim::SimConfig& sim_config);
  /// Reads and validates the entry's sections only (no controller, no weights loaded).
  /// @throws sim::InputError as Factory.
  using Check = void (*)(const sim::Scenario& scenario, const sim::SimConfig& sim_config);

  /// How the planner drives a differential-drive robot (sim.robot.model diff_drive).
  enum class DiffDrive {
    kNative,     ///< its own non-holonomic form
    kLookAhead,  ///< its holonomic command moves the look-ahead point (LookAheadDrive)
    kRefused,    ///< holonomic only: building it for a diff-drive robot is an input error
  };

  std::string name;                   ///< "dgap", as `--planner` takes it
  std::vector<std::string> sections;  ///< the `planner:` sections it reads, in order
  Factory make{nullptr};
  Check check{nullptr};     ///< null when it reads no section
  std::string description;  ///< one line for `--help` and `dgap.planners()`
  DiffDrive diff_drive{DiffDrive::kLookAhead};
};

/// A Check from a config reader `kRead(scenario, sim_config)`: reads, validates and drops it.
template <auto kRead>
void CheckByReading(const sim::Scenario& scenario, const sim::SimConfig& sim_config) {
  static_cast<void>(kRead(scenario, sim_config));
}

}  // namespace dgap::tools
