// SPDX-License-Identifier: MIT
#pragma once

// The registry of local planners the episode runner can drive: name → Controller.

#include <memory>
#include <string>
#include <vector>

#include "dgap/sim/scenario.hpp"
#include "dgap/sim/world.hpp"
#include "dgap/tools/controller.hpp"

namespace dgap::tools {

/// Names accepted by MakeController, in display order.
std::vector<std::string> ControllerNames();

/// Reads and validates every planner's `planner:` sections of the scenario (all of them,
/// whichever planner later runs). @throws InputError naming the file, line and key.
void CheckPlannerOverrides(const sim::Scenario& scenario, const sim::SimConfig& sim_config);

/// Builds the named controller for one episode. @throws InputError for an unknown name or bad
/// planner overrides in the scenario.
std::unique_ptr<Controller> MakeController(const std::string& name, const sim::Scenario& scenario,
                                           const sim::SimConfig& sim_config);

}  // namespace dgap::tools
