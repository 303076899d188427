// SPDX-License-Identifier: MIT
#pragma once

// Last-resort safety filter of spec §7, applied to every velocity command before it reaches
// the robot, and the inverse-square repulsion used when no trajectory exists. Everything is
// in the robot frame R (origin at the robot centre, where the laser sits): scan points p_RO,
// commands v_R. Stateless, allocation-free, never throws.

#include <Eigen/Core>
#include <limits>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "dgap/types.hpp"
#include "dgap/violation.hpp"

namespace dgap {

/// Projection-operator and repulsion parameters.
struct ProjectionConfig {
  /// r_u: distance at which the approaching component is fully removed, Ψ(r_u) = 1 [m].
  double r_unity{0.35};
  /// r_z: distance beyond which the filter is inactive, Ψ(r_z) = 0 [m]. Must exceed r_unity.
  double r_zero{1.0};
  /// Speed limit per axis; commands beyond it are scaled down as a whole, keeping their
  /// direction [m/s].
  double v_max{1.0};
  /// Scan points within this range feed the repulsion fallback [m].
  double repulsion_range{2.0};
  /// Gain k of the repulsion v = k · mean_i(−n_i / d_i²): a single point at 0.5 m gives
  /// 1 m/s [m³/s].
  double repulsion_gain{0.25};
  /// Also filter the command relative to the nearest moving return (its tracked velocity),
  /// so that a pedestrian walking at the robot pushes it away (see ApplyProjectionOperator).
  bool moving_returns{true};
  /// Look-ahead of the lateral escape from an approaching agent; 0 switches it off [s]. A
  /// pedestrian closing at 1 m/s cannot be out-run by a robot limited to 1 m/s, only avoided
  /// by stepping out of its path; see ApplyProjectionOperator.
  double escape_horizon{2.0};
  /// Moving returns within this distance of the nearest one are taken as the same agent and
  /// must all be passed at r_unity or more [m].
  double escape_agent_width{0.9};
};

/// Calls `visit(key, field)` for every field (one list for YAML, JSON and messages).
template <class Config, class Visitor>
requires std::is_same_v<std::remove_const_t<Config>, ProjectionConfig>
void VisitFields(Config& c, Visitor&& visit) {
  visit("r_unity", c.r_unity);
  visit("r_zero", c.r_zero);
  visit("v_max", c.v_max);
  visit("repulsion_range", c.repulsion_range);
  visit("repulsion_gain", c.repulsion_gain);
  visit("moving_returns", c.moving_returns);
  visit("escape_horizon", c.escape_horizon);
  visit("escape_agent_width", c.escape_agent_width);
}

/// Every violated constraint on `config`, keys as VisitFields names them (empty if valid).
Violations Validate(const ProjectionConfig& config);

// ScanView (a laser scan in R) is the planner-wide type of dgap/types.hpp.

/// What the filter did to one command.
struct SafetyFilterResult {
  Eigen::Vector2d v_safe{Eigen::Vector2d::Zero()};  ///< filtered command in R [m/s]
  /// The projection changed the command (Ψ ≥ 0 and the command approached the point).
  bool active{false};
  /// The speed limit scaled the command down.
  bool clipped{false};
  /// Ψ(d) of the nearest point (negative beyond r_z; 0 if there is no point) [-].
  double psi{0.0};
  /// Distance to the nearest point (infinity if none) [m].
  double distance{0.0};
  /// Unit vector from the robot toward the nearest point (zero if none) [-].
  Eigen::Vector2d toward_nearest{Eigen::Vector2d::Zero()};
  /// The relative-velocity step changed the command (moving returns only).
  bool moving_active{false};
  /// Distance to the nearest moving return (infinity if none) [m].
  double moving_distance{std::numeric_limits<double>::infinity()};
  /// The lateral escape from an approaching agent changed the command (moving returns only).
  bool escape_active{false};
};

/// Ψ(d) = (r_u/d − r_u/r_z) / (1 − r_u/r_z): 1 at r_u, 0 at r_z, > 1 inside r_u.
double ProjectionPsi(double distance, const ProjectionConfig& config);

/// v_safe = v − Ψ(d)·(v·n)·n when Ψ ≥ 0 and v·n ≥ 0 (n toward the nearest point at distance
/// d), then the speed limit. Inside r_u, Ψ > 1 reverses the approaching component, pushing
/// the robot away. Non-finite points and points at the robot centre are ignored; a
/// non-finite command becomes zero.
SafetyFilterResult ApplyProjectionOperator(const Eigen::Vector2d& v_cmd_R,
                                           std::span<const Eigen::Vector2d> points_R,
                                           const ProjectionConfig& config);
/// Same, reading the points straight from a scan.
SafetyFilterResult ApplyProjectionOperator(const Eigen::Vector2d& v_cmd_R, const ScanView& scan,
                                           const ProjectionConfig& config);
/// First, if the nearest moving return o (position p_o, velocity v_o, at distance d) belongs
/// to an agent that walks toward the robot (v_o·n < 0), the lateral escape: in the agent's
/// frame the robot moves with w = v − v_o, and every return of that agent (moving returns
/// within escape_agent_width of o) blocks the headings of w that pass it closer than r_u
/// within escape_horizon. If w is blocked, it is rotated to the nearer edge of the blocked
/// interval (at most by a right angle), keeping |w| (as in a velocity obstacle): the robot
/// steps sideways out of the agent's path instead of only backing off along it. Then the law in the
/// frame of o: with the relative command w = v − v_o, v ← v − Ψ(d)·(w·n)·n when Ψ ≥ 0 and w·n > 0
/// (both steps skipped when config.moving_returns is false). Standing still, the robot then backs
/// away from an agent approaching at closing speed s with Ψ·s, matching it at r_u; a static
/// return (v_o = 0) gives exactly the static law. Then the filter above on `points_R` (every
/// return, taken as static), which keeps its guarantee.
SafetyFilterResult ApplyProjectionOperator(const Eigen::Vector2d& v_cmd_R,
                                           std::span<const Eigen::Vector2d> points_R,
                                           std::span<const MovingReturn> moving_R,
                                           const ProjectionConfig& config);

/// Fallback without a trajectory: k · mean over points within repulsion_range of −n_i/d_i²,
/// then the speed limit. Zero if no point is in range.
Eigen::Vector2d RepulsionCommand(std::span<const Eigen::Vector2d> points_R,
                                 const ProjectionConfig& config);
/// Same, reading the points straight from a scan.
Eigen::Vector2d RepulsionCommand(const ScanView& scan, const ProjectionConfig& config);

/// Scales `v` by v_max / max(|v_x|, |v_y|) when that ratio is below 1 (direction kept).
Eigen::Vector2d ClipSpeed(const Eigen::Vector2d& v, double v_max);

}  // namespace dgap
