// SPDX-License-Identifier: MIT
#include "dgap/tools/adapters/dgap_controller.hpp"

#include <algorithm>
#include <memory>

#include "dgap/sim/yaml_reader.hpp"
#include "dgap/tools/config_section.hpp"
#include "dgap/tools/controllers.hpp"
#include "dgap/tools/episode.hpp"

namespace dgap::tools {

namespace {

/// The navigator's input from what the robot observes (views, no copies).
NavigatorInput ToInput(const Observation& obs) {
  const sim::RobotState& robot = *obs.robot;
  const sim::LaserScan& scan = *obs.scan;
  NavigatorInput in;
  in.time = obs.time;
  in.scan.angle_min = scan.angle_min;
  in.scan.angle_increment = scan.angle_increment;
  in.scan.range_min = scan.range_min;
  in.scan.range_max = scan.range_max;
  in.scan.ranges = scan.ranges;
  in.p_W = robot.p_W;
  in.yaw = robot.yaw;
  in.v_W = robot.v_W;
  in.a_W = robot.a_W;
  in.yaw_rate = robot.yaw_rate;
  in.global_path_W = obs.global_path;
  in.goal_W = obs.goal;
  return in;
}

}  // namespace

DgapControllerConfig DefaultDgapConfig(const sim::SimConfig& sim_config) {
  DgapControllerConfig c;
  const sim::RobotConfig& robot = sim_config.robot;
  c.planner.robot.robot_radius = robot.radius;
  c.planner.robot.max_vel_x = robot.max_speed;
  c.planner.scan.max_beams = std::max(c.planner.scan.max_beams, sim_config.laser.beams);
  c.mpc.v_max = robot.max_speed;
  c.projection.v_max = robot.max_speed;
  c.max_scan_points = std::max(c.max_scan_points, sim_config.laser.beams);
  if (robot.model == sim::RobotModel::kDiffDrive) {
    // DynamicGap HEAD's non-holonomic mode and its TurtleBot2 block (notes §9.5, §13): the
    // look-ahead point at l = 1.25·r, gap points associated up to 1 m apart.
    c.planner.robot.max_vel_theta = robot.max_yaw_rate;
    c.planner.robot.inf_ratio = 1.25;
    c.planner.association.assoc_thresh = 1.0;
    c.min_vel_x = robot.min_speed;
  }
  return c;
}

void ApplyOverrides(const YAML::Node& overrides, const std::string& file,
                    DgapControllerConfig* config) {
  // Other top-level sections belong to other planners; MakeController checks they are known.
  ReadPlannerSections(overrides, file, [config](sim::YamlMap& root) {
    ReadSection(root, "dgap", &config->planner);
    ReadSection(root, "mpc", &config->mpc);
    ReadSection(root, "projection", &config->projection);
    ReadSection(root, "controller", config);
  });
}

namespace {

template <GapModel kModel>
DgapControllerConfig ReadDgapConfig(const sim::Scenario& scenario,
                                    const sim::SimConfig& sim_config) {
  DgapControllerConfig config = DefaultDgapConfig(sim_config);
  config.planner.gap_model = kModel;
  return ReadPlannerConfig(scenario, config, [](const auto&... args) { ApplyOverrides(args...); });
}

const std::vector<std::string> kDgapSections = {"dgap", "mpc", "projection", "controller"};

}  // namespace

PlannerEntry DgapPlannerEntry() {
  PlannerEntry entry = EntryOf<DgapController, ReadDgapConfig<GapModel::kDynamic>>(
      "dgap", kDgapSections,
      "dynamic gap: gap planner, MPC tracking and the projection-operator filter");
  entry.diff_drive = PlannerEntry::DiffDrive::kNative;  // the look-ahead mode of the navigator
  return entry;
}

PlannerEntry PgapPlannerEntry() {
  // The same pipeline with static gaps: it reads the same sections (checked once, by dgap's).
  PlannerEntry entry = EntryOf<DgapController, ReadDgapConfig<GapModel::kStatic>>(
      "pgap", kDgapSections,
      "potential gap: dgap's pipeline with every gap end taken as standing still");
  entry.check = &CheckByReading<ReadDgapConfig<GapModel::kDynamic>>;
  entry.diff_drive = PlannerEntry::DiffDrive::kNative;
  return entry;
}

nlohmann::json ToJson(const DgapControllerConfig& config) {
  nlohmann::json j;
  VisitFields(config.planner, [&](const char* key, const auto& v) { j["dgap"][key] = v; });
  VisitFields(config.mpc, [&](const char* key, const auto& v) { j["mpc"][key] = v; });
  VisitFields(config.projection, [&](const char* key, const auto& v) { j["projection"][key] = v; });
  VisitFields(config, [&](const char* key, const auto& v) { j["controller"][key] = v; });
  return j;
}

std::string_view DgapController::name() const {
  return navigator_.config().planner.gap_model == GapModel::kStatic ? "pgap" : "dgap";
}

ControllerRates DgapController::rates() const {
  const NavigatorConfig& c = navigator_.config();
  return ControllerRates{c.scan_rate, c.plan_rate, 1.0 / c.control_period};
}

void DgapController::OnScan(const Observation& obs) { navigator_.OnScan(ToInput(obs)); }

PlanOutcome DgapController::Plan(const Observation& obs) {
  const NavigatorPlan plan = navigator_.Plan(ToInput(obs));
  if (plan.goal_approach) return PlanOutcome::kFallback;
  switch (plan.status) {
    case dgap::PlanStatus::kFollowingGap:
    case dgap::PlanStatus::kGoToGoal:
    case dgap::PlanStatus::kFollowingPath:
    case dgap::PlanStatus::kStandStill:
      return PlanOutcome::kOk;
    case dgap::PlanStatus::kNoTrajectory:
      return PlanOutcome::kNoTrajectory;
    case dgap::PlanStatus::kNoScan:
    case dgap::PlanStatus::kNoGlobalPath:
      return PlanOutcome::kFallback;
  }
  return PlanOutcome::kFallback;
}

sim::VelocityCommand DgapController::Control(const Observation& obs) {
  const Eigen::Vector2d v_W = navigator_.Control(ToInput(obs));
  return sim::VelocityCommand{v_W, navigator_.yaw_rate_command()};
}

void DgapController::Report(EpisodeResult* result) const {
  const NavigatorStats& stats = navigator_.stats();
  auto& counters = result->counters;
  for (int s = 0; s < mpc::kNumMpcStatus; ++s) {
    counters["mpc_status." + std::string(mpc::ToString(static_cast<mpc::MpcStatus>(s)))] =
        stats.mpc_status[static_cast<std::size_t>(s)];
  }
  for (int s = 0; s < kNumPlanStatus; ++s) {
    counters["plan_status." + std::string(ToString(static_cast<dgap::PlanStatus>(s)))] =
        stats.plan_status[static_cast<std::size_t>(s)];
  }
  counters["safety_filter_active"] = stats.filter_active;
  counters["safety_filter_clipped"] = stats.filter_clipped;
  counters["safety_filter_moving_active"] = stats.filter_moving_active;
  counters["safety_filter_escape_active"] = stats.filter_escape_active;
  counters["repulsion_commands"] = stats.repulsion_commands;
  counters["mpc_held_commands"] = stats.held_commands;
  counters["mpc_active_set_solves"] = stats.active_set_solves;
  counters["nonfinite_commands"] = stats.nonfinite_commands;
  counters["scans_rejected"] = stats.scans_rejected;
  counters["goal_approaches"] = stats.goal_approaches;
  counters["recoveries"] = stats.recoveries;
  if (navigator_.unicycle()) counters["turn_in_place_commands"] = stats.turn_in_place_commands;
  result->controller_timings["mpc_solve"] = Summarise(stats.mpc_times);
  result->controller_timings["perception"] = Summarise(stats.perception_times);
  result->controller_config = ToJson(navigator_.config());
}

}  // namespace dgap::tools
