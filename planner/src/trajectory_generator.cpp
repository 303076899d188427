// SPDX-License-Identifier: MIT
#include "dgap/trajectory_generator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dgap {
namespace {

// Earliest t ≥ 0 with |u·t − g| ≤ radius, or +∞.
double TimeWithin(const Eigen::Vector2d& u, const Eigen::Vector2d& g, double radius) {
  const double c = g.squaredNorm() - radius * radius;
  if (c <= 0.0) return 0.0;
  const double a = u.squaredNorm();
  const double b = u.dot(g);
  const double disc = b * b - a * c;
  if (a <= 0.0 || b <= 0.0 || disc < 0.0) return std::numeric_limits<double>::infinity();
  return (b - std::sqrt(disc)) / a;
}

// A line from the origin with velocity u, sampled on the dt grid up to `t_end` (plus a pose
// exactly at t_end). `past` (t, p) → true stops after that pose.
template <class PastFn>
void SampleLine(const PlannerConfig& config, const Eigen::Vector2d& u, double t_end, PastFn past,
                std::vector<TrajectoryPose>* out) {
  out->clear();
  const double dt = config.propagation.integrate_stept;
  const double yaw = u.squaredNorm() > 0.0 ? std::atan2(u.y(), u.x()) : 0.0;
  for (int k = 0;; ++k) {
    double t = dt * k;
    const bool last = t >= t_end - 1e-9;
    if (last) t = t_end;
    const Eigen::Vector2d p = u * t;
    if (!PushBounded(out, TrajectoryPose{t, p, yaw})) return;
    if (last || (k > 0 && past(t, p))) return;
  }
}

}  // namespace

int MaxTrajectoryPoses(const PlannerConfig& config) { return HorizonSteps(config) + 2; }

void GeneratePursuit(const PlannerConfig& config, const ManipulatedGap& gap,
                     const GapFeasibility& feasibility, double lifespan,
                     std::vector<TrajectoryPose>* out) {
  const double heading = feasibility.intercept.heading;
  const Eigen::Vector2d u =
      feasibility.intercept.speed * Eigen::Vector2d(std::cos(heading), std::sin(heading));
  const double t_max = std::min(lifespan, config.propagation.integrate_maxt);
  const double t_stop =
      TimeWithin(u, feasibility.terminal_goal, config.trajectory.goal_stop_radius);
  auto past = [&](double t, const Eigen::Vector2d& p) {
    const double r = p.norm();
    return r > (gap.p_left + gap.v_left * t).norm() && r > (gap.p_right + gap.v_right * t).norm();
  };
  SampleLine(config, u, std::min(t_max, t_stop), past, out);
}

void GenerateGoToGoal(const PlannerConfig& config, const Eigen::Vector2d& goal_R,
                      std::vector<TrajectoryPose>* out) {
  GenerateGoToGoal(config, goal_R, config.robot.max_vel_x, out);
}

void GenerateGoToGoal(const PlannerConfig& config, const Eigen::Vector2d& goal_R, double v,
                      std::vector<TrajectoryPose>* out) {
  const double d = goal_R.norm();
  const Eigen::Vector2d u = d > 1e-12 ? Eigen::Vector2d(goal_R * (v / d)) : Eigen::Vector2d::Zero();
  const double reach = std::max(0.0, d - config.trajectory.go_to_goal_stop_radius) / v;
  SampleLine(
      config, u, std::min(reach, config.propagation.integrate_maxt),
      [](double, const Eigen::Vector2d&) { return false; }, out);
}

void GenerateStandStill(const PlannerConfig& config, std::vector<TrajectoryPose>* out) {
  SampleLine(
      config, Eigen::Vector2d::Zero(), config.propagation.integrate_maxt,
      [](double, const Eigen::Vector2d&) { return false; }, out);
}

}  // namespace dgap
