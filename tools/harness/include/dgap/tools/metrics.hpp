// SPDX-License-Identifier: MIT
#pragma once

// The per-episode metrics as a list. Each metric is a small unit in its own file
// (tools/harness/src/metrics/*.cpp) that sees the episode one physics step at a time through a
// StepState (a read-only view of the world: it cannot change what it measures) and writes its
// values into the episode record. Everything that shows metrics — the JSON record, the --csv
// columns, the summary tables, `dgap compare`, the README's metric table and Python's
// dgap.load_results — reads the fields from MetricList(), so adding a metric is one file plus
// its test (and one line in metrics/metric_list.cpp). Definitions: docs/metrics.md.

#include <Eigen/Core>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dgap/sim/static_map.hpp"
#include "dgap/sim/world.hpp"
#include "dgap/violation.hpp"

namespace dgap::tools {

struct EpisodeConfig;

/// Thresholds of the metrics (`episode.metrics.*`), validated by Validate(EpisodeConfig).
struct MetricsConfig {
  double stall_speed{0.05};         ///< "stalled" below this speed [m/s]
  double progress_window{5.0};      ///< failure-to-progress window length [s]
  double progress_distance{0.1};    ///< a window fails when the goal came < this closer [m]
  double curvature_rate{2.5};       ///< position sampling for the curvature (Arena's 2.5 Hz) [Hz]
  double ttc_cap{10.0};             ///< time-to-collision beyond this (or never) reads as it [s]
  double intimate_zone{0.45};       ///< Hall's intimate zone: surface distance below this [m]
  double personal_zone{1.2};        ///< Hall's personal zone: up to this surface distance [m]
  double social_zone{3.6};          ///< Hall's social zone: up to this surface distance [m]
  double compliance_distance{0.5};  ///< space compliance: centre distance below this [m]
};

/// Calls visit(key, field) for every field of a (const or mutable) MetricsConfig; every key
/// has its rule in Validate.
template <ConfigOf<MetricsConfig> Config, class Visitor>
void VisitFields(Config& c, Visitor&& visit) {
  visit("stall_speed", c.stall_speed);
  visit("progress_window", c.progress_window);
  visit("progress_distance", c.progress_distance);
  visit("curvature_rate", c.curvature_rate);
  visit("ttc_cap", c.ttc_cap);
  visit("intimate_zone", c.intimate_zone);
  visit("personal_zone", c.personal_zone);
  visit("social_zone", c.social_zone);
  visit("compliance_distance", c.compliance_distance);
}

/// Every violation of `config`, keys as VisitFields names them; rates against `physics_dt` [s].
Violations Validate(const MetricsConfig& config, double physics_dt);

/// Which episodes a field is summarised and compared over.
enum class MetricScope {
  kAllEpisodes,  ///< every episode that ran (not `error` records)
  kSuccessful,   ///< the successful episodes (time to goal, path length: as the outcome table)
};

/// One value a metric writes into the record (a top-level key).
struct MetricField {
  std::string_view name;        ///< record key, e.g. "min_ttc"
  std::string_view unit;        ///< "s", "m", "1/m", "-", "count", ...
  std::string_view definition;  ///< one line, for tables and docs
  MetricScope scope{MetricScope::kAllEpisodes};
};

/// What a metric sees at one instant: the state after a physics step (or the initial state).
struct StepState {
  double time{0.0};  ///< simulated time [s]
  double dt{0.0};    ///< physics step [s]
  const sim::RobotState* robot{nullptr};
  std::span<const sim::PedestrianState> pedestrians;
  /// Centre distance robot ↔ nearest pedestrian; +inf without pedestrians [m].
  double nearest_pedestrian{0.0};
  /// Smallest surface distance robot ↔ pedestrian, each with its own radius (< 0: overlap);
  /// +inf without pedestrians [m]. NearestSurfaceDistance.
  double nearest_pedestrian_surface{0.0};
  double robot_radius{0.0};            ///< [m] (each pedestrian's own: PedestrianState::radius)
  const sim::StaticMap* map{nullptr};  ///< the walls, for distance queries
  /// Contacts that began during this step (rising edges), as the world reports them.
  std::span<const sim::ContactEvent> contacts;
  Eigen::Vector2d goal{0.0, 0.0};  ///< [m]
  bool sample{false};              ///< a recorded instant (every 1/sample_rate s, and time 0)
  double social_factor{0.0};       ///< the pedestrians' social-force weight [-]
  double neighbour_range{0.0};     ///< the pedestrians' interaction range [m]
};

/// How the episode ended, for the metrics that depend on it.
struct EpisodeEnd {
  bool reached_goal{false};
  bool success{false};             ///< reached the goal without a collision
  double time_to_goal{0.0};        ///< [s], valid when reached_goal
  double duration{0.0};            ///< [s]
  double global_path_length{0.0};  ///< the A* global path, start to goal [m]
  double path_length{0.0};         ///< distance the robot centre travelled, Σ over steps [m]
  double max_speed{0.0};           ///< the robot's speed limit [m/s]
};

class Metric {
 public:
  virtual ~Metric() = default;
  /// The values this metric writes; static storage (valid after the metric is gone).
  virtual std::span<const MetricField> fields() const = 0;
  /// The initial state, before the first step.
  virtual void Begin(const StepState& /*state*/) {}
  virtual void AfterStep(const StepState& /*state*/) {}
  virtual void Finish(const EpisodeEnd& /*end*/) {}
  /// Sets record[field.name] for each of fields(); null where undefined (never inf or NaN).
  virtual void Write(nlohmann::json* record) const = 0;
};

/// Every metric, in the order of the list (efficiency, smoothness, safety, proxemics, effect
/// on people).
std::vector<std::unique_ptr<Metric>> MakeMetrics(const EpisodeConfig& config);

/// The fields of MakeMetrics in order: the one list of what a record's metrics are.
const std::vector<MetricField>& MetricList();

/// The field named `name` in MetricList(); null when there is none.
const MetricField* FindMetric(std::string_view name);

/// A Markdown table of MetricList() (metric, unit, scope, definition): the README's table.
std::string MetricTableMarkdown();

/// min over pedestrians of |p − robot| − robot_radius − p.radius (+inf for none) [m].
double NearestSurfaceDistance(const Eigen::Vector2d& robot, double robot_radius,
                              std::span<const sim::PedestrianState> pedestrians);

/// JSON has no infinity or NaN: such a value is null.
nlohmann::json FiniteOrNull(double value);

}  // namespace dgap::tools
