// SPDX-License-Identifier: MIT
#pragma once

// The lower-bound baseline: drive along the global path at full speed, no obstacle avoidance.

#include "dgap/tools/controller.hpp"
#include "dgap/tools/planner_entry.hpp"

namespace dgap::tools {

struct PathFollowerConfig {
  double speed{1.0};        ///< cruise speed along the path [m/s]
  double lookahead{0.6};    ///< carrot distance along the path [m]
  double slow_radius{1.0};  ///< slow down linearly inside this distance of the goal [m]
};

class PathFollower final : public Controller {
 public:
  explicit PathFollower(const PathFollowerConfig& config = {});
  sim::VelocityCommand Control(const Observation& obs) override;
  std::string_view name() const override { return "path"; }

 private:
  PathFollowerConfig config_;
  std::size_t segment_{0};  ///< index of the path segment the robot is on (never decreases)
};

/// The registry's entry for path (reads no `planner:` section; cruises at the robot's speed).
PlannerEntry PathPlannerEntry();

}  // namespace dgap::tools
