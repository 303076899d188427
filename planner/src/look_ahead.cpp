// SPDX-License-Identifier: MIT
#include "dgap/look_ahead.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "dgap/angles.hpp"

namespace dgap {

LookAheadPoint LookAheadOf(const Eigen::Vector2d& p_A, double yaw, double v, double w, double l) {
  const Eigen::Vector2d h(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d n(-h.y(), h.x());
  return LookAheadPoint{p_A + l * h, v * h + l * w * n};
}

UnicycleCommand FeedbackLinearise(const Eigen::Vector2d& u, double yaw, double l,
                                  const UnicycleLimits& limits) {
  assert(l > 0.0);
  const Eigen::Vector2d h(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d n(-h.y(), h.x());
  const double along = h.dot(u);
  const double across = n.dot(u);
  UnicycleCommand c;
  if (limits.min_speed >= 0.0 && along < 0.0) {
    // Behind a forward-only robot: turn toward u first (left on a tie).
    c.w = across >= 0.0 ? limits.max_yaw_rate : -limits.max_yaw_rate;
    return c;
  }
  c.v = std::clamp(along, limits.min_speed, limits.max_speed);
  c.w = std::clamp(across / l, -limits.max_yaw_rate, limits.max_yaw_rate);
  return c;
}

double TurnTime(double yaw, double heading, double max_yaw_rate) {
  if (!(max_yaw_rate > 0.0)) return 0.0;
  return std::abs(WrapAngle(heading - yaw)) / max_yaw_rate;
}

}  // namespace dgap
