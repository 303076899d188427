// SPDX-License-Identifier: MIT
#pragma once

// The core of the Python environment, free of Python types: one scenario, the episode scheduler
// stepped one control period at a time, the command either from the caller (robot frame) or from
// a built-in planner, and the observation buffers the binding exposes as NumPy arrays.

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "dgap/sim/scenario.hpp"
#include "dgap/sim/static_map.hpp"
#include "dgap/tools/controller.hpp"
#include "dgap/tools/episode.hpp"

namespace dgap::python {

/// What Env is built from (the keyword arguments of dgap.Env).
struct EnvOptions {
  std::string scenario;               ///< our YAML scenario, or an Arena JSON file with `map`
  std::string map;                    ///< ROS map YAML for an Arena scenario, else ""
  std::string planner;                ///< a built-in planner acting on step(None); "" for none
  std::optional<std::uint64_t> seed;  ///< overrides the scenario's root seed
  double control_rate{10.0};          ///< env steps per simulated second [Hz]
  std::string overrides_json;         ///< planner override sections, JSON ("" for none)
  std::string robot;                  ///< robot preset (tools::RobotPresets), "" for rto
  std::optional<double> timeout;      ///< overrides the scenario's timeout [s]
  int scan_stack{1};                  ///< scans kept in `scans` (newest last) [-]
  bool pedestrians{false};            ///< fill the pedestrian buffer
  bool terminate_on_collision{true};  ///< end the episode at the first collision
  bool allow_long{false};             ///< run an episode the cost guard would refuse
  int render_size{0};                 ///< frame width and height for RenderRgb [px]; 0: none
};

/// The scenario with the overrides applied: seed, timeout and planner sections (deep-merged
/// over the scenario's own `planner:`), then the cost guard (sim::CheckEpisodeCost). Overrides
/// are checked on their own first, so an error names "<overrides>" rather than the scenario
/// file. @throws sim::InputError.
sim::Scenario LoadScenarioWithOverrides(const std::string& scenario, const std::string& map,
                                        std::optional<std::uint64_t> seed,
                                        std::optional<double> timeout,
                                        const std::string& overrides_json, bool allow_long = false);

/// A Controller whose command comes from the caller (robot frame, set before each control
/// call) or, when none was set, from an optional built-in planner it wraps. With a planner it
/// forwards every call unchanged, so the episode is the one `dgap run` drives.
class CommandController final : public tools::Controller {
 public:
  /// `inner` may be null (then the command is zero unless set); `control_rate` is used only
  /// without one (scan, plan and control then all run at it).
  CommandController(std::unique_ptr<tools::Controller> inner, double control_rate);

  tools::ControllerRates rates() const override;
  void OnScan(const tools::Observation& obs) override;
  tools::PlanOutcome Plan(const tools::Observation& obs) override;
  sim::VelocityCommand Control(const tools::Observation& obs) override;
  void Report(tools::EpisodeResult* result) const override;
  std::string_view name() const override;
  const dgap::PlanResult* last_plan() const override;
  std::span<const Eigen::Vector2d> mpc_prediction_W() const override;

  /// The command of the next control call: (v_x, v_y) in the robot frame [m/s], yaw rate.
  void SetCommand(double vx_R, double vy_R, double yaw_rate);
  bool has_planner() const { return inner_ != nullptr; }
  /// The command applied at the last control call, robot frame: v_x, v_y, yaw rate.
  const double* applied_R() const { return applied_R_; }
  /// The planner's own command at the last control call, robot frame (zero without one).
  const double* planner_R() const { return planner_R_; }

 private:
  std::unique_ptr<tools::Controller> inner_;
  double control_rate_;
  bool has_command_{false};
  double command_R_[3]{0.0, 0.0, 0.0};
  double applied_R_[3]{0.0, 0.0, 0.0};
  double planner_R_[3]{0.0, 0.0, 0.0};
};

enum class EnvStatus { kRunning, kSuccess, kCollision, kTimeout };
const char* ToString(EnvStatus status);

class Env {
 public:
  /// Loads the scenario and its world. @throws sim::InputError on bad input.
  explicit Env(const EnvOptions& options);
  ~Env();

  /// Starts a new episode (a fresh world and planner), with `seed` as the root seed from now on
  /// when given; the observation is then the one for the first command.
  void Reset(std::optional<std::uint64_t> seed);
  /// One control period. `command` (robot frame v_x, v_y, yaw rate) or null for the planner's.
  /// @throws std::logic_error before Reset or after the episode ended.
  void Step(const double* command);
  /// Steps with a zero command until the episode ends or `max_steps` were taken; the number
  /// taken. The C++ side of the binding's speed comparison.
  std::int64_t StepZero(std::int64_t max_steps);

  bool started() const { return scheduler_ != nullptr; }
  EnvStatus status() const { return status_; }
  double time() const;
  int collisions() const;
  int new_collisions() const { return new_collisions_; }
  int beams() const { return beams_; }
  int scan_stack() const { return options_.scan_stack; }
  int pedestrian_count() const { return static_cast<int>(scenario_.agents.size()); }
  double distance_to_goal() const { return goal_[0]; }
  const CommandController& controller() const { return *controller_; }
  const sim::Scenario& scenario() const { return scenario_; }
  const sim::SimConfig& sim_config() const { return sim_config_; }

  // Observation buffers, valid until the next Reset or Step.
  const double* scan() const;                            ///< beams ranges [m]
  const double* scans() const { return scans_.data(); }  ///< scan_stack × beams, newest last
  const double* goal() const { return goal_; }           ///< distance [m], bearing in R [rad]
  const double* velocity() const { return velocity_; }   ///< v_x, v_y in R [m/s], yaw rate
  const double* pose() const { return pose_; }           ///< x, y [m], yaw [rad] in W
  /// The point 2 m along the global path (trail's sub-goal), x, y in R [m].
  const double* subgoal() const { return subgoal_; }
  const double* pedestrians() const { return pedestrians_.data(); }  ///< N × (x, y, vx, vy) in R

  /// The current state drawn by the renderer (`dgap render`'s frame, the latest at the control
  /// rate) as render_size² RGB bytes, rows from the top. @throws std::logic_error without
  /// render_size or before Reset; std::runtime_error when built without the renderer.
  std::vector<std::uint8_t> RenderRgb();
  int render_size() const { return options_.render_size; }

  /// The episode's record as `dgap run` writes it (planner "external" without a planner);
  /// after the episode ended. @throws std::logic_error before.
  const nlohmann::json& record() const;

 private:
  void Observe(bool first);
  void EndIfOver();
  tools::StepObserver FrameObserver() const;

  struct Frames;  // the recorder and renderer of RenderRgb (render builds only)

  EnvOptions options_;
  sim::Scenario scenario_;
  sim::StaticMap map_;
  sim::SimConfig sim_config_;
  tools::EpisodeConfig episode_config_;
  std::unique_ptr<CommandController> controller_;
  std::unique_ptr<tools::EpisodeScheduler> scheduler_;
  EnvStatus status_{EnvStatus::kRunning};
  int beams_{0};
  int collisions_before_{0};
  int new_collisions_{0};
  std::vector<double> scans_;
  std::vector<double> pedestrians_;
  double goal_[2]{0.0, 0.0};
  double velocity_[3]{0.0, 0.0, 0.0};
  double pose_[3]{0.0, 0.0, 0.0};
  double subgoal_[2]{0.0, 0.0};
  nlohmann::json record_;
  std::unique_ptr<Frames> frames_;
};

/// One episode run to its end as `dgap run` runs it; its record.
/// @throws sim::InputError on bad input.
nlohmann::json RunEpisodeRecord(const std::string& scenario, const std::string& planner,
                                const std::string& map, std::optional<std::uint64_t> seed,
                                std::optional<double> timeout, const std::string& overrides_json,
                                bool allow_long, const std::string& robot = "");

}  // namespace dgap::python
