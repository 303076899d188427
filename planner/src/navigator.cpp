// SPDX-License-Identifier: MIT
#include "dgap/tools/dgap_controller.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "dgap/sim/yaml_reader.hpp"
#include "dgap/tools/episode.hpp"

namespace dgap::tools {

namespace {

/// Calls `visit(key, field)` for every MPC field (one list for YAML, JSON and messages).
template <class Config, class Visitor>
void VisitMpcFields(Config& c, Visitor&& visit) {
  visit("horizon_steps", c.horizon_steps);
  visit("dt", c.dt);
  visit("q_position", c.q_position);
  visit("qf_position", c.qf_position);
  visit("r_acceleration", c.r_acceleration);
  visit("v_max", c.v_max);
  visit("a_max", c.a_max);
  visit("barrier_gamma", c.barrier_gamma);
  visit("num_barrier_points", c.num_barrier_points);
  visit("barrier_range", c.barrier_range);
  visit("r_infl", c.r_infl);
  visit("active_set_changes", c.active_set_changes);
  visit("max_iter", c.max_iter);
  visit("max_cpu_time", c.max_cpu_time);
  visit("tol", c.tol);
}

template <class Config, class Visitor>
void VisitProjectionFields(Config& c, Visitor&& visit) {
  visit("r_unity", c.r_unity);
  visit("r_zero", c.r_zero);
  visit("v_max", c.v_max);
  visit("repulsion_range", c.repulsion_range);
  visit("repulsion_gain", c.repulsion_gain);
  visit("moving_returns", c.moving_returns);
  visit("escape_horizon", c.escape_horizon);
  visit("escape_agent_width", c.escape_agent_width);
}

template <class Config, class Visitor>
void VisitControllerFields(Config& c, Visitor&& visit) {
  visit("control_period", c.control_period);
  visit("mpc_every", c.mpc_every);
  visit("goal_approach_range", c.goal_approach_range);
  visit("max_scan_points", c.max_scan_points);
  visit("max_timing_samples", c.max_timing_samples);
}

const char* PlanStatusName(dgap::PlanStatus status) {
  switch (status) {
    case dgap::PlanStatus::kFollowingGap:
      return "following_gap";
    case dgap::PlanStatus::kGoToGoal:
      return "go_to_goal";
    case dgap::PlanStatus::kFollowingPath:
      return "following_path";
    case dgap::PlanStatus::kStandStill:
      return "stand_still";
    case dgap::PlanStatus::kNoTrajectory:
      return "no_trajectory";
    case dgap::PlanStatus::kNoScan:
      return "no_scan";
    case dgap::PlanStatus::kNoGlobalPath:
      return "no_global_path";
  }
  return "unknown";
}

/// Reads every field of a flat section with `visit_fields`, then rejects unknown keys.
template <class Section, class VisitFieldsFn>
void ReadSection(sim::YamlMap& parent, const std::string& key, Section* section,
                 VisitFieldsFn&& visit_fields) {
  if (!parent.Has(key)) return;
  sim::YamlMap map = parent.Map(key);
  visit_fields(*section, [&](const char* name, auto& field) {
    field = map.Get<std::remove_reference_t<decltype(field)>>(name, field);
  });
  map.Finish();
}

/// PlannerConfig keys are "section.name": one nested mapping per section.
void ReadPlannerSection(sim::YamlMap& parent, PlannerConfig* planner) {
  if (!parent.Has("dgap")) return;
  sim::YamlMap dgap = parent.Map("dgap");
  std::vector<std::string> sections;
  VisitFields(*planner, [&](const char* key, auto&) {
    const std::string k = key;
    const std::string section = k.substr(0, k.find('.'));
    if (std::find(sections.begin(), sections.end(), section) == sections.end()) {
      sections.push_back(section);
    }
  });
  for (const std::string& section : sections) {
    if (!dgap.Has(section)) continue;
    sim::YamlMap map = dgap.Map(section);
    VisitFields(*planner, [&](const char* key, auto& field) {
      const std::string k = key;
      if (k.substr(0, k.find('.')) != section) return;
      field = map.Get<std::remove_reference_t<decltype(field)>>(k.substr(k.find('.') + 1), field);
    });
    map.Finish();
  }
  dgap.Finish();
}

Eigen::Matrix2d Rotation(double yaw) { return Eigen::Rotation2Dd(yaw).toRotationMatrix(); }

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Appends without ever growing the buffer (statistics stop at capacity).
void PushSample(std::vector<double>* samples, double value) {
  if (samples->size() < samples->capacity()) samples->push_back(value);
}

}  // namespace

std::vector<std::string> Validate(const DgapControllerConfig& config) {
  std::vector<std::string> errors = dgap::Validate(config.planner);
  for (auto& e : mpc::Validate(config.mpc)) errors.push_back(std::move(e));
  for (auto& e : dgap::Validate(config.projection)) errors.push_back("projection." + e);
  if (!(config.control_period > 0.0)) errors.push_back("controller.control_period must be > 0");
  if (config.mpc_every < 1) errors.push_back("controller.mpc_every must be >= 1");
  if (config.mpc_every * config.control_period > config.mpc.dt + 1e-9) {
    errors.push_back(
        "controller.mpc_every × control_period must not exceed mpc.dt (the held "
        "command follows the MPC's first stage)");
  }
  if (!(config.goal_approach_range >= 0.0)) {
    errors.push_back("controller.goal_approach_range must be >= 0");
  }
  if (config.max_scan_points <= 0) errors.push_back("controller.max_scan_points must be > 0");
  if (config.max_timing_samples <= 0) {
    errors.push_back("controller.max_timing_samples must be > 0");
  }
  return errors;
}

DgapControllerConfig DefaultDgapConfig(const sim::SimConfig& sim_config) {
  DgapControllerConfig c;
  const sim::RobotConfig& robot = sim_config.robot;
  c.planner.robot.robot_radius = robot.radius;
  c.planner.robot.max_vel_x = robot.max_speed;
  c.planner.scan.max_beams = std::max(c.planner.scan.max_beams, sim_config.laser.beams);
  c.mpc.v_max = robot.max_speed;
  // Same inflation as the MPC's default (1.2 × the robot radius), for the simulated robot.
  c.mpc.r_infl = 1.2 * robot.radius;
  c.projection.v_max = robot.max_speed;
  c.max_scan_points = std::max(c.max_scan_points, sim_config.laser.beams);
  return c;
}

void ApplyOverrides(const YAML::Node& overrides, const std::string& file,
                    DgapControllerConfig* config) {
  if (!overrides || overrides.IsNull()) return;
  sim::YamlMap root(overrides, file, "planner");
  ReadPlannerSection(root, &config->planner);
  ReadSection(root, "mpc", &config->mpc, [](auto& c, auto&& visit) { VisitMpcFields(c, visit); });
  ReadSection(root, "projection", &config->projection,
              [](auto& c, auto&& visit) { VisitProjectionFields(c, visit); });
  ReadSection(root, "controller", config,
              [](auto& c, auto&& visit) { VisitControllerFields(c, visit); });
  // Other top-level sections belong to other planners; MakeController checks them all.
}

nlohmann::json ToJson(const DgapControllerConfig& config) {
  nlohmann::json j;
  VisitFields(config.planner, [&](const char* key, const auto& v) { j["dgap"][key] = v; });
  VisitMpcFields(config.mpc, [&](const char* key, const auto& v) { j["mpc"][key] = v; });
  VisitProjectionFields(config.projection,
                        [&](const char* key, const auto& v) { j["projection"][key] = v; });
  VisitControllerFields(config, [&](const char* key, const auto& v) { j["controller"][key] = v; });
  return j;
}

std::string_view DgapController::name() const {
  return config_.planner.gap_model == GapModel::kStatic ? "pgap" : "dgap";
}

DgapController::DgapController(const DgapControllerConfig& config)
    : config_(config), planner_(config.planner), solver_(config.mpc) {
  if (const auto errors = Validate(config_); !errors.empty()) {
    std::string all;
    for (const auto& e : errors) all += (all.empty() ? "" : "; ") + e;
    throw std::invalid_argument(all);
  }
  const auto points = static_cast<std::size_t>(config_.max_scan_points);
  points_W_.reserve(points);
  points_F_.reserve(points);
  moving_W_.reserve(points);
  moving_F_.reserve(points);
  const auto n = static_cast<std::size_t>(config_.mpc.horizon_steps);
  p_des_F_.reserve(n);
  prediction_W_.reserve(n + 1);
  trajectory_W_.reserve(static_cast<std::size_t>(HorizonSteps(config_.planner) + 2));
  mpc_times_.reserve(static_cast<std::size_t>(config_.max_timing_samples));
  perception_times_.reserve(static_cast<std::size_t>(config_.max_timing_samples));
  solver_.Reset();
}

void DgapController::OnScan(const Observation& obs) {
  const auto start = std::chrono::steady_clock::now();
  const sim::RobotState& robot = *obs.robot;
  const sim::LaserScan& scan = *obs.scan;
  const Eigen::Matrix2d R_WR = Rotation(robot.yaw);

  ScanView view;
  view.angle_min = scan.angle_min;
  view.angle_increment = scan.angle_increment;
  view.range_min = scan.range_min;
  view.range_max = scan.range_max;
  view.ranges = scan.ranges;
  EgoState ego;
  ego.v_R = R_WR.transpose() * robot.v_W;
  ego.a_R = R_WR.transpose() * robot.a_W;
  ego.yaw_rate = robot.yaw_rate;
  ego.p_OR = robot.p_W;
  ego.yaw_OR = robot.yaw;
  const ScanStatus status = planner_.UpdateScan(view, ego, obs.time);
  if (status != ScanStatus::kOk && status != ScanStatus::kRepaired) ++scans_rejected_;

  // Returns in W, for the MPC barriers and the filter between scans.
  scan_p_W_ = robot.p_W;
  scan_yaw_ = robot.yaw;
  points_W_.clear();
  const double free_threshold = scan.range_max - config_.planner.scan.free_tolerance;
  for (std::size_t i = 0; i < scan.ranges.size() && points_W_.size() < points_W_.capacity(); ++i) {
    const double r = scan.ranges[i];
    if (!std::isfinite(r) || r < scan.range_min || r >= free_threshold) continue;
    const double bearing = scan.angle_min + scan.angle_increment * static_cast<double>(i);
    points_W_.push_back(robot.p_W +
                        R_WR * Eigen::Vector2d(r * std::cos(bearing), r * std::sin(bearing)));
  }
  scan_time_ = obs.time;
  moving_W_.clear();
  for (const MovingReturn& m : planner_.moving_returns_R()) {
    if (moving_W_.size() == moving_W_.capacity()) break;
    moving_W_.push_back(MovingReturn{robot.p_W + R_WR * m.p, R_WR * m.v});
  }
  PushSample(&perception_times_, Seconds(start));
}

PlanStatus DgapController::Plan(const Observation& obs) {
  const PlanResult& plan = planner_.Plan(PlanInputs{obs.global_path});
  last_plan_ = &plan;
  ++plan_status_counts_[static_cast<std::size_t>(plan.status)];
  trajectory_W_.clear();
  for (const TrajectoryPose& pose : plan.trajectory_O) {
    if (trajectory_W_.size() == trajectory_W_.capacity()) break;
    trajectory_W_.push_back(pose);  // O is W
  }
  TrackGap(plan);
  const bool stopped = plan.status == dgap::PlanStatus::kStandStill ||
                       plan.status == dgap::PlanStatus::kNoTrajectory;
  if (stopped && GoalInSight(obs)) {
    FillGoalApproach(obs);
    ++goal_approaches_;
    return PlanStatus::kFallback;
  }
  switch (plan.status) {
    case dgap::PlanStatus::kFollowingGap:
    case dgap::PlanStatus::kGoToGoal:
    case dgap::PlanStatus::kFollowingPath:
    case dgap::PlanStatus::kStandStill:
      return PlanStatus::kOk;
    case dgap::PlanStatus::kNoTrajectory:
      return PlanStatus::kNoTrajectory;
    case dgap::PlanStatus::kNoScan:
    case dgap::PlanStatus::kNoGlobalPath:
      return PlanStatus::kFallback;
  }
  return PlanStatus::kFallback;
}

void DgapController::TrackGap(const PlanResult& plan) {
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

bool DgapController::GoalInSight(const Observation& obs) const {
  const sim::RobotState& robot = *obs.robot;
  const sim::LaserScan& scan = *obs.scan;
  const Eigen::Vector2d to_goal_R = Rotation(robot.yaw).transpose() * (obs.goal - robot.p_W);
  const double d = to_goal_R.norm();
  if (d > config_.goal_approach_range || d > scan.range_max || scan.ranges.empty()) return false;
  const double r_infl = config_.mpc.r_infl;
  const Eigen::Vector2d u = to_goal_R / std::max(d, 1e-9);
  // Every return must keep r_infl from the segment robot → goal.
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

void DgapController::FillGoalApproach(const Observation& obs) {
  const Eigen::Vector2d start = obs.robot->p_W;
  const Eigen::Vector2d delta = obs.goal - start;
  const double duration = delta.norm() / config_.mpc.v_max;
  const double step = config_.planner.propagation.integrate_stept;
  const double yaw = std::atan2(delta.y(), delta.x());
  trajectory_W_.clear();
  for (double t = 0.0; trajectory_W_.size() < trajectory_W_.capacity(); t += step) {
    const double s = std::min(1.0, duration > 0.0 ? t / duration : 1.0);
    trajectory_W_.push_back(TrajectoryPose{obs.time + t, start + s * delta, yaw});
    if (s >= 1.0) break;
  }
  gap_ = FollowedGap{};
}

Eigen::Vector2d DgapController::TrajectoryPositionAt(double time) const {
  const auto& traj = trajectory_W_;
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

Eigen::Vector2d DgapController::HeldCommand(double time, double dt_control) const {
  if (!solve_ok_) return solve_fallback_;
  // One control period ahead on the first stage, as the MPC's own v_cmd = v_0 + a_0·Δt.
  const Eigen::Vector2d v = solve_v0_ + solve_a0_ * (time - solve_time_ + dt_control);
  return v.cwiseMax(-config_.mpc.v_max).cwiseMin(config_.mpc.v_max);
}

Eigen::Vector2d DgapController::TrackTrajectory(const Observation& obs, double dt_control) {
  if (have_solve_ && controls_since_solve_ + 1 < config_.mpc_every) {
    ++controls_since_solve_;
    ++held_commands_;
    return HeldCommand(obs.time, dt_control);
  }
  const sim::RobotState& robot = *obs.robot;
  p_des_F_.clear();
  for (int k = 1; k <= config_.mpc.horizon_steps; ++k) {
    p_des_F_.push_back(TrajectoryPositionAt(obs.time + k * config_.mpc.dt) - robot.p_W);
  }
  mpc::MpcInputs inputs;
  inputs.x0 << 0.0, 0.0, robot.v_W.x(), robot.v_W.y();
  inputs.p_des = p_des_F_;
  if (gap_.valid) {
    const double age = obs.time - gap_.time;
    inputs.gap = mpc::GapCone{gap_.p_left_W + age * gap_.v_left_W - robot.p_W,
                              gap_.p_right_W + age * gap_.v_right_W - robot.p_W};
  }
  inputs.obstacles = points_F_;
  inputs.v_prev_cmd = v_prev_cmd_W_;
  // The next solve is mpc_every control periods away: the warm-start shift and the braking
  // fallback's step.
  inputs.dt_control = dt_control * config_.mpc_every;
  const mpc::MpcResult& result = solver_.Solve(inputs);
  ++mpc_status_counts_[static_cast<std::size_t>(result.status)];
  if (result.active_set) ++active_set_solves_;
  PushSample(&mpc_times_, result.solve_time);
  last_source_ =
      mpc::HasSolution(result.status) ? CommandSource::kMpc : CommandSource::kMpcFallback;
  prediction_W_.clear();
  for (const mpc::State& x : result.states) {
    if (prediction_W_.size() == prediction_W_.capacity()) break;
    prediction_W_.push_back(robot.p_W + x.head<2>());
  }
  have_solve_ = true;
  controls_since_solve_ = 0;
  solve_time_ = obs.time;
  solve_ok_ = mpc::HasSolution(result.status);
  solve_v0_ = robot.v_W;
  solve_a0_ = result.inputs.front();
  solve_fallback_ = result.v_cmd;
  return HeldCommand(obs.time, dt_control);
}

sim::VelocityCommand DgapController::Control(const Observation& obs) {
  const sim::RobotState& robot = *obs.robot;
  const double measured = obs.time - last_control_time_;
  const double dt_control =
      last_control_time_ >= 0.0 && measured > 0.0 ? measured : config_.control_period;
  last_control_time_ = obs.time;

  points_F_.clear();
  for (const Eigen::Vector2d& p : points_W_) points_F_.push_back(p - robot.p_W);
  moving_F_.clear();
  const double age = obs.time - scan_time_;
  for (const MovingReturn& m : moving_W_) {
    moving_F_.push_back(MovingReturn{m.p + age * m.v - robot.p_W, m.v});
  }

  Eigen::Vector2d v_F = Eigen::Vector2d::Zero();
  if (!trajectory_W_.empty()) {
    v_F = TrackTrajectory(obs, dt_control);
  } else {
    solver_.Reset();  // the next trajectory starts a fresh horizon
    have_solve_ = false;
    prediction_W_.clear();
    v_F = RepulsionCommand(points_F_, config_.projection);
    last_source_ = CommandSource::kRepulsion;
    ++repulsion_commands_;
  }
  // F is world-aligned, so the filter's per-axis speed limit is the robot's.
  const SafetyFilterResult filtered =
      ApplyProjectionOperator(v_F, points_F_, moving_F_, config_.projection);
  if (filtered.active) ++filter_active_;
  if (filtered.moving_active) ++filter_moving_active_;
  if (filtered.escape_active) ++filter_escape_active_;
  if (filtered.clipped) ++filter_clipped_;
  Eigen::Vector2d v_W = filtered.v_safe;
  if (!v_W.allFinite()) {
    ++nonfinite_commands_;
    v_W.setZero();
  }
  v_prev_cmd_W_ = v_W;
  return sim::VelocityCommand{v_W, 0.0};
}

void DgapController::Report(EpisodeResult* result) const {
  auto& counters = result->counters;
  for (int s = 0; s < mpc::kNumMpcStatus; ++s) {
    counters["mpc_status." + std::string(mpc::ToString(static_cast<mpc::MpcStatus>(s)))] =
        mpc_status_counts_[static_cast<std::size_t>(s)];
  }
  for (int s = 0; s < kNumPlanStatus; ++s) {
    counters[std::string("plan_status.") + PlanStatusName(static_cast<dgap::PlanStatus>(s))] =
        plan_status_counts_[static_cast<std::size_t>(s)];
  }
  counters["safety_filter_active"] = filter_active_;
  counters["safety_filter_clipped"] = filter_clipped_;
  counters["safety_filter_moving_active"] = filter_moving_active_;
  counters["safety_filter_escape_active"] = filter_escape_active_;
  counters["repulsion_commands"] = repulsion_commands_;
  counters["mpc_held_commands"] = held_commands_;
  counters["mpc_active_set_solves"] = active_set_solves_;
  counters["nonfinite_commands"] = nonfinite_commands_;
  counters["scans_rejected"] = scans_rejected_;
  counters["goal_approaches"] = goal_approaches_;
  result->controller_timings["mpc_solve"] = Summarise(mpc_times_);
  result->controller_timings["perception"] = Summarise(perception_times_);
  result->controller_config = ToJson(config_);
}

}  // namespace dgap::tools
