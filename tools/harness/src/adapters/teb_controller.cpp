// SPDX-License-Identifier: MIT
#include "dgap/tools/adapters/teb_controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "dgap/tools/controllers.hpp"
#include "dgap/tools/episode.hpp"

namespace dgap::tools {

baselines::TebConfig DefaultTebConfig(const sim::SimConfig& sim_config) {
  baselines::TebConfig c;
  c.robot_radius = sim_config.robot.radius;
  c.max_vel_x = sim_config.robot.max_speed;
  c.acc_lim_x = std::min(c.acc_lim_x, sim_config.robot.max_accel);
  c.max_global_plan_lookahead_dist = sim_config.laser.range_max;
  const sim::RobotConfig& robot = sim_config.robot;
  if (robot.model == sim::RobotModel::kDiffDrive) {
    // teb_local_planner's differential-drive form within the robot's limits.
    c.robot_model = "diff_drive";
    c.solver = "ceres";
    c.max_vel_x_backwards = std::max(0.0, -robot.min_speed);
    c.max_vel_theta = robot.max_yaw_rate;
    c.acc_lim_theta = robot.max_yaw_accel;
    c.min_turning_radius = 0.0;
    // Forward only: the soft preference (weight 1) becomes a constraint in all but name.
    if (robot.min_speed >= 0.0) c.weight_kinematics_forward_drive = 1000.0;
  }
  return c;
}

void ApplyTebOverrides(const YAML::Node& planner, const std::string& file,
                       baselines::TebConfig* config) {
  ReadPlannerSection(planner, file, "teb", config);
}

namespace {

baselines::TebConfig ReadTebConfig(const sim::Scenario& scenario,
                                   const sim::SimConfig& sim_config) {
  return ReadBaselineConfig(scenario, DefaultTebConfig(sim_config), "teb");
}

}  // namespace

PlannerEntry TebPlannerEntry() {
  PlannerEntry entry = EntryOf<TebController, ReadTebConfig>(
      "teb", {"teb"},
      "timed elastic band (teb_local_planner style), optional homotopy classes; its "
      "differential-drive edges for a diff-drive robot");
  entry.diff_drive = PlannerEntry::DiffDrive::kNative;
  return entry;
}

TebController::TebController(const baselines::TebConfig& config, int max_scan_points,
                             int max_timing_samples)
    : planner_(config) {
  points_W_.reserve(static_cast<std::size_t>(std::max(max_scan_points, 1)));
  solve_times_.reserve(static_cast<std::size_t>(std::max(max_timing_samples, 1)));
  planner_.Reset();
}

void TebController::OnScan(const Observation& obs) {
  ScanToWorldPoints(*obs.scan, *obs.robot, &points_W_);
}

PlanOutcome TebController::Plan(const Observation& obs) {
  const auto start = std::chrono::steady_clock::now();
  baselines::TebInputs in;
  in.p = obs.robot->p_W;
  in.v = obs.robot->v_W;
  in.path = obs.global_path;
  in.obstacles = points_W_;
  in.yaw = obs.robot->yaw;
  in.yaw_rate = obs.robot->yaw_rate;
  result_ = &planner_.Plan(in);
  PushSample(&solve_times_,
             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  plan_time_ = obs.time;
  status_counts_.Add(result_->status);
  total_iterations_ += result_->iterations;
  if (result_->reinitialised) ++reinitialisations_;
  total_classes_ += result_->classes;
  if (result_->switched) ++switches_;
  return baselines::TebBandUsable(result_->status) ? PlanOutcome::kOk : PlanOutcome::kFallback;
}

sim::VelocityCommand TebController::Control(const Observation& obs) {
  sim::VelocityCommand command;
  if (result_ == nullptr) return command;
  if (baselines::RobotModelOf(planner_.config()) == baselines::TebRobotModel::kDiffDrive) {
    // (v, ω) of the band, v along the heading as it is now.
    const UnicycleCommand c = result_->UnicycleAt(obs.time - plan_time_, planner_.config());
    const double yaw = obs.robot->yaw;
    command.v_W = c.v * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
    command.yaw_rate = c.w;
  } else {
    command.v_W = result_->VelocityAt(obs.time - plan_time_, planner_.config().max_vel_x);
  }
  if (!command.v_W.allFinite() || !std::isfinite(command.yaw_rate)) {
    ++nonfinite_commands_;
    command.v_W.setZero();
    command.yaw_rate = 0.0;
  }
  return command;
}

void TebController::Report(EpisodeResult* result) const {
  status_counts_.WriteTo("teb_status", &result->counters);
  result->counters["teb_iterations"] = static_cast<int>(total_iterations_);
  result->counters["teb_reinitialisations"] = reinitialisations_;
  result->counters["teb_classes"] = static_cast<int>(total_classes_);
  result->counters["teb_switches"] = switches_;
  result->counters["nonfinite_commands"] = nonfinite_commands_;
  result->controller_timings["teb_plan"] = Summarise(solve_times_);
  result->controller_config = nlohmann::json{{"teb", FieldsToJson(planner_.config())}};
}

}  // namespace dgap::tools
