// SPDX-License-Identifier: MIT
#include "dgap/tools/episode.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "dgap/sim/global_path.hpp"
#include "dgap/sim/input_error.hpp"
#include "dgap/sim/random.hpp"
#include "dgap/tools/config_section.hpp"

namespace dgap::tools {

namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Violations Validate(const EpisodeConfig& config, double physics_dt) {
  Violations v;
  Require(std::isfinite(config.goal_radius) && config.goal_radius > 0.0, "goal_radius",
          "must be > 0", config.goal_radius, &v);
  Require(std::isfinite(config.personal_space) && config.personal_space > 0.0, "personal_space",
          "must be > 0", config.personal_space, &v);
  // Against a bad physics step every rate would fail: that is the simulator's violation.
  if (physics_dt > 0.0) CheckRate("sample_rate", config.sample_rate, physics_dt, &v);
  Append(Prefixed("metrics", Validate(config.metrics, physics_dt)), &v);
  return v;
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

namespace {

/// The violations of a config the scenario file does not write, as one InputError naming it.
void ThrowIfInvalid(const Violations& violations, const sim::Scenario& scenario,
                    const char* section) {
  ThrowIfViolated(violations, section, scenario.source, [](const std::string&) { return 0; });
}

/// Validates before anything is built; the global path the world will be driven along.
std::vector<Eigen::Vector2d> ValidatedGlobalPath(const sim::StaticMap& map,
                                                 const sim::Scenario& scenario,
                                                 const sim::SimConfig& sim_config,
                                                 const EpisodeConfig& config,
                                                 const ControllerRates& rates) {
  ThrowIfInvalid(Validate(config, sim_config.physics_dt), scenario, "episode");
  ThrowIfInvalid(Validate(rates, sim_config.physics_dt), scenario, "planner");
  std::vector<Eigen::Vector2d> path =
      sim::PlanGlobalPath(map, scenario.start, scenario.goal, sim_config.robot.radius);
  if (path.empty()) {
    throw sim::InputError(scenario.source, scenario.LineOf("robot.goal"),
                          scenario.KeyOf("robot.goal"),
                          "no collision-free global path from the start to the goal");
  }
  return path;
}

std::int64_t MaxSteps(const sim::Scenario& scenario, double dt) {
  return static_cast<std::int64_t>(std::floor(scenario.timeout / dt + 1e-9));
}

CollisionEvent ToCollisionEvent(const sim::ContactEvent& c) {
  CollisionEvent e;
  e.time = c.time;
  e.p_W = c.p_W;
  e.pedestrian = c.other == sim::ContactBody::kPedestrian;
  e.robot_speed = c.robot_speed;
  e.robot_closing = c.robot_closing;
  e.pedestrian_closing = c.other_closing;
  return e;
}

}  // namespace

EpisodeMetrics::EpisodeMetrics(const sim::World& world, const EpisodeConfig& config,
                               std::uint64_t seed, const Eigen::Vector2d& goal,
                               std::int64_t max_samples, EpisodeResult* result)
    : config_(config),
      result_(result),
      metrics_(MakeMetrics(config)),
      goal_(goal),
      sample_every_(StepsPerPeriod(config.sample_rate, world.config().physics_dt)),
      hash_(sim::Mix64(seed)) {
  result_->samples.reserve(static_cast<std::size_t>(max_samples));
  result_->pedestrian_tracks.reserve(static_cast<std::size_t>(max_samples) *
                                     world.pedestrians().size());
  last_p_W_ = world.robot().p_W;
  StepState initial = StateOf(world);
  initial.sample = true;
  for (const auto& m : metrics_) m->Begin(initial);
}

StepState EpisodeMetrics::StateOf(const sim::World& world) const {
  const sim::SimConfig& sim = world.config();
  return {.time = world.time(),
          .dt = sim.physics_dt,
          .robot = &world.robot(),
          .pedestrians = world.pedestrians(),
          .nearest_pedestrian = world.NearestPedestrianDistance(),
          .nearest_pedestrian_surface =
              NearestSurfaceDistance(world.robot().p_W, sim.robot.radius, world.pedestrians()),
          .robot_radius = sim.robot.radius,
          .map = &world.map(),
          .contacts = world.contact_events(),
          .goal = goal_,
          .sample = world.step_count() % sample_every_ == 0,
          .social_factor = sim.pedestrians.social_factor,
          .neighbour_range = sim.pedestrians.neighbour_range};
}

void EpisodeMetrics::Sample(const sim::World& world) {
  result_->samples.push_back({world.time(), world.robot().p_W, world.robot().v_W});
  const auto pedestrians = world.pedestrians();
  result_->pedestrian_tracks.insert(result_->pedestrian_tracks.end(), pedestrians.begin(),
                                    pedestrians.end());
  hash_ = sim::Mix64(hash_ ^ world.StateHash());
}

void EpisodeMetrics::AfterStep(const sim::World& world) {
  for (const sim::ContactEvent& c : world.contact_events()) {
    result_->collision_events.push_back(ToCollisionEvent(c));
  }
  path_length_ += (world.robot().p_W - last_p_W_).norm();
  last_p_W_ = world.robot().p_W;
  const StepState state = StateOf(world);
  for (const auto& m : metrics_) m->AfterStep(state);
}

namespace {

double Length(const std::vector<Eigen::Vector2d>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

}  // namespace

void EpisodeMetrics::Finish(const sim::World& world) {
  EpisodeResult& r = *result_;
  r.duration = world.time();
  r.collisions = world.collision_count();
  r.outcome = !r.reached_goal    ? Outcome::kTimeout
              : r.collisions > 0 ? Outcome::kCollision
                                 : Outcome::kSuccess;
  const EpisodeEnd end{.reached_goal = r.reached_goal,
                       .success = r.outcome == Outcome::kSuccess,
                       .time_to_goal = r.time_to_goal,
                       .duration = r.duration,
                       .global_path_length = Length(r.global_path),
                       .path_length = path_length_,
                       .max_speed = world.config().robot.max_speed};
  for (const auto& m : metrics_) {
    m->Finish(end);
    m->Write(&r.metrics);
  }
  r.path_length = r.metrics.at("path_length").get<double>();
  r.mean_speed = r.metrics.at("mean_speed").get<double>();
  r.trajectory_hash = sim::Mix64(hash_ ^ world.StateHash());
}

EpisodeScheduler::EpisodeScheduler(const sim::StaticMap& map, const sim::Scenario& scenario,
                                   const sim::SimConfig& sim_config, const EpisodeConfig& config,
                                   Controller& controller)
    : scenario_(scenario),
      config_(config),
      controller_(controller),
      start_(std::chrono::steady_clock::now()),
      world_(map, scenario, sim_config),
      result_{.rates = controller.rates(),
              .global_path =
                  ValidatedGlobalPath(map, scenario, sim_config, config, controller.rates())},
      metrics_(world_, config, scenario.seed, scenario.goal,
               MaxSteps(scenario, sim_config.physics_dt) /
                       StepsPerPeriod(config.sample_rate, sim_config.physics_dt) +
                   2,
               &result_) {
  const double dt = sim_config.physics_dt;
  scan_every_ = StepsPerPeriod(result_.rates.scan, dt);
  plan_every_ = StepsPerPeriod(result_.rates.plan, dt);
  control_every_ = StepsPerPeriod(result_.rates.control, dt);
  sample_every_ = StepsPerPeriod(config.sample_rate, dt);
  max_steps_ = MaxSteps(scenario, dt);
  world_.Scan(&scan_);
  result_.stage_seconds.setup = SecondsSince(start_);
  obs_.robot = &world_.robot();
  obs_.scan = &scan_;
  obs_.global_path = result_.global_path;
  obs_.goal = scenario.goal;
  obs_.pedestrians = world_.pedestrians();
  plan_times_.reserve(static_cast<std::size_t>(max_steps_ / plan_every_ + 1));
  control_times_.reserve(static_cast<std::size_t>(max_steps_ / control_every_ + 1));
  done_ = max_steps_ <= 0;
}

void EpisodeScheduler::Perceive() {
  if (perceived_) return;
  perceived_ = true;
  StageSeconds& stage = result_.stage_seconds;
  obs_.time = world_.time();
  if (step_ % scan_every_ == 0) {
    const auto start = std::chrono::steady_clock::now();
    world_.Scan(&scan_);
    const auto scanned = std::chrono::steady_clock::now();
    controller_.OnScan(obs_);
    stage.scan += std::chrono::duration<double>(scanned - start).count();
    stage.perception += SecondsSince(scanned);
  }
  if (step_ % plan_every_ == 0) {
    const auto start = std::chrono::steady_clock::now();
    const PlanOutcome status = controller_.Plan(obs_);
    plan_times_.push_back(SecondsSince(start));
    stage.planning += plan_times_.back();
    ++result_.plan_calls;
    if (status == PlanOutcome::kNoTrajectory) ++result_.plan_no_trajectory;
    if (status == PlanOutcome::kFallback) ++result_.plan_fallbacks;
  }
}

bool EpisodeScheduler::Step(const StepObserver& observer) {
  if (done_) return false;
  Perceive();
  perceived_ = false;
  StageSeconds& stage = result_.stage_seconds;
  if (step_ % control_every_ == 0) {
    const auto start = std::chrono::steady_clock::now();
    command_ = controller_.Control(obs_);
    control_times_.push_back(SecondsSince(start));
    stage.control += control_times_.back();
  }
  if (step_ % sample_every_ == 0) metrics_.Sample(world_);

  const auto step_start = std::chrono::steady_clock::now();
  world_.Step(command_);
  stage.physics += SecondsSince(step_start);
  ++step_;

  metrics_.AfterStep(world_);
  if (observer) {
    obs_.time = world_.time();
    observer(world_, obs_);
  }
  if ((world_.robot().p_W - scenario_.goal).norm() <= config_.goal_radius) {
    result_.reached_goal = true;
    result_.time_to_goal = world_.time();
    done_ = true;
  }
  if (step_ >= max_steps_) done_ = true;
  return true;
}

bool EpisodeScheduler::StepControlPeriod(const StepObserver& observer) {
  if (!Step(observer)) return false;
  while (!done_ && step_ % control_every_ != 0) Step(observer);
  return !done_;
}

bool EpisodeScheduler::AdvanceToControl(const StepObserver& observer) {
  while (!done_ && step_ % control_every_ != 0) Step(observer);
  if (done_) return false;
  Perceive();
  return true;
}

EpisodeResult EpisodeScheduler::Finish() {
  done_ = true;
  metrics_.Finish(world_);
  result_.planner_time = Summarise(std::move(plan_times_));
  result_.control_time = Summarise(std::move(control_times_));
  controller_.Report(&result_);
  result_.stage_seconds.total = SecondsSince(start_);
  return std::move(result_);
}

EpisodeResult RunEpisode(const sim::StaticMap& map, const sim::Scenario& scenario,
                         const sim::SimConfig& sim_config, const EpisodeConfig& config,
                         Controller& controller, const StepObserver& observer) {
  EpisodeScheduler scheduler(map, scenario, sim_config, config, controller);
  while (scheduler.Step(observer)) {
  }
  return scheduler.Finish();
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

}  // namespace

nlohmann::json ToJson(const EpisodeResult& r) {
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(r.trajectory_hash));
  nlohmann::json timings = nlohmann::json::object();
  for (const auto& [name, stats] : r.controller_timings) timings[name] = ToJson(stats);
  nlohmann::json events = nlohmann::json::array();
  for (const CollisionEvent& e : r.collision_events) events.push_back(ToJson(e));
  nlohmann::json record = {
      {"outcome", ToString(r.outcome)},
      {"reached_goal", r.reached_goal},
      {"duration", r.duration},
      {"collisions", r.collisions},
      {"collision_events", events},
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
  record.update(r.metrics);
  return record;
}

}  // namespace dgap::tools
