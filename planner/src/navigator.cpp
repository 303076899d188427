// SPDX-License-Identifier: MIT
#include "dgap/navigator.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "dgap/look_ahead.hpp"
#include "require_field.hpp"

namespace dgap {

namespace {

Eigen::Matrix2d Rotation(double yaw) { return Eigen::Rotation2Dd(yaw).toRotationMatrix(); }

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Appends without ever growing the buffer (statistics stop at capacity).
void PushSample(std::vector<double>* samples, double value) {
  if (samples->size() < samples->capacity()) samples->push_back(value);
}

}  // namespace

Violations Validate(const NavigatorConfig& config) {
  // Keys below the overrides' sections, as ToJson and the readers name them: `dgap` (the
  // planner), `mpc`, `projection` and `controller` (the navigator's own fields).
  Violations errors = Prefixed("dgap", dgap::Validate(config.planner));
  Append(Prefixed("mpc", mpc::Validate(config.mpc)), &errors);
  Append(Prefixed("projection", dgap::Validate(config.projection)), &errors);
  Violations own;
  auto require = [&](bool ok, const char* name, const char* rule, auto value) {
    detail::Require(ok, name, rule, value, &own);
  };
  require(config.scan_rate > 0.0, "scan_rate", "> 0", config.scan_rate);
  require(config.plan_rate > 0.0, "plan_rate", "> 0", config.plan_rate);
  require(config.control_period > 0.0, "control_period", "> 0", config.control_period);
  require(config.mpc_every >= 1, "mpc_every", ">= 1", config.mpc_every);
  // The held command follows the MPC's first stage.
  require(config.mpc_every * config.control_period <= config.mpc.dt + 1e-9, "mpc_every",
          "<= mpc.dt / control_period", config.mpc_every);
  require(config.goal_approach_range >= 0.0, "goal_approach_range", ">= 0",
          config.goal_approach_range);
  require(config.trajectory_extension >= 0.0, "trajectory_extension", ">= 0",
          config.trajectory_extension);
  require(config.recovery_stuck_time >= 0.0, "recovery_stuck_time", ">= 0",
          config.recovery_stuck_time);
  require(config.recovery_stuck_radius > 0.0, "recovery_stuck_radius", "> 0",
          config.recovery_stuck_radius);
  require(config.recovery_backout_time > 0.0, "recovery_backout_time", "> 0",
          config.recovery_backout_time);
  require(std::isfinite(config.min_vel_x) && config.min_vel_x <= 0.0, "min_vel_x", "<= 0",
          config.min_vel_x);
  require(config.max_scan_points > 0, "max_scan_points", "> 0", config.max_scan_points);
  require(config.max_timing_samples > 0, "max_timing_samples", "> 0", config.max_timing_samples);
  Append(Prefixed("controller", std::move(own)), &errors);
  return errors;
}

namespace {

/// The clearance the MPC's barriers scale: r_infl about the robot centre; for a unicycle's
/// look-ahead point, r + l, the disc about it that holds the body (look_ahead.hpp).
double ControlledRadius(const PlannerConfig& c) {
  const double r_infl = InflatedRadius(c);
  return c.robot.max_vel_theta > 0.0 ? c.robot.robot_radius + r_infl : r_infl;
}

/// Direction samples of the look-ahead reference: positions this far apart in time [s].
constexpr double kDirectionStep = 0.1;

}  // namespace

Navigator::Navigator(const NavigatorConfig& config)
    : config_(config),
      planner_(config.planner),
      solver_(config.mpc, ControlledRadius(config.planner)) {
  ThrowIfInvalid("navigator", Validate(config_));
  const auto points = static_cast<std::size_t>(config_.max_scan_points);
  points_W_.reserve(points);
  points_F_.reserve(points);
  moving_W_.reserve(points);
  moving_F_.reserve(points);
  const auto n = static_cast<std::size_t>(config_.mpc.horizon_steps);
  p_des_F_.reserve(n);
  prediction_W_.reserve(n + 1);
  trajectory_W_.reserve(static_cast<std::size_t>(HorizonSteps(config_.planner) + 2));
  stats_.mpc_times.reserve(static_cast<std::size_t>(config_.max_timing_samples));
  stats_.perception_times.reserve(static_cast<std::size_t>(config_.max_timing_samples));
  solver_.Reset();
}

void Navigator::OnScan(const NavigatorInput& in) {
  const auto start = std::chrono::steady_clock::now();
  const ScanView& scan = in.scan;
  const Eigen::Matrix2d R_WR = Rotation(in.yaw);

  EgoState ego;
  ego.v_R = R_WR.transpose() * in.v_W;
  ego.a_R = R_WR.transpose() * in.a_W;
  ego.yaw_rate = in.yaw_rate;
  ego.p_OR = in.p_W;
  ego.yaw_OR = in.yaw;
  const ScanStatus status = planner_.UpdateScan(scan, ego, in.time);
  if (status != ScanStatus::kOk && status != ScanStatus::kRepaired) ++stats_.scans_rejected;

  // Returns in W, for the MPC barriers and the filter between scans.
  scan_p_W_ = in.p_W;
  scan_yaw_ = in.yaw;
  ScanToWorldPoints(scan, in.p_W, in.yaw, &points_W_);
  scan_time_ = in.time;
  moving_W_.clear();
  for (const MovingReturn& m : planner_.moving_returns_R()) {
    if (moving_W_.size() == moving_W_.capacity()) break;
    moving_W_.push_back(MovingReturn{in.p_W + R_WR * m.p, R_WR * m.v});
  }
  PushSample(&stats_.perception_times, Seconds(start));
}

NavigatorPlan Navigator::Plan(const NavigatorInput& in) {
  const PlanResult& plan = planner_.Plan(PlanInputs{in.global_path_W});
  last_plan_ = &plan;
  ++stats_.plan_status[static_cast<std::size_t>(plan.status)];
  trajectory_W_.clear();
  for (const TrajectoryPose& pose : plan.trajectory_O) {
    if (trajectory_W_.size() == trajectory_W_.capacity()) break;
    trajectory_W_.push_back(pose);  // O is W
  }
  TrackGap(plan);
  const bool stopped =
      plan.status == PlanStatus::kStandStill || plan.status == PlanStatus::kNoTrajectory;
  tail_v_W_.setZero();
  if (Recovering(in)) {
    FillBackOut();
    return NavigatorPlan{plan.status, false};
  }
  if (stopped && GoalInSight(in)) {
    FillGoalApproach(in);
    ++stats_.goal_approaches;
    return NavigatorPlan{plan.status, true};
  }
  if (plan.status == PlanStatus::kFollowingGap || plan.status == PlanStatus::kFollowingPath) {
    tail_v_W_ = TailVelocity(in.goal_W);
  }
  return NavigatorPlan{plan.status, false};
}

void Navigator::TrackGap(const PlanResult& plan) {
  const PlanDebug& debug = plan.debug;
  if (plan.trajectory_O.empty()) {
    gap_ = FollowedGap{};
    return;
  }
  // A switch adopts the best candidate; otherwise the kept trajectory's gap stays the same.
  if (debug.selection != SwitchReason::kKept) {
    gap_ = FollowedGap{};
    const int best = debug.selected_candidate;
    if (best >= 0 && best < static_cast<int>(debug.candidates.size())) {
      const int k = debug.candidates[static_cast<std::size_t>(best)].gap;
      if (k >= 0 && k < static_cast<int>(debug.simplified_gaps.size())) {
        const Gap& g = debug.simplified_gaps[static_cast<std::size_t>(k)];
        gap_.left_id = g.left.model_id;
        gap_.right_id = g.right.model_id;
      }
    }
  }
  gap_.valid = false;
  if (gap_.left_id < 0 && gap_.right_id < 0) return;
  const std::size_t n = std::min(debug.simplified_gaps.size(), debug.gaps.size());
  for (std::size_t k = 0; k < n; ++k) {
    const Gap& g = debug.simplified_gaps[k];
    if (g.left.model_id != gap_.left_id || g.right.model_id != gap_.right_id) continue;
    const ManipulatedGap& m = debug.gaps[k].manipulated;
    if (m.reject != RejectReason::kNone) return;
    // Ends are in R at the scan; W is O, and the scan pose is the last ego pose.
    const Eigen::Matrix2d R_WR = Rotation(scan_yaw_);
    gap_.p_left_W = scan_p_W_ + R_WR * m.p_left;
    gap_.p_right_W = scan_p_W_ + R_WR * m.p_right;
    gap_.v_left_W = R_WR * m.v_left;
    gap_.v_right_W = R_WR * m.v_right;
    gap_.time = plan.scan_time;
    gap_.valid = true;
    return;
  }
}

bool Navigator::GoalInSight(const NavigatorInput& in) const {
  const ScanView& scan = in.scan;
  const Eigen::Vector2d to_goal_R = Rotation(in.yaw).transpose() * (in.goal_W - in.p_W);
  const double d = to_goal_R.norm();
  if (d > config_.goal_approach_range || d > scan.range_max || scan.ranges.empty()) return false;
  const double r_infl = solver_.qp().barrier_radius();
  const Eigen::Vector2d u = to_goal_R / std::max(d, 1e-9);
  // Every return must keep the MPC's clearance from the segment robot → goal.
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (!std::isfinite(r) || r < scan.range_min) continue;
    const double bearing = scan.angle_min + scan.angle_increment * static_cast<double>(i);
    const Eigen::Vector2d p(r * std::cos(bearing), r * std::sin(bearing));
    const double along = std::clamp(p.dot(u), 0.0, d);
    if ((p - along * u).norm() < r_infl) return false;
  }
  return true;
}

void Navigator::FillGoalApproach(const NavigatorInput& in) {
  const Eigen::Vector2d start = in.p_W;
  const Eigen::Vector2d delta = in.goal_W - start;
  // At the fastest speed the per-axis limit (the MPC's, the robot's) allows along the line.
  const double along = delta.cwiseAbs().maxCoeff();
  const double duration = along / config_.mpc.v_max;
  const double step = config_.planner.propagation.integrate_stept;
  const double yaw = std::atan2(delta.y(), delta.x());
  trajectory_W_.clear();
  for (double t = 0.0; trajectory_W_.size() < trajectory_W_.capacity(); t += step) {
    const double s = std::min(1.0, duration > 0.0 ? t / duration : 1.0);
    trajectory_W_.push_back(TrajectoryPose{in.time + t, start + s * delta, yaw});
    if (s >= 1.0) break;
  }
  gap_ = FollowedGap{};
}

bool Navigator::Recovering(const NavigatorInput& in) {
  if (!(config_.recovery_stuck_time > 0.0)) return false;
  if (in.time < backout_until_) return true;
  const double radius = config_.recovery_stuck_radius;
  if (anchor_time_ < 0.0 || (in.p_W - anchor_p_W_).norm() > radius) {
    anchor_p_W_ = in.p_W;
    anchor_time_ = in.time;
    return false;
  }
  if (in.time - anchor_time_ < config_.recovery_stuck_time) return false;
  if ((in.goal_W - in.p_W).norm() <= radius || in.scan.ranges.empty()) return false;
  // Stuck: back out along one line, then give the planner a whole stuck_time again.
  ++stats_.recoveries;
  StartBackOut(in);
  backout_until_ = in.time + config_.recovery_backout_time;
  anchor_p_W_ = in.p_W;
  anchor_time_ = backout_until_;
  return true;
}

void Navigator::StartBackOut(const NavigatorInput& in) {
  // The most open direction: the bearing whose smallest range over a ±20° window is largest
  // (no return counts as range_max); the first such bearing on a tie.
  const ScanView& scan = in.scan;
  const int n = static_cast<int>(scan.ranges.size());
  const int half = std::max(1, static_cast<int>(std::ceil(0.35 / scan.angle_increment)));
  auto range = [&](int i) {
    const double r = scan.ranges[static_cast<std::size_t>(((i % n) + n) % n)];
    return std::isfinite(r) && IsReturn(r, scan.range_max) ? r : scan.range_max;
  };
  int best = 0;
  double best_clearance = -1.0;
  for (int i = 0; i < n; ++i) {
    double clearance = scan.range_max;
    for (int k = -half; k <= half; ++k) clearance = std::min(clearance, range(i + k));
    if (clearance > best_clearance) {
      best_clearance = clearance;
      best = i;
    }
  }
  const double bearing_W = in.yaw + scan.angle_min + scan.angle_increment * best;
  // Never past half the open space, at most what the back-out time covers.
  const double speed = config_.planner.trajectory.stall_speed;
  const double length = std::min(0.5 * best_clearance, speed * config_.recovery_backout_time);
  backout_start_p_W_ = in.p_W;
  backout_start_time_ = in.time;
  backout_v_W_ = speed * Eigen::Vector2d(std::cos(bearing_W), std::sin(bearing_W));
  backout_duration_ = length / speed;
}

void Navigator::FillBackOut() {
  const double step = config_.planner.propagation.integrate_stept;
  const double yaw = std::atan2(backout_v_W_.y(), backout_v_W_.x());
  trajectory_W_.clear();
  for (double t = 0.0; trajectory_W_.size() < trajectory_W_.capacity(); t += step) {
    const double s = std::min(t, backout_duration_);
    trajectory_W_.push_back(
        TrajectoryPose{backout_start_time_ + s, backout_start_p_W_ + s * backout_v_W_, yaw});
    if (s >= backout_duration_) break;
  }
  gap_ = FollowedGap{};
}

Eigen::Vector2d Navigator::TailVelocity(const Eigen::Vector2d& goal_W) const {
  const auto& traj = trajectory_W_;
  if (traj.size() < 2) return Eigen::Vector2d::Zero();
  const TrajectoryPose& a = traj[traj.size() - 2];
  const TrajectoryPose& b = traj.back();
  const double span = b.time - a.time;
  if (!(span > 1e-6)) return Eigen::Vector2d::Zero();
  if ((b.p - goal_W).norm() <= config_.planner.trajectory.goal_stop_radius) {
    return Eigen::Vector2d::Zero();
  }
  return (b.p - a.p) / span;
}

Eigen::Vector2d Navigator::TrajectoryPositionAt(double time) const {
  const auto& traj = trajectory_W_;
  if (time > traj.back().time) {
    const double beyond = std::min(time - traj.back().time, config_.trajectory_extension);
    return traj.back().p + beyond * tail_v_W_;
  }
  if (time <= traj.front().time) return traj.front().p;
  for (std::size_t i = 1; i < traj.size(); ++i) {
    if (time <= traj[i].time) {
      const double span = traj[i].time - traj[i - 1].time;
      const double s = span > 0.0 ? (time - traj[i - 1].time) / span : 1.0;
      return traj[i - 1].p + s * (traj[i].p - traj[i - 1].p);
    }
  }
  return traj.back().p;
}

Eigen::Vector2d Navigator::ReferenceAt(double time, double yaw) const {
  const Eigen::Vector2d p = TrajectoryPositionAt(time);
  if (!unicycle()) return p;
  const Eigen::Vector2d ahead = TrajectoryPositionAt(time + kDirectionStep) - p;
  const double n = ahead.norm();
  const Eigen::Vector2d dir =
      n > 1e-6 ? Eigen::Vector2d(ahead / n) : Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
  return p + look_ahead_distance() * dir;
}

double Navigator::look_ahead_distance() const {
  return unicycle() ? InflatedRadius(config_.planner) : 0.0;
}

Eigen::Vector2d Navigator::HeldCommand(double time, double dt_control) const {
  if (!solve_ok_) return solve_fallback_;
  // One control period ahead on the first stage, as the MPC's own v_cmd = v_0 + a_0·Δt.
  const Eigen::Vector2d v = solve_v0_ + solve_a0_ * (time - solve_time_ + dt_control);
  return v.cwiseMax(-config_.mpc.v_max).cwiseMin(config_.mpc.v_max);
}

Eigen::Vector2d Navigator::TrackTrajectory(const NavigatorInput& in, double dt_control) {
  if (have_solve_ && controls_since_solve_ + 1 < config_.mpc_every) {
    ++controls_since_solve_;
    ++stats_.held_commands;
    return HeldCommand(in.time, dt_control);
  }
  p_des_F_.clear();
  for (int k = 1; k <= config_.mpc.horizon_steps; ++k) {
    p_des_F_.push_back(ReferenceAt(in.time + k * config_.mpc.dt, in.yaw) - in.p_W);
  }
  mpc::MpcInputs inputs;
  inputs.x0 << 0.0, 0.0, in.v_W.x(), in.v_W.y();
  inputs.p_des = p_des_F_;
  if (gap_.valid) {
    const double age = in.time - gap_.time;
    inputs.gap = mpc::GapCone{gap_.p_left_W + age * gap_.v_left_W - in.p_W,
                              gap_.p_right_W + age * gap_.v_right_W - in.p_W};
  }
  inputs.obstacles = points_F_;
  inputs.v_prev_cmd = v_prev_cmd_W_;
  // The next solve is mpc_every control periods away: the warm-start shift and the braking
  // fallback's step.
  inputs.dt_control = dt_control * config_.mpc_every;
  const mpc::MpcResult& result = solver_.Solve(inputs);
  ++stats_.mpc_status[static_cast<std::size_t>(result.status)];
  if (result.active_set) ++stats_.active_set_solves;
  PushSample(&stats_.mpc_times, result.solve_time);
  last_source_ =
      mpc::HasSolution(result.status) ? CommandSource::kMpc : CommandSource::kMpcFallback;
  prediction_W_.clear();
  for (const mpc::State& x : result.states) {
    if (prediction_W_.size() == prediction_W_.capacity()) break;
    prediction_W_.push_back(in.p_W + x.head<2>());
  }
  have_solve_ = true;
  controls_since_solve_ = 0;
  solve_time_ = in.time;
  solve_ok_ = mpc::HasSolution(result.status);
  solve_v0_ = in.v_W;
  solve_a0_ = result.inputs.front();
  solve_fallback_ = result.v_cmd;
  return HeldCommand(in.time, dt_control);
}

Eigen::Vector2d Navigator::Control(const NavigatorInput& in) {
  if (!unicycle()) return ControlPoint(in);
  const double l = look_ahead_distance();
  const Eigen::Vector2d h(std::cos(in.yaw), std::sin(in.yaw));
  const LookAheadPoint point = LookAheadOf(in.p_W, in.yaw, in.v_W.dot(h), in.yaw_rate, l);
  NavigatorInput at_point = in;
  at_point.p_W = point.p;
  at_point.v_W = point.v;
  const Eigen::Vector2d u = ControlPoint(at_point);
  const UnicycleLimits limits{config_.planner.robot.max_vel_x, config_.min_vel_x,
                              config_.planner.robot.max_vel_theta};
  const UnicycleCommand c = FeedbackLinearise(u, in.yaw, l, limits);
  if (c.v == 0.0 && c.w != 0.0 && h.dot(u) < 0.0) ++stats_.turn_in_place_commands;
  yaw_rate_cmd_ = c.w;
  return c.v * h;
}

Eigen::Vector2d Navigator::ControlPoint(const NavigatorInput& in) {
  const double measured = in.time - last_control_time_;
  const double dt_control =
      last_control_time_ >= 0.0 && measured > 0.0 ? measured : config_.control_period;
  last_control_time_ = in.time;

  points_F_.clear();
  for (const Eigen::Vector2d& p : points_W_) points_F_.push_back(p - in.p_W);
  moving_F_.clear();
  const double age = in.time - scan_time_;
  for (const MovingReturn& m : moving_W_) {
    moving_F_.push_back(MovingReturn{m.p + age * m.v - in.p_W, m.v});
  }

  Eigen::Vector2d v_F = Eigen::Vector2d::Zero();
  if (!trajectory_W_.empty()) {
    v_F = TrackTrajectory(in, dt_control);
  } else {
    solver_.Reset();  // the next trajectory starts a fresh horizon
    have_solve_ = false;
    prediction_W_.clear();
    v_F = RepulsionCommand(points_F_, config_.projection);
    last_source_ = CommandSource::kRepulsion;
    ++stats_.repulsion_commands;
  }
  // F is world-aligned, so the filter's per-axis speed limit is the robot's.
  const SafetyFilterResult filtered =
      ApplyProjectionOperator(v_F, points_F_, moving_F_, config_.projection);
  if (filtered.active) ++stats_.filter_active;
  if (filtered.moving_active) ++stats_.filter_moving_active;
  if (filtered.escape_active) ++stats_.filter_escape_active;
  if (filtered.clipped) ++stats_.filter_clipped;
  Eigen::Vector2d v_W = filtered.v_safe;
  if (!v_W.allFinite()) {
    ++stats_.nonfinite_commands;
    v_W.setZero();
  }
  v_prev_cmd_W_ = v_W;
  return v_W;
}

}  // namespace dgap
