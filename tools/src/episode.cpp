// SPDX-License-Identifier: MIT
#include "dgap/tools/episode.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "dgap/sim/global_path.hpp"
#include "dgap/sim/input_error.hpp"
#include "dgap/sim/random.hpp"

namespace dgap::tools {

namespace {

// Contact with a pedestrian when its centre is within the two radii plus this slack (Box2D
// resolves overlaps within a step, so the bodies may already have separated slightly).
constexpr double kPedestrianContactSlack = 0.05;  // [m]

CollisionEvent DescribeCollision(const sim::World& world) {
  const sim::RobotState& robot = world.robot();
  CollisionEvent e;
  e.time = world.time();
  e.p_W = robot.p_W;
  e.robot_speed = robot.v_W.norm();
  const sim::PedestrianState* nearest = world.NearestPedestrian();
  const double best = world.NearestPedestrianDistance();
  const double contact = world.config().robot.radius + world.config().pedestrians.radius;
  if (nearest != nullptr && best < contact + kPedestrianContactSlack && best > 0.0) {
    const Eigen::Vector2d n = (nearest->p_W - robot.p_W) / best;
    e.pedestrian = true;
    e.robot_closing = robot.v_W.dot(n);
    e.pedestrian_closing = -nearest->v_W.dot(n);
  } else {
    e.robot_closing = e.robot_speed;
  }
  return e;
}

/// Number of physics steps in one period of `rate`; 0 when not a whole number.
int StepsPerPeriod(double rate, double dt) {
  if (!(rate > 0.0) || !(dt > 0.0)) return 0;
  const double steps = 1.0 / (rate * dt);
  const double rounded = std::round(steps);
  return (rounded >= 1.0 && std::abs(steps - rounded) < 1e-6 * rounded) ? static_cast<int>(rounded)
                                                                        : 0;
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double MeanJerk(const std::vector<TrajectorySample>& samples, double dt) {
  if (samples.size() < 3) return 0.0;
  double sum = 0.0;
  for (std::size_t k = 2; k < samples.size(); ++k) {
    const Eigen::Vector2d j = (samples[k].robot_velocity - 2.0 * samples[k - 1].robot_velocity +
                               samples[k - 2].robot_velocity) /
                              (dt * dt);
    sum += j.norm();
  }
  return sum / static_cast<double>(samples.size() - 2);
}

}  // namespace

std::vector<std::string> Validate(const EpisodeConfig& config, double physics_dt) {
  std::vector<std::string> errors;
  auto check_rate = [&](const char* name, double rate) {
    if (StepsPerPeriod(rate, physics_dt) == 0) {
      errors.push_back(std::string(name) + " must be positive and its period a whole number of " +
                       "physics steps of " + std::to_string(physics_dt) + " s (got " +
                       std::to_string(rate) + " Hz)");
    }
  };
  check_rate("scan_rate", config.scan_rate);
  check_rate("plan_rate", config.plan_rate);
  check_rate("control_rate", config.control_rate);
  check_rate("sample_rate", config.sample_rate);
  if (!(config.goal_radius > 0.0)) errors.push_back("goal_radius must be > 0");
  if (!(config.personal_space > 0.0)) errors.push_back("personal_space must be > 0");
  return errors;
}

const char* ToString(Outcome outcome) {
  switch (outcome) {
    case Outcome::kSuccess:
      return "success";
    case Outcome::kCollision:
      return "collision";
    case Outcome::kTimeout:
      return "timeout";
  }
  return "unknown";
}

TimingStats Summarise(std::vector<double> samples) {
  TimingStats stats;
  stats.count = static_cast<int>(samples.size());
  if (samples.empty()) return stats;
  std::sort(samples.begin(), samples.end());
  double sum = 0.0;
  for (double s : samples) sum += s;
  stats.mean = sum / static_cast<double>(samples.size());
  const std::size_t mid = samples.size() / 2;
  stats.median = samples.size() % 2 == 1 ? samples[mid] : 0.5 * (samples[mid - 1] + samples[mid]);
  const std::size_t i95 =
      std::min(samples.size() - 1, static_cast<std::size_t>(std::ceil(0.95 * samples.size())) - 1);
  stats.p95 = samples[i95];
  stats.max = samples.back();
  return stats;
}

EpisodeResult RunEpisode(const sim::StaticMap& map, const sim::Scenario& scenario,
                         const sim::SimConfig& sim_config, const EpisodeConfig& config,
                         Controller& controller, const StepObserver& observer) {
  const double dt = sim_config.physics_dt;
  if (const auto errors = Validate(config, dt); !errors.empty()) {
    std::string all;
    for (const auto& e : errors) all += (all.empty() ? "" : "; ") + e;
    throw sim::InputError(scenario.source, 0, "episode", all);
  }
  const int scan_every = StepsPerPeriod(config.scan_rate, dt);
  const int plan_every = StepsPerPeriod(config.plan_rate, dt);
  const int control_every = StepsPerPeriod(config.control_rate, dt);
  const int sample_every = StepsPerPeriod(config.sample_rate, dt);

  const auto episode_start = std::chrono::steady_clock::now();
  EpisodeResult result;
  StageSeconds& stage = result.stage_seconds;
  sim::World world(map, scenario, sim_config);  // first: it names a start inside a wall
  result.global_path =
      sim::PlanGlobalPath(map, scenario.start, scenario.goal, sim_config.robot.radius);
  if (result.global_path.empty()) {
    throw sim::InputError(scenario.source, scenario.LineOf("robot.goal"), "robot.goal",
                          "no collision-free global path from the start to the goal");
  }

  sim::LaserScan scan;
  world.Scan(&scan);
  stage.setup = SecondsSince(episode_start);

  Observation obs;
  obs.robot = &world.robot();
  obs.scan = &scan;
  obs.global_path = result.global_path;
  obs.goal = scenario.goal;

  std::vector<double> plan_times;
  std::vector<double> control_times;
  const auto max_steps = static_cast<std::int64_t>(std::floor(scenario.timeout / dt + 1e-9));
  plan_times.reserve(static_cast<std::size_t>(max_steps / plan_every + 1));
  control_times.reserve(static_cast<std::size_t>(max_steps / control_every + 1));
  result.samples.reserve(static_cast<std::size_t>(max_steps / sample_every + 2));

  sim::VelocityCommand command;
  double min_ped = std::numeric_limits<double>::infinity();
  std::uint64_t hash = sim::Mix64(scenario.seed);
  Eigen::Vector2d last_p = world.robot().p_W;

  for (std::int64_t step = 0; step < max_steps; ++step) {
    obs.time = world.time();
    if (step % scan_every == 0) {
      const auto start = std::chrono::steady_clock::now();
      world.Scan(&scan);
      const auto scanned = std::chrono::steady_clock::now();
      controller.OnScan(obs);
      stage.scan += std::chrono::duration<double>(scanned - start).count();
      stage.perception += SecondsSince(scanned);
    }
    if (step % plan_every == 0) {
      const auto start = std::chrono::steady_clock::now();
      const PlanStatus status = controller.Plan(obs);
      plan_times.push_back(SecondsSince(start));
      stage.planning += plan_times.back();
      ++result.plan_calls;
      if (status == PlanStatus::kNoTrajectory) ++result.plan_no_trajectory;
      if (status == PlanStatus::kFallback) ++result.plan_fallbacks;
    }
    if (step % control_every == 0) {
      const auto start = std::chrono::steady_clock::now();
      command = controller.Control(obs);
      control_times.push_back(SecondsSince(start));
      stage.control += control_times.back();
    }
    if (step % sample_every == 0) {
      result.samples.push_back({world.time(), world.robot().p_W, world.robot().v_W});
      hash = sim::Mix64(hash ^ world.StateHash());
    }

    const auto step_start = std::chrono::steady_clock::now();
    world.Step(command);
    stage.physics += SecondsSince(step_start);

    const sim::RobotState& robot = world.robot();
    result.path_length += (robot.p_W - last_p).norm();
    last_p = robot.p_W;
    if (world.collision_count() > static_cast<int>(result.collision_events.size())) {
      result.collision_events.push_back(DescribeCollision(world));
    }
    const double ped = world.NearestPedestrianDistance();
    min_ped = std::min(min_ped, ped);
    if (ped < config.personal_space) result.time_near_pedestrians += dt;
    if (observer) {
      obs.time = world.time();
      observer(world, obs);
    }
    if ((robot.p_W - scenario.goal).norm() <= config.goal_radius) {
      result.reached_goal = true;
      result.time_to_goal = world.time();
      break;
    }
  }

  result.duration = world.time();
  result.collisions = world.collision_count();
  result.outcome = !result.reached_goal    ? Outcome::kTimeout
                   : result.collisions > 0 ? Outcome::kCollision
                                           : Outcome::kSuccess;
  result.mean_speed = result.duration > 0.0 ? result.path_length / result.duration : 0.0;
  result.min_pedestrian_distance = min_ped;
  result.mean_jerk = MeanJerk(result.samples, 1.0 / config.sample_rate);
  result.planner_time = Summarise(std::move(plan_times));
  result.control_time = Summarise(std::move(control_times));
  result.trajectory_hash = sim::Mix64(hash ^ world.StateHash());
  controller.Report(&result);
  stage.total = SecondsSince(episode_start);
  return result;
}

namespace {

nlohmann::json ToJson(const TimingStats& t) {
  return {
      {"mean", t.mean}, {"median", t.median}, {"p95", t.p95}, {"max", t.max}, {"count", t.count}};
}

nlohmann::json ToJson(const StageSeconds& s) {
  return {{"setup", s.setup},       {"scan", s.scan},       {"perception", s.perception},
          {"planning", s.planning}, {"control", s.control}, {"physics", s.physics},
          {"total", s.total}};
}

nlohmann::json ToJson(const CollisionEvent& e) {
  return {{"time", e.time},
          {"x", e.p_W.x()},
          {"y", e.p_W.y()},
          {"with", e.pedestrian ? "pedestrian" : "wall"},
          {"robot_speed", e.robot_speed},
          {"robot_closing", e.robot_closing},
          {"pedestrian_closing", e.pedestrian_closing}};
}

/// JSON has no infinity: a missing quantity is null.
nlohmann::json FiniteOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json ToJson(const EpisodeResult& r) {
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(r.trajectory_hash));
  nlohmann::json timings = nlohmann::json::object();
  for (const auto& [name, stats] : r.controller_timings) timings[name] = ToJson(stats);
  nlohmann::json events = nlohmann::json::array();
  for (const CollisionEvent& e : r.collision_events) events.push_back(ToJson(e));
  return {
      {"outcome", ToString(r.outcome)},
      {"reached_goal", r.reached_goal},
      {"time_to_goal", r.reached_goal ? nlohmann::json(r.time_to_goal) : nlohmann::json(nullptr)},
      {"duration", r.duration},
      {"collisions", r.collisions},
      {"collision_events", events},
      {"path_length", r.path_length},
      {"mean_speed", r.mean_speed},
      {"min_pedestrian_distance", FiniteOrNull(r.min_pedestrian_distance)},
      {"time_near_pedestrians", r.time_near_pedestrians},
      {"mean_jerk", r.mean_jerk},
      {"planner_time", ToJson(r.planner_time)},
      {"control_time", ToJson(r.control_time)},
      {"stage_seconds", ToJson(r.stage_seconds)},
      {"plan_calls", r.plan_calls},
      {"plan_no_trajectory", r.plan_no_trajectory},
      {"plan_fallbacks", r.plan_fallbacks},
      {"warnings", r.warnings},
      {"counters", r.counters},
      {"controller_timings", timings},
      {"trajectory_hash", hash},
  };
}

}  // namespace dgap::tools
