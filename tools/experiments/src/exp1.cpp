// SPDX-License-Identifier: MIT
#include "dgap/tools/exp1.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "dgap/angles.hpp"
#include "dgap/sim/random.hpp"
#include "dgap/trajectory_generator.hpp"

namespace dgap::tools {
namespace {

Eigen::Vector2d Polar(double r, double b) { return r * Eigen::Vector2d(std::cos(b), std::sin(b)); }

GapPoint SamplePoint(sim::Rng& rng, double bearing_lo, double bearing_hi) {
  GapPoint p;
  const double bearing = rng.Uniform(bearing_lo, bearing_hi);
  p.range = rng.Uniform(0.25, 1.0);
  p.p_R = Polar(p.range, bearing);
  const double heading = rng.Uniform(0.0, kTwoPi);
  p.v_R = Polar(rng.Uniform(0.0, 1.0), heading);
  return p;
}

// Robot position on the trajectory at time t (it stays at the last pose afterwards).
Eigen::Vector2d RobotAt(const std::vector<TrajectoryPose>& traj, double t) {
  for (std::size_t i = 0; i + 1 < traj.size(); ++i) {
    if (t <= traj[i + 1].time) {
      const double span = traj[i + 1].time - traj[i].time;
      const double f = span > 0.0 ? (t - traj[i].time) / span : 1.0;
      return traj[i].p + std::clamp(f, 0.0, 1.0) * (traj[i + 1].p - traj[i].p);
    }
  }
  return traj.back().p;
}

// Smallest |d0 + w·s| for s in [0, len].
double MinDistance(const Eigen::Vector2d& d0, const Eigen::Vector2d& w, double len) {
  const double ww = w.squaredNorm();
  const double s = ww > 0.0 ? std::clamp(-d0.dot(w) / ww, 0.0, len) : 0.0;
  return (d0 + w * s).norm();
}

// Has the robot at p passed the gap with ends l, r? Either it crossed the chord between the
// ends (from the origin's side, between them) or it is farther out than both ends inside the
// gap's angular span.
bool Passed(const Eigen::Vector2d& p, const Eigen::Vector2d& l, const Eigen::Vector2d& r) {
  const Eigen::Vector2d e = l - r;
  auto side = [&](const Eigen::Vector2d& q) {
    const Eigen::Vector2d d = q - r;
    return e.x() * d.y() - e.y() * d.x();
  };
  const double along = e.squaredNorm() > 0.0 ? (p - r).dot(e) / e.squaredNorm() : -1.0;
  const bool crossed =
      side(Eigen::Vector2d::Zero()) * side(p) < 0.0 && along >= 0.0 && along <= 1.0;
  const double b = std::atan2(p.y(), p.x());
  const double b_r = std::atan2(r.y(), r.x());
  const bool inside = CcwAngle(b_r, b) <= GapSpan(l, r);
  const bool beyond = p.norm() > l.norm() && p.norm() > r.norm();
  return crossed || (inside && beyond);
}

/// The unicycle's axle behind the look-ahead point that follows `traj` exactly: ψ̇ = n·u / l for
/// L's velocity u, A = L − l·h. Samples every `step` up to `t_end` into trial->axle; returns the
/// smallest distance of the body centre to either moving gap point.
double FollowWithAxle(const std::vector<TrajectoryPose>& traj, const Gap& g, double l, double step,
                      double t_end, Exp1Trial* trial) {
  double yaw = trial->start_yaw;
  double clearance = std::numeric_limits<double>::infinity();
  const int steps = static_cast<int>(std::ceil(t_end / step));
  trial->axle.reserve(static_cast<std::size_t>(steps) + 1);
  for (int k = 0; k <= steps; ++k) {
    const double t = std::min(t_end, k * step);
    const Eigen::Vector2d h(std::cos(yaw), std::sin(yaw));
    const Eigen::Vector2d axle = RobotAt(traj, t) - l * h;
    trial->axle.push_back(axle);
    for (const GapPoint* gp : {&g.left, &g.right}) {
      clearance = std::min(clearance, (axle - (gp->p_R + gp->v_R * t)).norm());
    }
    if (k == steps) break;
    // L's velocity over the next sample (midpoint of the step, inside one segment but at a
    // corner), then ψ by the midpoint rule.
    const double dt = std::min(t_end, (k + 1) * step) - t;
    const Eigen::Vector2d u = (RobotAt(traj, t + dt) - RobotAt(traj, t)) / dt;
    const Eigen::Vector2d n(-h.y(), h.x());
    const double w0 = n.dot(u) / l;
    const double mid = yaw + 0.5 * dt * w0;
    const double w = Eigen::Vector2d(-std::sin(mid), std::cos(mid)).dot(u) / l;
    trial->max_yaw_rate = std::max(trial->max_yaw_rate, std::abs(w));
    yaw += dt * w;
  }
  return clearance;
}

}  // namespace

std::string_view Exp1OutcomeName(Exp1Outcome o) {
  switch (o) {
    case Exp1Outcome::kSuccess:
      return "success";
    case Exp1Outcome::kKinematicallyInfeasible:
      return "kinematically_infeasible";
    case Exp1Outcome::kTooNarrow:
      return "too_narrow";
    case Exp1Outcome::kCollision:
      return "collision";
    case Exp1Outcome::kNotThrough:
      return "not_through_within_horizon";
  }
  return "unknown";
}

std::string_view Exp1RobotName(Exp1Robot r) {
  return r == Exp1Robot::kDiffDrive ? "diff_drive" : "holonomic";
}

double LookAheadDistance(const Exp1Options& o) {
  return o.robot == Exp1Robot::kDiffDrive ? o.robot_radius * o.look_ahead_ratio : 0.0;
}

PlannerConfig Exp1PlannerConfig(const Exp1Options& o) {
  PlannerConfig c;
  c.robot.robot_radius = o.robot_radius;
  // The holonomic point keeps r (the robot centre) or r + l (the look-ahead point) clear.
  c.robot.inf_ratio = 1.0 + LookAheadDistance(o) / o.robot_radius;
  c.robot.max_vel_x = o.robot_speed;
  c.propagation.integrate_maxt = o.horizon;
  c.trajectory.goal_stop_radius = o.goal_stop_radius;
  return c;
}

Exp1Trial RunExp1Trial(const Exp1Options& o, const PlannerConfig& config, std::uint64_t index) {
  sim::Rng rng(sim::SplitSeed(o.seed, sim::Stream::kScenario, index));
  Exp1Trial trial;
  Gap& g = trial.gap;
  g.left = SamplePoint(rng, 0.5 * kPi, 1.5 * kPi);
  g.right = SamplePoint(rng, -0.5 * kPi, 0.5 * kPi);
  Classify(config.detection.radial_near_angle, &g);
  trial.life = PropagateGap(config, g);
  // No global path: the local waypoint lies far out on the gap's bisector.
  const double bisector =
      std::atan2(g.left.p_R.y(), g.left.p_R.x()) - 0.5 * GapSpan(g.left.p_R, g.right.p_R);
  trial.inflated = ManipulateGap(config, g, Polar(10.0, bisector));
  const double l = LookAheadDistance(o);
  if (o.robot == Exp1Robot::kDiffDrive) trial.start_yaw = rng.Uniform(-kPi, kPi);
  // The disc about the look-ahead point that holds the body already holds a gap point.
  const double start_clear = o.robot_radius + l;
  const bool start_blocked =
      l > 0.0 && std::min(g.left.p_R.norm(), g.right.p_R.norm()) < start_clear;
  if (trial.inflated.reject == RejectReason::kTooNarrow || start_blocked) {
    trial.outcome = Exp1Outcome::kTooNarrow;
    return trial;
  }
  trial.feasibility = CheckFeasibility(config, trial.inflated, trial.life, nullptr);
  if (trial.feasibility.reject != RejectReason::kNone) {
    trial.outcome = Exp1Outcome::kKinematicallyInfeasible;
    trial.infeasible_reason = trial.feasibility.reject;
    return trial;
  }
  trial.trajectory.reserve(static_cast<std::size_t>(MaxTrajectoryPoses(config)));
  GeneratePursuit(config, trial.inflated, trial.feasibility, trial.life.lifespan,
                  &trial.trajectory);
  // The ideal constant-speed robot does not stop at the end of the pursuit line: it keeps its
  // velocity until the horizon.
  std::vector<TrajectoryPose>& traj = trial.trajectory;
  const double heading = trial.feasibility.intercept.heading;
  const Eigen::Vector2d u = o.robot_speed * Eigen::Vector2d(std::cos(heading), std::sin(heading));
  const double dt = config.propagation.integrate_stept;
  while (traj.back().time < o.horizon - 1e-9) {
    const double t = std::min(o.horizon, traj.back().time + dt);
    traj.push_back(TrajectoryPose{t, u * t, heading});
  }
  const double t_end = traj.back().time;
  auto left = [&](double t) { return Eigen::Vector2d(g.left.p_R + g.left.v_R * t); };
  auto right = [&](double t) { return Eigen::Vector2d(g.right.p_R + g.right.v_R * t); };
  // Through at the first crossing of the moving gap line, or at the latest on reaching the
  // intercept point (the gap goal, which lies beyond the gap by construction).
  const double t_intercept = trial.feasibility.intercept.time;
  const double t_judge = std::min(t_end, t_intercept);
  const int steps = static_cast<int>(std::ceil(t_judge / o.judge_step));
  for (int k = 0; k <= steps; ++k) {
    const double t = std::min(t_judge, k * o.judge_step);
    if (Passed(RobotAt(traj, t), left(t), right(t))) {
      trial.pass_time = t;
      break;
    }
  }
  if (trial.pass_time < 0.0 && t_intercept <= t_end) trial.pass_time = t_intercept;
  // Exact closest approach of the robot to each moving point, per trajectory segment, up to
  // the pass time (or the end).
  const double t_check = trial.pass_time >= 0.0 ? trial.pass_time : t_end;
  double clearance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < traj.size() && traj[i].time < t_check; ++i) {
    const double t0 = traj[i].time;
    const double t1 = std::min(traj[i + 1].time, t_check);
    const double len = t1 - t0;
    const Eigen::Vector2d v_robot =
        traj[i + 1].time > t0
            ? Eigen::Vector2d((traj[i + 1].p - traj[i].p) / (traj[i + 1].time - t0))
            : Eigen::Vector2d::Zero();
    for (const GapPoint* gp : {&g.left, &g.right}) {
      const Eigen::Vector2d d0 = traj[i].p - (gp->p_R + gp->v_R * t0);
      clearance = std::min(clearance, MinDistance(d0, v_robot - gp->v_R, len));
    }
  }
  if (l > 0.0) {
    // The body is the disc about the axle: judge that instead of the look-ahead point.
    clearance = FollowWithAxle(traj, g, l, o.judge_step, t_check, &trial);
  }
  trial.min_clearance = clearance;
  if (clearance < o.robot_radius) {
    trial.outcome = Exp1Outcome::kCollision;
  } else {
    trial.outcome = trial.pass_time >= 0.0 ? Exp1Outcome::kSuccess : Exp1Outcome::kNotThrough;
  }
  return trial;
}

Exp1Summary RunExp1(const Exp1Options& options) {
  const PlannerConfig config = Exp1PlannerConfig(options);
  ValidateOrThrow(config);
  Exp1Summary s;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < options.trials; ++i) {
    const Exp1Trial t = RunExp1Trial(options, config, static_cast<std::uint64_t>(i));
    ++s.counts[static_cast<std::size_t>(t.outcome)];
    if (t.outcome == Exp1Outcome::kSuccess)
      s.max_yaw_rate = std::max(s.max_yaw_rate, t.max_yaw_rate);
    if (t.outcome == Exp1Outcome::kKinematicallyInfeasible) {
      ++s.infeasible_by_reason[static_cast<std::size_t>(t.infeasible_reason)];
    }
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace dgap::tools
