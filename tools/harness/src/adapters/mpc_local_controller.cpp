// SPDX-License-Identifier: MIT
#include "dgap/tools/adapters/mpc_local_controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "dgap/tools/controllers.hpp"
#include "dgap/tools/episode.hpp"

namespace dgap::tools {

baselines::MpcLocalConfig DefaultMpcLocalConfig(const sim::SimConfig& sim_config) {
  baselines::MpcLocalConfig c;
  c.robot_radius = sim_config.robot.radius;
  c.max_vel_x = sim_config.robot.max_speed;
  c.reference_speed = sim_config.robot.max_speed;
  c.acc_lim_x = std::min(c.acc_lim_x, sim_config.robot.max_accel);
  const sim::RobotConfig& robot = sim_config.robot;
  if (robot.model == sim::RobotModel::kDiffDrive) {
    // mpc_local_planner's unicycle within the robot's limits.
    c.robot_model = "diff_drive";
    c.max_vel_x_backwards = std::max(0.0, -robot.min_speed);
    c.max_vel_theta = robot.max_yaw_rate;
    c.acc_lim_theta = robot.max_yaw_accel;
  }
  return c;
}

void ApplyMpcLocalOverrides(const YAML::Node& planner, const std::string& file,
                            baselines::MpcLocalConfig* config) {
  ReadPlannerSection(planner, file, "mpc_local", config);
}

namespace {

baselines::MpcLocalConfig ReadMpcConfig(const sim::Scenario& scenario,
                                        const sim::SimConfig& sim_config) {
  return ReadBaselineConfig(scenario, DefaultMpcLocalConfig(sim_config), "mpc_local");
}

}  // namespace

PlannerEntry MpcPlannerEntry() {
  PlannerEntry entry = EntryOf<MpcLocalController, ReadMpcConfig>(
      "mpc", {"mpc_local"},
      "MPC local planner (mpc_local_planner style): path tracking QP; its unicycle model for a "
      "diff-drive robot");
  entry.diff_drive = PlannerEntry::DiffDrive::kNative;
  return entry;
}

MpcLocalController::MpcLocalController(const baselines::MpcLocalConfig& config, int max_scan_points,
                                       int max_timing_samples)
    : planner_(config) {
  points_W_.reserve(static_cast<std::size_t>(std::max(max_scan_points, 1)));
  prediction_W_.reserve(static_cast<std::size_t>(config.grid_size_ref) + 1);
  solve_times_.reserve(static_cast<std::size_t>(std::max(max_timing_samples, 1)));
  planner_.Reset();
}

void MpcLocalController::OnScan(const Observation& obs) {
  ScanToWorldPoints(*obs.scan, *obs.robot, &points_W_);
}

PlanOutcome MpcLocalController::Plan(const Observation& obs) {
  const auto start = std::chrono::steady_clock::now();
  baselines::MpcLocalInputs in;
  in.p = obs.robot->p_W;
  in.v = obs.robot->v_W;
  in.path = obs.global_path;
  in.obstacles = points_W_;
  in.time = obs.time;
  in.yaw = obs.robot->yaw;
  in.yaw_rate = obs.robot->yaw_rate;
  result_ = &planner_.Solve(in);
  PushSample(&solve_times_,
             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  solve_time_ = obs.time;
  status_counts_.Add(result_->status);
  total_iterations_ += result_->iterations;
  total_ipopt_solves_ += result_->ipopt_solves;
  total_active_set_changes_ += result_->active_set_changes;
  prediction_W_.assign(result_->positions.begin(), result_->positions.end());
  return baselines::HasSolution(result_->status) ? PlanOutcome::kOk : PlanOutcome::kFallback;
}

sim::VelocityCommand MpcLocalController::Control(const Observation& obs) {
  sim::VelocityCommand command;
  if (result_ == nullptr) return command;
  if (baselines::RobotModelOf(planner_.config()) == baselines::MpcRobotModel::kDiffDrive) {
    // The stage's (v, ω), v along the heading as it is now.
    const UnicycleCommand c = result_->UnicycleAt(obs.time - solve_time_, planner_.config().dt_ref);
    const double yaw = obs.robot->yaw;
    command.v_W = c.v * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
    command.yaw_rate = c.w;
  } else {
    command.v_W = result_->VelocityAt(obs.time - solve_time_, planner_.config().dt_ref);
  }
  if (!command.v_W.allFinite() || !std::isfinite(command.yaw_rate)) {
    ++nonfinite_commands_;
    command.v_W.setZero();
    command.yaw_rate = 0.0;
  }
  return command;
}

void MpcLocalController::Report(EpisodeResult* result) const {
  status_counts_.WriteTo("mpc_local_status", &result->counters);
  result->counters["mpc_local_iterations"] = static_cast<int>(total_iterations_);
  result->counters["mpc_local_ipopt_solves"] = static_cast<int>(total_ipopt_solves_);
  result->counters["mpc_local_active_set_changes"] = static_cast<int>(total_active_set_changes_);
  result->counters["nonfinite_commands"] = nonfinite_commands_;
  result->controller_timings["mpc_local_solve"] = Summarise(solve_times_);
  result->controller_config = nlohmann::json{{"mpc_local", FieldsToJson(planner_.config())}};
}

}  // namespace dgap::tools
