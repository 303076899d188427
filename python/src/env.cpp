// SPDX-License-Identifier: MIT
#include "env.hpp"

#include <cmath>
#include <stdexcept>

#include "dgap/angles.hpp"
#include "dgap/baselines/learned_features.hpp"
#include "dgap/sim/input_error.hpp"
#include "dgap/sim/yaml_reader.hpp"
#include "dgap/tools/controllers.hpp"
#include "dgap/tools/episode_record.hpp"
#include "dgap/tools/robot_presets.hpp"
#if DGAP_HAVE_RENDER
#include "dgap/render/renderer.hpp"
#include "dgap/tools/episode_recorder.hpp"
#endif

namespace dgap::python {

namespace {

constexpr const char* kOverridesName = "<overrides>";

/// Rotation of a world-frame vector into the robot frame at heading `yaw`.
Eigen::Vector2d ToRobot(const Eigen::Vector2d& v_W, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v_W.x() + s * v_W.y(), -s * v_W.x() + c * v_W.y()};
}

Eigen::Vector2d ToWorld(const Eigen::Vector2d& v_R, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v_R.x() - s * v_R.y(), s * v_R.x() + c * v_R.y()};
}

}  // namespace

sim::Scenario LoadScenarioWithOverrides(const std::string& scenario_path, const std::string& map,
                                        std::optional<std::uint64_t> seed,
                                        std::optional<double> timeout,
                                        const std::string& overrides_json, bool allow_long) {
  sim::Scenario scenario = sim::LoadScenario(scenario_path, map);
  if (seed) scenario.seed = *seed;
  if (timeout) {
    if (!(std::isfinite(*timeout) && *timeout > 0.0 && *timeout <= sim::kMaxTimeout)) {
      throw sim::InputError(kOverridesName, 0, "timeout",
                            "must be a number of seconds in (0, " +
                                std::to_string(static_cast<int>(sim::kMaxTimeout)) + "] (got " +
                                std::to_string(*timeout) + ")");
    }
    scenario.timeout = *timeout;
  }
  sim::CheckEpisodeCost(scenario, sim::SimConfig{}.physics_dt, allow_long);
  if (overrides_json.empty()) return scenario;
  sim::LoadYamlString(overrides_json, kOverridesName);  // a parse error names the overrides
  // Check the overrides alone, for every planner, so errors name them and not the scenario.
  sim::Scenario alone = scenario;
  alone.source = kOverridesName;
  alone.planner_yaml = overrides_json;
  alone.planner_overrides.clear();
  tools::CheckPlannerOverrides(alone, sim::SimConfig{});
  scenario.planner_overrides.push_back(overrides_json);
  return scenario;
}

CommandController::CommandController(std::unique_ptr<tools::Controller> inner, double control_rate)
    : inner_(std::move(inner)), control_rate_(control_rate) {}

tools::ControllerRates CommandController::rates() const {
  if (inner_) return inner_->rates();
  return {.scan = control_rate_, .plan = control_rate_, .control = control_rate_};
}

void CommandController::OnScan(const tools::Observation& obs) {
  if (inner_) inner_->OnScan(obs);
}

tools::PlanOutcome CommandController::Plan(const tools::Observation& obs) {
  return inner_ ? inner_->Plan(obs) : tools::PlanOutcome::kOk;
}

sim::VelocityCommand CommandController::Control(const tools::Observation& obs) {
  const double yaw = obs.robot->yaw;
  sim::VelocityCommand command;
  if (inner_) {
    command = inner_->Control(obs);
    const Eigen::Vector2d v_R = ToRobot(command.v_W, yaw);
    planner_R_[0] = v_R.x();
    planner_R_[1] = v_R.y();
    planner_R_[2] = command.yaw_rate;
  }
  if (has_command_ || !inner_) {
    command.v_W = ToWorld({command_R_[0], command_R_[1]}, yaw);
    command.yaw_rate = command_R_[2];
    has_command_ = false;
  }
  const Eigen::Vector2d v_R = ToRobot(command.v_W, yaw);
  applied_R_[0] = v_R.x();
  applied_R_[1] = v_R.y();
  applied_R_[2] = command.yaw_rate;
  return command;
}

void CommandController::Report(tools::EpisodeResult* result) const {
  if (inner_) inner_->Report(result);
}

std::string_view CommandController::name() const {
  return inner_ ? inner_->name() : std::string_view("external");
}

const dgap::PlanResult* CommandController::last_plan() const {
  return inner_ ? inner_->last_plan() : nullptr;
}

std::span<const Eigen::Vector2d> CommandController::mpc_prediction_W() const {
  return inner_ ? inner_->mpc_prediction_W() : std::span<const Eigen::Vector2d>{};
}

void CommandController::SetCommand(double vx_R, double vy_R, double yaw_rate) {
  command_R_[0] = vx_R;
  command_R_[1] = vy_R;
  command_R_[2] = yaw_rate;
  has_command_ = true;
}

const char* ToString(EnvStatus status) {
  switch (status) {
    case EnvStatus::kRunning:
      return "running";
    case EnvStatus::kSuccess:
      return "success";
    case EnvStatus::kCollision:
      return "collision";
    case EnvStatus::kTimeout:
      return "timeout";
  }
  return "unknown";
}

Env::Env(const EnvOptions& options)
    : options_(options),
      scenario_(LoadScenarioWithOverrides(options.scenario, options.map, options.seed,
                                          options.timeout, options.overrides_json,
                                          options.allow_long)),
      map_(sim::LoadWorld(scenario_.world)),
      sim_config_(tools::PresetSimConfig(options.robot, "robot")),
      beams_(sim_config_.laser.beams) {
  if (options_.scan_stack < 1) {
    throw sim::InputError(kOverridesName, 0, "scan_stack",
                          "must be at least 1 (got " + std::to_string(options_.scan_stack) + ")");
  }
  if (!options_.planner.empty()) {
    // Fails early on an unknown planner name, bad planner overrides or another control rate.
    const double rate =
        tools::MakeController(options_.planner, scenario_, sim_config_)->rates().control;
    if (std::abs(rate - options_.control_rate) > 1e-9) {
      throw sim::InputError(kOverridesName, 0, "control_rate",
                            "planner '" + options_.planner + "' runs at " + std::to_string(rate) +
                                " Hz; pass control_rate=" + std::to_string(rate) + " (got " +
                                std::to_string(options_.control_rate) + ")");
    }
  }
  scans_.assign(static_cast<std::size_t>(options_.scan_stack * beams_), 0.0);
  pedestrians_.assign(scenario_.agents.size() * 4, 0.0);
}

#if DGAP_HAVE_RENDER
struct Env::Frames {
  std::unique_ptr<tools::EpisodeRecorder> recorder;
  std::unique_ptr<render::Renderer> renderer;
  render::FrameRecord latest;
  render::Image image;
};
#else
struct Env::Frames {};
#endif

Env::~Env() = default;

tools::StepObserver Env::FrameObserver() const {
#if DGAP_HAVE_RENDER
  if (frames_ && frames_->recorder) return frames_->recorder->Observer(*controller_);
#endif
  return {};
}

std::vector<std::uint8_t> Env::RenderRgb() {
  if (options_.render_size <= 0) throw std::logic_error("render() needs render_mode='rgb_array'");
  if (!scheduler_) throw std::logic_error("render() before reset()");
#if DGAP_HAVE_RENDER
  if (!frames_->renderer) {
    render::RenderConfig config;
    config.width = config.height = options_.render_size;
    frames_->renderer = std::make_unique<render::Renderer>(config, tools::MakeMapRecord(map_));
  }
  frames_->renderer->DrawFrame(frames_->latest, &frames_->image);
  const std::vector<std::uint8_t>& rgba = frames_->image.rgba;
  std::vector<std::uint8_t> rgb(rgba.size() / 4 * 3);
  for (std::size_t i = 0, j = 0; i < rgba.size(); i += 4, j += 3) {
    std::copy(&rgba[i], &rgba[i + 3], &rgb[j]);
  }
  return rgb;
#else
  throw std::runtime_error("render(): this build has no renderer (DGAP_BUILD_RENDER=OFF)");
#endif
}

void Env::Reset(std::optional<std::uint64_t> seed) {
  if (seed) scenario_.seed = *seed;
  scheduler_.reset();
  std::unique_ptr<tools::Controller> inner;
  if (!options_.planner.empty()) {
    inner = tools::MakeController(options_.planner, scenario_, sim_config_);
  }
  controller_ = std::make_unique<CommandController>(std::move(inner), options_.control_rate);
  scheduler_ = std::make_unique<tools::EpisodeScheduler>(map_, scenario_, sim_config_,
                                                         episode_config_, *controller_);
  status_ = EnvStatus::kRunning;
  collisions_before_ = 0;
  new_collisions_ = 0;
  record_ = nullptr;
#if DGAP_HAVE_RENDER
  if (options_.render_size > 0) {
    if (!frames_) frames_ = std::make_unique<Frames>();
    Frames& f = *frames_;
    f.recorder = std::make_unique<tools::EpisodeRecorder>(
        map_, scenario_, sim_config_, episode_config_, options_.control_rate,
        [&f](const render::FrameRecord& frame, std::int64_t) { f.latest = frame; });
  }
#endif
  scheduler_->AdvanceToControl(FrameObserver());
  Observe(true);
  EndIfOver();
}

void Env::Step(const double* command) {
  if (!scheduler_) throw std::logic_error("step() before reset()");
  if (status_ != EnvStatus::kRunning) {
    throw std::logic_error(std::string("step() after the episode ended (") + ToString(status_) +
                           "); call reset()");
  }
  if (command) {
    controller_->SetCommand(command[0], command[1], command[2]);
  } else if (!controller_->has_planner()) {
    throw std::invalid_argument("step(None) needs a planner: pass planner= to Env");
  }
  collisions_before_ = collisions();
  const tools::StepObserver observer = FrameObserver();
  scheduler_->Step(observer);
  scheduler_->AdvanceToControl(observer);
  new_collisions_ = collisions() - collisions_before_;
  Observe(false);
  EndIfOver();
}

std::int64_t Env::StepZero(std::int64_t max_steps) {
  static constexpr double kZero[3] = {0.0, 0.0, 0.0};
  std::int64_t n = 0;
  while (n < max_steps && status_ == EnvStatus::kRunning) {
    Step(kZero);
    ++n;
  }
  return n;
}

double Env::time() const { return scheduler_ ? scheduler_->world().time() : 0.0; }

int Env::collisions() const { return scheduler_ ? scheduler_->world().collision_count() : 0; }

const double* Env::scan() const { return scheduler_->observation().scan->ranges.data(); }

void Env::Observe(bool first) {
  const sim::World& world = scheduler_->world();
  const sim::RobotState& robot = world.robot();
  const std::vector<double>& ranges = scheduler_->observation().scan->ranges;
  const std::size_t n = static_cast<std::size_t>(beams_);
  const std::size_t k = static_cast<std::size_t>(options_.scan_stack);
  if (first) {
    for (std::size_t i = 0; i < k; ++i) std::copy(ranges.begin(), ranges.end(), &scans_[i * n]);
  } else {
    std::copy(scans_.begin() + static_cast<std::ptrdiff_t>(n), scans_.end(), scans_.begin());
    std::copy(ranges.begin(), ranges.end(), &scans_[(k - 1) * n]);
  }
  const Eigen::Vector2d to_goal = scenario_.goal - robot.p_W;
  goal_[0] = to_goal.norm();
  goal_[1] = WrapAngle(std::atan2(to_goal.y(), to_goal.x()) - robot.yaw);
  const Eigen::Vector2d v_R = ToRobot(robot.v_W, robot.yaw);
  velocity_[0] = v_R.x();
  velocity_[1] = v_R.y();
  velocity_[2] = robot.yaw_rate;
  pose_[0] = robot.p_W.x();
  pose_[1] = robot.p_W.y();
  pose_[2] = robot.yaw;
  const Eigen::Vector2d subgoal_R =
      ToRobot(baselines::PathLookahead(scheduler_->observation().global_path, robot.p_W,
                                       baselines::TrailLayout::kLookahead) -
                  robot.p_W,
              robot.yaw);
  subgoal_[0] = subgoal_R.x();
  subgoal_[1] = subgoal_R.y();
  if (!options_.pedestrians) return;
  std::size_t i = 0;
  for (const sim::PedestrianState& p : world.pedestrians()) {
    const Eigen::Vector2d p_R = ToRobot(p.p_W - robot.p_W, robot.yaw);
    const Eigen::Vector2d v_ped_R = ToRobot(p.v_W, robot.yaw);
    pedestrians_[i++] = p_R.x();
    pedestrians_[i++] = p_R.y();
    pedestrians_[i++] = v_ped_R.x();
    pedestrians_[i++] = v_ped_R.y();
  }
}

void Env::EndIfOver() {
  // The loop's order: timeout, then collision, then success.
  const bool over = scheduler_->done();
  const bool collided = collisions() > 0;
  if (!over && !(collided && options_.terminate_on_collision)) return;
  const bool reached =
      (scheduler_->world().robot().p_W - scenario_.goal).norm() <= episode_config_.goal_radius;
  if (over && !reached) {
    status_ = EnvStatus::kTimeout;
  } else {
    status_ = collided ? EnvStatus::kCollision : EnvStatus::kSuccess;
  }
  const tools::EpisodeResult result = scheduler_->Finish();
  const std::string planner = options_.planner.empty() ? "external" : options_.planner;
  record_ = tools::MakeEpisodeRecord(scenario_, planner, sim_config_, episode_config_, result);
  // An episode ended by a collision has not timed out (the loop alone would run on).
  if (status_ == EnvStatus::kCollision) record_["outcome"] = ToString(status_);
}

const nlohmann::json& Env::record() const {
  if (record_.is_null()) throw std::logic_error("record() before the episode ended");
  return record_;
}

nlohmann::json RunEpisodeRecord(const std::string& scenario_path, const std::string& planner,
                                const std::string& map, std::optional<std::uint64_t> seed,
                                std::optional<double> timeout, const std::string& overrides_json,
                                bool allow_long, const std::string& robot) {
  const sim::Scenario scenario =
      LoadScenarioWithOverrides(scenario_path, map, seed, timeout, overrides_json, allow_long);
  const sim::StaticMap static_map = sim::LoadWorld(scenario.world);
  const sim::SimConfig sim_config = tools::PresetSimConfig(robot, "robot");
  const tools::EpisodeConfig config;
  std::unique_ptr<tools::Controller> controller =
      tools::MakeController(planner, scenario, sim_config);
  const tools::EpisodeResult result =
      tools::RunEpisode(static_map, scenario, sim_config, config, *controller);
  return tools::MakeEpisodeRecord(scenario, planner, sim_config, config, result);
}

}  // namespace dgap::python
