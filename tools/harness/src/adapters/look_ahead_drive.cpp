// SPDX-License-Identifier: MIT
#include "dgap/tools/adapters/look_ahead_drive.hpp"

#include <cassert>
#include <cmath>
#include <utility>

#include "dgap/tools/episode.hpp"

namespace dgap::tools {

LookAheadDrive::LookAheadDrive(std::unique_ptr<Controller> inner, const sim::RobotConfig& robot,
                               double look_ahead)
    : inner_(std::move(inner)),
      limits_{robot.max_speed, robot.min_speed, robot.max_yaw_rate},
      look_ahead_(look_ahead) {
  assert(look_ahead_ > 0.0);
}

sim::VelocityCommand LookAheadDrive::Control(const Observation& obs) {
  const sim::VelocityCommand holonomic = inner_->Control(obs);
  const double yaw = obs.robot->yaw;
  const Eigen::Vector2d h(std::cos(yaw), std::sin(yaw));
  const UnicycleCommand c = FeedbackLinearise(holonomic.v_W, yaw, look_ahead_, limits_);
  if (c.v == 0.0 && c.w != 0.0 && h.dot(holonomic.v_W) < 0.0) ++turn_in_place_;
  return sim::VelocityCommand{c.v * h, c.w};
}

void LookAheadDrive::Report(EpisodeResult* result) const {
  inner_->Report(result);
  result->counters["look_ahead_drive.turn_in_place"] = turn_in_place_;
}

}  // namespace dgap::tools
