// SPDX-License-Identifier: MIT
#pragma once

// The lower-bound baseline: drive along the global path at full speed, no obstacle avoidance.
// A holonomic robot drives straight at a carrot on the path; a differential-drive one follows
// the pure-pursuit law (Coulter 1992): the arc through the carrot, curvature κ = 2·y_R / d² for
// the carrot at (x_R, y_R) in the robot frame and d away, ω = v·κ.

#include "dgap/tools/controller.hpp"
#include "dgap/tools/planner_entry.hpp"

namespace dgap::tools {

struct PathFollowerConfig {
  double speed{1.0};        ///< cruise speed along the path [m/s]
  double lookahead{0.6};    ///< carrot distance along the path [m]
  double slow_radius{1.0};  ///< slow down linearly inside this distance of the goal [m]
  /// Drive by pure pursuit (a differential-drive robot) instead of straight at the carrot.
  bool pure_pursuit{false};
  double max_yaw_rate{1.0};  ///< pure pursuit: |ω| limit; v is lowered to keep the arc [rad/s]
};

class PathFollower final : public Controller {
 public:
  explicit PathFollower(const PathFollowerConfig& config = {});
  sim::VelocityCommand Control(const Observation& obs) override;
  std::string_view name() const override { return "path"; }

 private:
  /// The pure-pursuit command toward the carrot `to_target_W` ahead at cruise `speed`.
  sim::VelocityCommand PurePursuit(const sim::RobotState& robot, const Eigen::Vector2d& to_target_W,
                                   double speed) const;

  PathFollowerConfig config_;
  std::size_t segment_{0};  ///< index of the path segment the robot is on (never decreases)
};

/// The registry's entry for path (reads no `planner:` section; cruises at the robot's speed, by
/// pure pursuit for a diff-drive robot).
PlannerEntry PathPlannerEntry();

}  // namespace dgap::tools
