// SPDX-License-Identifier: MIT
#pragma once

// Plain data shared by the planner stages. Frames: R = robot frame at the time of the scan
// (x forward, y left, laser at the origin), O = odometry frame. Scan index i ↔ bearing
// angle_min + i·angle_increment, counter-clockwise; no beam count is assumed.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace dgap {

/// Tolerance of the "no return" rule [m]. A beam without a return reports range_max exactly; a
/// range this close below range_max counts as no return too, so an obstacle at the edge of the
/// laser's reach does not flicker in and out between scans.
inline constexpr double kNoReturnTolerance = 1e-3;

/// The one "no return" rule of the planners, their adapters and the recorder: range `r` of a
/// scan reaching `range_max` is a return when it is finite and below range_max −
/// kNoReturnTolerance (NaN and ±Inf are not returns).
inline bool IsReturn(double r, double range_max) {
  return std::isfinite(r) && r < range_max - kNoReturnTolerance;
}

/// A laser scan as handed in by the caller (not copied until UpdateScan cleans it).
struct ScanView {
  double angle_min{0.0};           ///< bearing of ranges[0] in the robot frame [rad]
  double angle_increment{0.0};     ///< bearing step, > 0, counter-clockwise [rad]
  double range_min{0.0};           ///< [m]
  double range_max{0.0};           ///< see IsReturn; NaN/Inf/negative are repaired [m]
  std::span<const double> ranges;  ///< [m]
};

/// The returns of `scan`, taken at position `p_W` with heading `yaw` (world frame W), as
/// world points into `points_W`: cleared first, never grown past its capacity. Beams below
/// range_min and beams without a return (IsReturn) are skipped. The one scan → world
/// conversion of the navigator and of the baselines' adapters.
void ScanToWorldPoints(const ScanView& scan, const Eigen::Vector2d& p_W, double yaw,
                       std::vector<Eigen::Vector2d>* points_W);

/// Ego motion at one instant.
struct EgoState {
  Eigen::Vector2d v_R{0.0, 0.0};  ///< robot velocity expressed in the robot frame [m/s]
  double yaw_rate{0.0};           ///< robot angular velocity ω [rad/s]
  /// Robot inertial acceleration expressed in the robot frame, R_ORᵀ·a_O [m/s²] (for circular
  /// motion at constant body velocity this is the centripetal ω × v, not zero).
  Eigen::Vector2d a_R{0.0, 0.0};
  Eigen::Vector2d p_OR{0.0, 0.0};  ///< robot position in the odometry frame [m]
  double yaw_OR{0.0};              ///< robot heading in the odometry frame [rad]
};

/// A cleaned scan: every range finite and in [range_min, range_max]. Views planner buffers.
struct ScanData {
  double angle_min{0.0};
  double angle_increment{0.0};
  double range_max{0.0};
  bool full_circle{false};  ///< beams cover 2π, so index N−1 neighbours index 0
  std::span<const double> ranges;
  /// (cos, sin) of each beam's Bearing(i), precomputed by the owner of the scan; empty: Point
  /// evaluates them per call (the same values either way).
  std::span<const Eigen::Vector2d> directions;

  int size() const { return static_cast<int>(ranges.size()); }
  double Bearing(int i) const { return angle_min + angle_increment * i; }
  /// No return on beam i (IsReturn).
  bool Free(int i) const { return !IsReturn(ranges[static_cast<std::size_t>(i)], range_max); }
  double Range(int i) const { return ranges[static_cast<std::size_t>(i)]; }
  /// The unit vector of Bearing(i): (cos, sin).
  Eigen::Vector2d Direction(int i) const;
  /// Range(i)·Direction(i), the return in the scan's frame.
  Eigen::Vector2d Point(int i) const { return Range(i) * Direction(i); }
  /// Index i + offset, wrapped on full-circle scans; −1 past either end of a partial scan.
  int Neighbour(int i, int offset) const;
  /// Nearest beam index of a bearing (wrapped on full-circle scans, clamped otherwise).
  int IndexOf(double bearing) const;
  /// Range of the beam nearest to `bearing`, or range_max outside a partial scan's field.
  double RangeAt(double bearing) const;
};

/// One end of a gap: its measurement and, once tracked, its model and estimated velocity.
struct GapPoint {
  int index{0};                   ///< scan index
  double range{0.0};              ///< [m]
  Eigen::Vector2d p_R{0.0, 0.0};  ///< measured position [m]
  Eigen::Vector2d v_R{0.0, 0.0};  ///< gap-only velocity v_s = v_{s/e} + v_e (frozen robot) [m/s]
  std::int64_t model_id{-1};      ///< EKF identity, stable across scans while associated
};

/// A scan return that moves with a tracked agent: where it was measured and how it moves
/// (frame given by the container).
struct MovingReturn {
  Eigen::Vector2d p{0.0, 0.0};  ///< measured position [m]
  Eigen::Vector2d v{0.0, 0.0};  ///< gap-only velocity of the agent it belongs to [m/s]
};

/// A gap: free space counter-clockwise from `right` to `left` (may wrap through index 0).
struct Gap {
  GapPoint left;
  GapPoint right;
  bool radial{false};      ///< chord points mostly away from the robot (near-side angle test)
  bool right_type{false};  ///< right end is the nearer one
};

/// A pose of a trajectory. Time is absolute, on the clock of UpdateScan's `time`.
struct TrajectoryPose {
  double time{0.0};             ///< [s]
  Eigen::Vector2d p{0.0, 0.0};  ///< position [m] (frame given by the container)
  double yaw{0.0};              ///< heading [rad]
};

/// Clockwise angle swept from the left end's bearing to the right end's, in [0, 2π): the
/// angular width of a gap whose ends are at these positions.
double GapSpan(const Eigen::Vector2d& p_left, const Eigen::Vector2d& p_right);

/// Sets `radial` and `right_type` of a gap from its ends (right type first, then the test).
void Classify(double radial_near_angle, Gap* gap);

/// push_back that never grows capacity: returns false (and drops `value`) when full.
template <class T>
bool PushBounded(std::vector<T>* v, const T& value) {
  if (v->size() >= v->capacity()) return false;
  v->push_back(value);
  return true;
}

}  // namespace dgap

namespace dgap {

/// Why a gap or a candidate trajectory was not used.
enum class RejectReason {
  kNone,                     ///< usable
  kTooNarrow,                ///< inflation by r_infl closes the gap (or an end is within r_infl)
  kKinematicallyInfeasible,  ///< parallel navigation has no intercept at the robot's speed
  kClosesBeforeIntercept,    ///< the gap closes (crossing) before the intercept time
  kEndsInTheWay,             ///< a moving gap end comes within r_infl of the intercept path
  kCollision,                ///< a pose comes within r_infl of the predicted scan
};

}  // namespace dgap
