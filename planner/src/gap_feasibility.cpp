// SPDX-License-Identifier: MIT
#include "dgap/gap_feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "dgap/angles.hpp"
#include "dgap/look_ahead.hpp"

namespace dgap {

double SpeedLimit::Along(double heading) const {
  if (shape == SpeedLimitShape::kNorm) return v_max;
  const double a = heading - axes_yaw;
  return v_max / std::max(std::abs(std::cos(a)), std::abs(std::sin(a)));
}

Intercept ParallelNavigation(const Eigen::Vector2d& p, const Eigen::Vector2d& v, double speed) {
  Intercept out;
  out.speed = speed;
  const double lambda = std::atan2(p.y(), p.x());
  const double target_speed = v.norm();
  if (target_speed < 1e-9) {
    out.feasible = speed > 0.0;
    out.time = out.feasible ? p.norm() / speed : 0.0;
    out.heading = lambda;
    return out;
  }
  const double k = speed / target_speed;
  const double theta_g = WrapAngle(std::atan2(v.y(), v.x()) - lambda);
  const double s = std::sin(theta_g) / k;
  if (!(std::abs(s) <= 1.0)) return out;
  const double theta_e = std::asin(s);
  const double closing = k * std::cos(theta_e) - std::cos(theta_g);  // closing speed / |v_g|
  if (!(closing > 0.0)) return out;
  out.feasible = true;
  out.time = p.norm() / (target_speed * closing);
  out.heading = lambda + theta_e;
  return out;
}

namespace {

// Parallel navigation at the fastest speed the limit allows along the resulting heading: one
// fixed-point step from v_max (heading h0 → speed s1 = limit along h0 → heading h1); kept when
// the limit still allows s1 along h1, else the pursuit at v_max, allowed along any heading.
Intercept FastestIntercept(const Eigen::Vector2d& p, const Eigen::Vector2d& v,
                           const SpeedLimit& limit) {
  const Intercept base = ParallelNavigation(p, v, limit.v_max);
  if (limit.shape == SpeedLimitShape::kNorm) return base;
  const double heading = base.feasible ? base.heading : std::atan2(p.y(), p.x());
  const double speed = limit.Along(heading);
  const Intercept fast = ParallelNavigation(p, v, speed);
  if (fast.feasible && limit.Along(fast.heading) >= speed - 1e-9) return fast;
  return base;
}

}  // namespace

GapFeasibility CheckFeasibility(const PlannerConfig& config, const ManipulatedGap& gap,
                                const GapLifespan& life, const ScanData* scan) {
  return CheckFeasibility(config, gap, life, scan,
                          SpeedLimit{SpeedLimitShape::kNorm, config.robot.max_vel_x, 0.0});
}

GapFeasibility CheckFeasibility(const PlannerConfig& config, const ManipulatedGap& gap,
                                const GapLifespan& life, const ScanData* scan,
                                const SpeedLimit& limit) {
  GapFeasibility f;
  if (gap.reject != RejectReason::kNone) {
    f.reject = gap.reject;
    return f;
  }
  f.intercept = FastestIntercept(gap.p_goal, gap.v_goal, limit);
  if (!f.intercept.feasible) {
    f.reject = RejectReason::kKinematicallyInfeasible;
    return f;
  }
  // A unicycle turns toward the pursuit heading (R's x axis is its heading) before it gets
  // there; 0 for a holonomic robot.
  const double turn = TurnTime(0.0, f.intercept.heading, config.robot.max_vel_theta);
  if (life.end == GapEnd::kClosed && f.intercept.time + turn > life.lifespan) {
    f.reject = RejectReason::kClosesBeforeIntercept;
    return f;
  }
  const double heading = f.intercept.heading;
  const Eigen::Vector2d u =
      f.intercept.speed * Eigen::Vector2d(std::cos(heading), std::sin(heading));
  // Up to the intercept, not the lifespan: an overlapped gap stops being one before t* (its ends
  // wrap behind the robot) while the ends keep moving and the robot keeps going.
  const double t_end = std::min(f.intercept.time, config.propagation.integrate_maxt);
  const double r_infl = InflatedRadius(config);
  const std::pair<Eigen::Vector2d, Eigen::Vector2d> ends[] = {{gap.p_left_end, gap.v_left},
                                                              {gap.p_right_end, gap.v_right}};
  for (const auto& [p, v] : ends) {
    // Closest approach of the robot u·t to the end p + v·t over [0, t_end].
    const Eigen::Vector2d w = u - v;
    const double ww = w.squaredNorm();
    const double t = ww > 0.0 ? std::clamp(p.dot(w) / ww, 0.0, t_end) : 0.0;
    if ((w * t - p).norm() < r_infl) {
      f.reject = RejectReason::kEndsInTheWay;
      return f;
    }
  }
  f.terminal_goal = gap.p_goal + gap.v_goal * std::min(f.intercept.time, life.lifespan);
  if (scan != nullptr) {
    const double margin = config.scoring.max_pose_to_scan_dist;
    const double d = f.terminal_goal.norm();
    const double free = scan->RangeAt(std::atan2(f.terminal_goal.y(), f.terminal_goal.x()));
    if (free < d + margin && d > 1e-9) {
      f.terminal_goal *= std::max(0.0, free - margin) / d;
    }
  }
  return f;
}

}  // namespace dgap
