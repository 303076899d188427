// SPDX-License-Identifier: MIT
#pragma once

// One episode: a World, a Controller and the fixed-rate loop between them, with the outcome
// (timeout → collision → success) and the per-episode metrics of the spec.

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <vector>

#include "dgap/sim/world.hpp"
#include "dgap/tools/controller.hpp"
#include "dgap/tools/metrics.hpp"

namespace dgap::tools {

/// Thresholds and recording rate of the episode loop; the controller declares its own rates
/// (Controller::rates). Every period must be a whole number of physics steps (checked by
/// Validate).
struct EpisodeConfig {
  double goal_radius{1.0};     ///< success radius around the goal [m]
  double personal_space{1.0};  ///< "within 1 m of a pedestrian" radius [m]
  double sample_rate{10.0};    ///< rate of the recorded trajectory samples [Hz]
  MetricsConfig metrics{};     ///< thresholds of the metrics (`episode.metrics.*`)
};

/// Calls visit(key, field) for every field of a (const or mutable) EpisodeConfig, keys as the
/// record's "config.episode" and `--set episode.…` name them. Adding a field: one line here and
/// its rule in Validate.
template <ConfigOf<EpisodeConfig> Config, class Visitor>
void VisitFields(Config& c, Visitor&& visit) {
  visit("goal_radius", c.goal_radius);
  visit("personal_space", c.personal_space);
  visit("sample_rate", c.sample_rate);
  VisitFields(c.metrics, [&visit](const char* key, auto& field) {
    visit(std::string("metrics.") + key, field);
  });
}

/// Every violation of `config` against `physics_dt` [s], keys as VisitFields names them (empty
/// when valid).
Violations Validate(const EpisodeConfig& config, double physics_dt);

enum class Outcome { kSuccess, kCollision, kTimeout };
const char* ToString(Outcome outcome);

/// Summary statistics of a timed quantity [s].
struct TimingStats {
  double mean{0.0};
  double median{0.0};
  double p95{0.0};
  double max{0.0};
  int count{0};
};
TimingStats Summarise(std::vector<double> samples);

/// The robot's state at one recorded instant; the pedestrians' states at sample k are
/// EpisodeResult::pedestrian_tracks[k·n, (k+1)·n) for n pedestrians.
struct TrajectorySample {
  double time{0.0};
  Eigen::Vector2d robot{0.0, 0.0};
  Eigen::Vector2d robot_velocity{0.0, 0.0};
};

/// The circumstances of one collision event (rising edge of robot contact, from the world's
/// contact events), for telling a robot that drove into something from a pedestrian that
/// walked into a robot.
struct CollisionEvent {
  double time{0.0};               ///< simulated time of the rising edge [s]
  Eigen::Vector2d p_W{0.0, 0.0};  ///< robot position [m]
  bool pedestrian{false};         ///< true: the body touched is a pedestrian, else a wall
  double robot_speed{0.0};        ///< |v_robot| [m/s]
  /// Closing speed of the robot toward the contact (v_robot · n, n = unit normal robot → the
  /// touched pedestrian's body or the nearest wall point) [m/s].
  double robot_closing{0.0};
  /// Closing speed of the pedestrian toward the robot (−v_ped · n); 0 for walls [m/s].
  double pedestrian_closing{0.0};
};

/// Where an episode's wall time went, summed over the episode [s]. Timing only: never part of
/// a determinism comparison.
struct StageSeconds {
  double setup{0.0};       ///< global path (A*) and world construction
  double scan{0.0};        ///< laser ray casts
  double perception{0.0};  ///< Controller::OnScan (for dgap: gap detection and tracking)
  double planning{0.0};    ///< Controller::Plan
  double control{0.0};     ///< Controller::Control (for dgap: MPC and safety filter)
  double physics{0.0};     ///< World::Step (pedestrians, Box2D)
  double total{0.0};       ///< the whole RunEpisode call; the rest is bookkeeping
};

struct EpisodeResult {
  ControllerRates rates;  ///< the rates the controller was driven at
  Outcome outcome{Outcome::kTimeout};
  bool reached_goal{false};
  double time_to_goal{0.0};                        ///< [s], valid when reached_goal
  double duration{0.0};                            ///< simulated time of the episode [s]
  int collisions{0};                               ///< rising edges of robot contact
  std::vector<CollisionEvent> collision_events{};  ///< one per collision, in time order
  /// The metrics' values by MetricList() name (a number or null), as the record has them.
  nlohmann::json metrics = nlohmann::json::object();
  double path_length{0.0};     ///< metrics["path_length"], for C++ callers [m]
  double mean_speed{0.0};      ///< metrics["mean_speed"], for C++ callers [m/s]
  TimingStats planner_time{};  ///< wall time per Plan call [s]
  TimingStats control_time{};  ///< wall time per Control call [s]
  StageSeconds stage_seconds{};
  int plan_calls{0};
  int plan_no_trajectory{0};  ///< Plan calls that found no trajectory
  int plan_fallbacks{0};      ///< Plan calls that fell back
  int warnings{0};
  /// Controller-reported counts by name (e.g. "mpc_status.solved", "safety_filter_active").
  std::map<std::string, int> counters{};
  /// Controller-reported wall times by name (e.g. "mpc_solve") [s].
  std::map<std::string, TimingStats> controller_timings{};
  /// The controller's effective configuration (null when it reports none).
  nlohmann::json controller_config{};
  std::uint64_t trajectory_hash{0};  ///< hash of the world state at every sample (determinism)
  std::vector<TrajectorySample> samples{};  ///< at sample_rate
  /// Every pedestrian's state at every sample, sample-major (see TrajectorySample).
  std::vector<sim::PedestrianState> pedestrian_tracks{};
  std::vector<Eigen::Vector2d> global_path{};
};

/// Called once per physics step after the world advanced; for recorders (renderer).
using StepObserver = std::function<void(const sim::World&, const Observation&)>;

/// Accumulates an episode's record from the world, step by step: the metrics of MakeMetrics
/// (each reads a StepState of the world, never the world itself), the collision events,
/// trajectory samples, pedestrian tracks and the trajectory hash. Knows nothing of the
/// controller.
class EpisodeMetrics {
 public:
  /// `result` must hold the global path already.
  EpisodeMetrics(const sim::World& world, const EpisodeConfig& config, std::uint64_t seed,
                 const Eigen::Vector2d& goal, std::int64_t max_samples, EpisodeResult* result);
  /// A recorded instant (at sample_rate), before the step.
  void Sample(const sim::World& world);
  /// After every physics step.
  void AfterStep(const sim::World& world);
  /// Outcome and the metrics' values, at the end of the episode.
  void Finish(const sim::World& world);

 private:
  StepState StateOf(const sim::World& world) const;

  EpisodeConfig config_;
  EpisodeResult* result_;
  std::vector<std::unique_ptr<Metric>> metrics_;
  Eigen::Vector2d goal_;
  Eigen::Vector2d last_p_W_{0.0, 0.0};  ///< the robot at the previous physics step [m]
  double path_length_{0.0};             ///< Σ |Δp| over physics steps so far [m]
  int sample_every_{1};
  std::uint64_t hash_{0};
};

/// The fixed-rate loop between a World and a Controller, steppable: OnScan, Plan and Control
/// at the controller's rates, the world at every physics step, metrics after each. A caller
/// (RunEpisode, a binding) steps it until done() and then takes the result.
class EpisodeScheduler {
 public:
  /// Plans the global path and builds the world. `map`, `scenario` and `controller` must
  /// outlive the scheduler; the controller is used as is (not reset).
  /// @throws InputError when the configuration is invalid or no global path exists.
  EpisodeScheduler(const sim::StaticMap& map, const sim::Scenario& scenario,
                   const sim::SimConfig& sim_config, const EpisodeConfig& config,
                   Controller& controller);

  /// One physics step (with the controller calls due before it); false once the episode is
  /// over (goal reached or timeout), when it does nothing.
  bool Step(const StepObserver& observer = {});
  /// Physics steps until the next control call is due or the episode is over; false once over.
  bool StepControlPeriod(const StepObserver& observer = {});
  /// Physics steps until a control call is due, then that step's scan and plan calls, stopping
  /// just before Control: observation() is then what Control will see (for a caller that
  /// chooses the command, e.g. the Python environment). The next Step carries on from there;
  /// the sequence of calls is the same as with Step alone. False once the episode is over.
  bool AdvanceToControl(const StepObserver& observer = {});
  bool done() const { return done_; }
  const sim::World& world() const { return world_; }
  const Observation& observation() const { return obs_; }
  /// Ends the episode (if not over) and returns its result; call once.
  EpisodeResult Finish();

 private:
  const sim::Scenario& scenario_;
  EpisodeConfig config_;
  Controller& controller_;
  std::chrono::steady_clock::time_point start_;
  sim::World world_;  // before result_: it names a start inside a wall before A* runs
  EpisodeResult result_;
  sim::LaserScan scan_;
  Observation obs_;
  EpisodeMetrics metrics_;
  sim::VelocityCommand command_;
  std::vector<double> plan_times_;
  std::vector<double> control_times_;
  int scan_every_{1}, plan_every_{1}, control_every_{1}, sample_every_{1};
  std::int64_t step_{0};
  std::int64_t max_steps_{0};
  bool done_{false};
  bool perceived_{false};  ///< this step's scan and plan calls are done (AdvanceToControl)

  /// The scan and plan calls due at this step, once.
  void Perceive();
};

/// Runs one episode to its end (an EpisodeScheduler stepped until done). The controller is
/// used as is (not reset).
/// @throws InputError when the configuration is invalid or no global path exists.
EpisodeResult RunEpisode(const sim::StaticMap& map, const sim::Scenario& scenario,
                         const sim::SimConfig& sim_config, const EpisodeConfig& config,
                         Controller& controller, const StepObserver& observer = {});

/// The JSON record of an episode: outcome, metrics and trajectory hash (no samples).
nlohmann::json ToJson(const EpisodeResult& result);

}  // namespace dgap::tools
