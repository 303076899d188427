// SPDX-License-Identifier: MIT
#include "dgap/tools/adapters/dwa_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dgap/sim/yaml_reader.hpp"
#include "dgap/tools/adapters/baseline_support.hpp"
#include "dgap/tools/config_section.hpp"
#include "dgap/tools/controllers.hpp"
#include "dgap/tools/episode.hpp"

namespace dgap::tools {

namespace {

/// Calls `visit(key, field)` for every field of the `dwa` section: planner and adapter.
template <class Config, class Visitor>
void VisitDwaSection(Config& c, Visitor&& visit) {
  baselines::VisitFields(c.dwa, visit);
  visit("max_scan_points", c.max_scan_points);
  visit("max_path_points", c.max_path_points);
}

/// Parameter of the point of segment a→b closest to p, clamped to [0, 1].
double ClosestParameter(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  return len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
}

bool InsideWindow(const Eigen::Vector2d& p, double half) { return p.cwiseAbs().maxCoeff() <= half; }

/// Largest t ∈ [0, 1] with a + t·(b − a) inside the square window, for a inside it.
double ExitParameter(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double half) {
  const Eigen::Vector2d d = b - a;
  double t = 1.0;
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] > 0.0) t = std::min(t, (half - a[axis]) / d[axis]);
    if (d[axis] < 0.0) t = std::min(t, (-half - a[axis]) / d[axis]);
  }
  return std::clamp(t, 0.0, 1.0);
}

}  // namespace

Violations Validate(const DwaControllerConfig& config) {
  Violations errors = baselines::Validate(config.dwa);
  Require(config.max_scan_points > 0, "max_scan_points", "must be > 0", config.max_scan_points,
          &errors);
  Require(config.max_path_points >= 2, "max_path_points", "must be >= 2", config.max_path_points,
          &errors);
  return Prefixed("dwa", std::move(errors));
}

DwaControllerConfig DefaultDwaConfig(const sim::SimConfig& sim_config) {
  const sim::RobotConfig& robot = sim_config.robot;
  DwaControllerConfig c;
  c.dwa.max_vel_x = c.dwa.max_vel_y = robot.max_speed;
  c.dwa.min_vel_x = c.dwa.min_vel_y = -robot.max_speed;
  c.dwa.max_vel_trans = std::sqrt(2.0) * robot.max_speed;
  c.dwa.acc_lim_x = c.dwa.acc_lim_y = robot.max_accel;
  c.dwa.robot_radius = robot.radius;
  c.dwa.inflation_radius = std::max(c.dwa.inflation_radius, robot.radius);
  c.max_scan_points = std::max(c.max_scan_points, sim_config.laser.beams);
  if (robot.model == sim::RobotModel::kDiffDrive) {
    // (v, ω) along the heading, as ROS samples a differential-drive base.
    c.dwa.max_vel_x = robot.max_speed;
    c.dwa.min_vel_x = robot.min_speed;
    c.dwa.max_vel_y = c.dwa.min_vel_y = 0.0;
    c.dwa.max_vel_trans = robot.max_speed;
    c.dwa.acc_lim_x = robot.max_accel;
    c.dwa.max_vel_theta = robot.max_yaw_rate;
    c.dwa.acc_lim_theta = robot.max_yaw_accel;
    c.dwa.scaling_speed = std::min(c.dwa.scaling_speed, 0.5 * robot.max_speed);
  }
  return c;
}

void ApplyDwaOverrides(const YAML::Node& overrides, const std::string& file,
                       DwaControllerConfig* config) {
  ReadPlannerSections(overrides, file, [config](sim::YamlMap& root) {
    ReadSectionFields(root, "dwa", [config](auto&& visit) { VisitDwaSection(*config, visit); });
  });
}

nlohmann::json ToJson(const DwaControllerConfig& config) {
  nlohmann::json j;
  VisitDwaSection(config, [&](const char* key, const auto& v) { j["dwa"][key] = v; });
  return j;
}

namespace {

DwaControllerConfig ReadDwaConfig(const sim::Scenario& scenario, const sim::SimConfig& sim_config) {
  return ReadPlannerConfig(scenario, DefaultDwaConfig(sim_config),
                           [](const auto&... args) { ApplyDwaOverrides(args...); });
}

}  // namespace

PlannerEntry DwaPlannerEntry() {
  PlannerEntry entry = EntryOf<DwaController, ReadDwaConfig>(
      "dwa", {"dwa"}, "ROS dwa_local_planner scoring; (v, ω) arcs for a diff-drive robot");
  entry.diff_drive = PlannerEntry::DiffDrive::kNative;
  return entry;
}

DwaController::DwaController(const DwaControllerConfig& config)
    : config_(config), planner_(config.dwa) {
  ThrowIfInvalid("DWA controller", Validate(config_));
  points_W_.reserve(static_cast<std::size_t>(config_.max_scan_points));
  points_F_.reserve(static_cast<std::size_t>(config_.max_scan_points));
  path_F_.reserve(static_cast<std::size_t>(config_.max_path_points));
}

void DwaController::OnScan(const Observation& obs) {
  ScanToWorldPoints(*obs.scan, *obs.robot, &points_W_);
}

void DwaController::CutLocalPath(const Observation& obs) {
  path_F_.clear();
  const auto& path = obs.global_path;
  const Eigen::Vector2d p = obs.robot->p_W;
  if (path.size() < 2) {
    if (!path.empty()) path_F_.push_back(path.front() - p);
    return;
  }
  auto distance_to = [&](std::size_t i) {
    const double t = ClosestParameter(path[i], path[i + 1], p);
    return (path[i] + t * (path[i + 1] - path[i]) - p).norm();
  };
  // Advance while the next segment is at least as close (monotone progress, as ROS prunes the
  // plan behind the robot).
  while (segment_ + 2 < path.size() && distance_to(segment_ + 1) <= distance_to(segment_)) {
    ++segment_;
  }
  const Eigen::Vector2d& a = path[segment_];
  const Eigen::Vector2d& b = path[segment_ + 1];
  Eigen::Vector2d previous = a + ClosestParameter(a, b, p) * (b - a) - p;
  path_F_.push_back(previous);
  const double half = 0.5 * config_.dwa.local_costmap_size - config_.dwa.local_costmap_resolution;
  if (!InsideWindow(previous, half)) return;  // strayed from the path: pull back to it
  for (std::size_t i = segment_ + 1; i < path.size() && path_F_.size() < path_F_.capacity(); ++i) {
    const Eigen::Vector2d next = path[i] - p;
    if (!InsideWindow(next, half)) {
      path_F_.push_back(previous + ExitParameter(previous, next, half) * (next - previous));
      return;
    }
    path_F_.push_back(next);
    previous = next;
  }
}

PlanOutcome DwaController::Plan(const Observation& obs) {
  const sim::RobotState& robot = *obs.robot;
  points_F_.clear();
  for (const Eigen::Vector2d& q : points_W_) points_F_.push_back(q - robot.p_W);
  CutLocalPath(obs);
  baselines::DwaInputs inputs;
  inputs.v_F = robot.v_W;  // F is world-aligned
  inputs.p_odom = robot.p_W;
  inputs.obstacles_F = points_F_;
  inputs.path_F = path_F_;
  inputs.goal_F = obs.goal - robot.p_W;
  inputs.yaw_F = robot.yaw;
  inputs.yaw_rate = robot.yaw_rate;
  const baselines::DwaResult& result = planner_.Plan(inputs);
  last_result_ = &result;
  ++status_counts_[static_cast<std::size_t>(result.status)];
  rejected_.speed += result.rejected.speed;
  rejected_.oscillation += result.rejected.oscillation;
  rejected_.collision += result.rejected.collision;
  rejected_.unreachable += result.rejected.unreachable;
  v_cmd_W_ = result.v_cmd;
  yaw_rate_cmd_ = result.yaw_rate_cmd;
  forward_cmd_ = result.v_cmd.dot(Eigen::Vector2d(std::cos(robot.yaw), std::sin(robot.yaw)));
  switch (result.status) {
    case baselines::DwaStatus::kOk:
    case baselines::DwaStatus::kGoalReached:
      return PlanOutcome::kOk;
    case baselines::DwaStatus::kNoValidTrajectory:
      return PlanOutcome::kNoTrajectory;  // the planner's zero command is the fallback
  }
  return PlanOutcome::kNoTrajectory;
}

sim::VelocityCommand DwaController::Control(const Observation& obs) {
  if (config_.dwa.max_vel_theta > 0.0) {
    // (v, ω) held over the period: v along the heading as it turns.
    const double yaw = obs.robot->yaw;
    return sim::VelocityCommand{forward_cmd_ * Eigen::Vector2d(std::cos(yaw), std::sin(yaw)),
                                yaw_rate_cmd_};
  }
  return sim::VelocityCommand{v_cmd_W_, 0.0};
}

void DwaController::Report(EpisodeResult* result) const {
  auto& counters = result->counters;
  for (int s = 0; s < baselines::kNumDwaStatus; ++s) {
    counters[std::string("dwa_status.") +
             baselines::ToString(static_cast<baselines::DwaStatus>(s))] =
        status_counts_[static_cast<std::size_t>(s)];
  }
  counters["dwa_rejected.speed"] = rejected_.speed;
  counters["dwa_rejected.oscillation"] = rejected_.oscillation;
  counters["dwa_rejected.collision"] = rejected_.collision;
  counters["dwa_rejected.unreachable"] = rejected_.unreachable;
  result->controller_config = ToJson(config_);
}

}  // namespace dgap::tools
