// SPDX-License-Identifier: MIT
#include "dgap/config.hpp"

#include <sstream>
#include <stdexcept>

namespace dgap {
namespace {

// Collects violations with the offending value.
class Checker {
 public:
  explicit Checker(Violations* out) : out_(out) {}

  template <class T>
  void Positive(const char* key, T value) {
    Require(value > T{0}, key, "must be > 0", value, out_);
  }
  template <class T>
  void NonNegative(const char* key, T value) {
    Require(value >= T{0}, key, "must be >= 0", value, out_);
  }
  void InRange(const char* key, double value, double lo, double hi) {
    std::ostringstream rule;
    rule << "must be in [" << lo << ", " << hi << "]";
    Require(value >= lo && value <= hi, key, rule.str(), value, out_);
  }
  /// A rule relating two keys: no single value to show.
  void Relation(bool ok, const char* key, const char* rule) {
    if (!ok) out_->push_back({key, rule, ""});
  }

 private:
  Violations* out_;
};

}  // namespace

Violations Validate(const PlannerConfig& c) {
  Violations errors;
  Checker check(&errors);
  // Every field is finite; the per-field rules below add the ranges.
  VisitFields(c, [&](const char* key, const auto& value) {
    if constexpr (std::is_floating_point_v<std::remove_cvref_t<decltype(value)>>) {
      Require(std::isfinite(value), key, "must be finite", value, &errors);
    }
  });
  check.Positive("robot.robot_radius", c.robot.robot_radius);
  check.Positive("robot.inf_ratio", c.robot.inf_ratio);
  check.Positive("robot.max_vel_x", c.robot.max_vel_x);
  check.NonNegative("robot.max_vel_theta", c.robot.max_vel_theta);
  check.Positive("scan.max_beams", c.scan.max_beams);
  check.Positive("scan.full_circle_tolerance", c.scan.full_circle_tolerance);
  check.Positive("detection.max_gaps", c.detection.max_gaps);
  check.Positive("detection.radial_jump_factor", c.detection.radial_jump_factor);
  check.Positive("detection.swept_chord_factor", c.detection.swept_chord_factor);
  check.InRange("detection.large_swept_span", c.detection.large_swept_span, 0.0,
                2.0 * std::numbers::pi);
  check.NonNegative("detection.merge_clearance_factor", c.detection.merge_clearance_factor);
  check.NonNegative("detection.swept_merge_factor", c.detection.swept_merge_factor);
  check.InRange("detection.radial_near_angle", c.detection.radial_near_angle, 0.0,
                std::numbers::pi);
  check.Positive("association.assoc_thresh", c.association.assoc_thresh);
  check.Positive("estimation.initial_position_variance", c.estimation.initial_position_variance);
  check.Positive("estimation.initial_velocity_variance", c.estimation.initial_velocity_variance);
  check.NonNegative("estimation.Q", c.estimation.Q);
  check.Positive("estimation.R", c.estimation.R);
  check.Positive("estimation.max_substep", c.estimation.max_substep);
  check.Positive("estimation.max_scan_interval", c.estimation.max_scan_interval);
  check.NonNegative("estimation.young_model_age", c.estimation.young_model_age);
  check.NonNegative("estimation.static_radius", c.estimation.static_radius);
  check.NonNegative("estimation.static_window", c.estimation.static_window);
  check.Positive("propagation.integrate_maxt", c.propagation.integrate_maxt);
  check.Positive("propagation.integrate_stept", c.propagation.integrate_stept);
  check.Positive("propagation.check_step", c.propagation.check_step);
  check.Relation(c.propagation.check_step <= c.propagation.integrate_stept,
                 "propagation.check_step", "must be <= propagation.integrate_stept");
  check.Relation(c.propagation.integrate_stept <= c.propagation.integrate_maxt,
                 "propagation.integrate_stept", "must be <= propagation.integrate_maxt");
  check.Relation(c.propagation.integrate_maxt / c.propagation.integrate_stept <= 1000.0,
                 "propagation.integrate_maxt", "/ integrate_stept must be <= 1000 steps");
  check.InRange("manipulation.rgc_angle", c.manipulation.rgc_angle, 0.0, 0.5 * std::numbers::pi);
  check.NonNegative("manipulation.rgc_max_pivot_speed", c.manipulation.rgc_max_pivot_speed);
  check.InRange("manipulation.goal_fraction", c.manipulation.goal_fraction, 0.0, 1.0);
  check.NonNegative("manipulation.goal_offset_factor", c.manipulation.goal_offset_factor);
  check.Positive("trajectory.goal_stop_radius", c.trajectory.goal_stop_radius);
  check.Positive("trajectory.go_to_goal_stop_radius", c.trajectory.go_to_goal_stop_radius);
  check.Positive("trajectory.waypoint_step", c.trajectory.waypoint_step);
  check.NonNegative("trajectory.stall_time", c.trajectory.stall_time);
  check.Positive("trajectory.stall_speed", c.trajectory.stall_speed);
  check.NonNegative("trajectory.waypoint_visibility_factor",
                    c.trajectory.waypoint_visibility_factor);
  check.NonNegative("trajectory.sight_line_factor", c.trajectory.sight_line_factor);
  check.Positive("scoring.max_pose_to_scan_dist", c.scoring.max_pose_to_scan_dist);
  check.Positive("scoring.collision_check_spacing", c.scoring.collision_check_spacing);
  check.NonNegative("scoring.Q", c.scoring.Q);
  check.NonNegative("scoring.Q_f", c.scoring.Q_f);
  check.NonNegative("scoring.pen_exp_weight", c.scoring.pen_exp_weight);
  check.NonNegative("scoring.agent_width_factor", c.scoring.agent_width_factor);
  check.NonNegative("scoring.agent_min_speed", c.scoring.agent_min_speed);
  return errors;
}

void ValidateOrThrow(const PlannerConfig& config) { ThrowIfInvalid("planner", Validate(config)); }

}  // namespace dgap
