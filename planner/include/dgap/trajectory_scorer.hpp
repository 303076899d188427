// SPDX-License-Identifier: MIT
#pragma once

// Trajectory scoring against the propagated scan (spec §5, notes §7). Rays between two raw gap
// points that look like one moving agent (ends closer than agent_width_factor·r_infl, both
// faster than agent_min_speed, velocities within 90°) move with the nearer point's velocity;
// a moving end on the near side of its range discontinuity whose agent has no second tracked
// end (its other side touches another return, or that end's model is still young) moves the
// surface continuing from it, unless that surface is wider than such an agent (a wall); all
// other returns are static. A pose at time t is scored against the scan predicted for t
// (by time, not by pose index):
//   c(d) = ∞ if d < r_infl, 0 if d > max_pose_to_scan_dist, Q·exp(−w(d − r_infl)) otherwise,
//   J = Q_f·‖end − waypoint‖ + (1/n) Σ c(d)   over the n scored poses.
// The mean, not the spec's sum, as the original code has done since 2025-04 (notes §7.2): with
// the sum, a trajectory through a doorway pays for each of its poses near the posts, and standing
// still away from the walls out-scores any progress through a narrow passage.

#include <Eigen/Core>
#include <span>
#include <vector>

#include "dgap/config.hpp"
#include "dgap/types.hpp"

namespace dgap {

struct TrajectoryScore {
  double cost{0.0};  ///< J, +∞ on collision
  bool collision{false};
  double min_clearance{0.0};  ///< smallest d over the scored poses [m]
};

class TrajectoryScorer final {
 public:
  /// Buffers for scan.max_beams returns and detection.max_gaps raw gaps.
  explicit TrajectoryScorer(const PlannerConfig& config);

  /// Splits the scan's returns into static and moving ones using the tracked raw gaps.
  /// Does not allocate.
  void SetScan(const ScanData& scan, std::span<const Gap> raw_gaps);

  /// Distance from p_R to the nearest return predicted at time t after the scan [m].
  double Clearance(const Eigen::Vector2d& p_R, double t) const;

  /// Scores poses (robot frame, times relative to the scan) against the waypoint. The first
  /// `skip` poses only count for the terminal cost (a candidate's pose 0 is the robot itself).
  TrajectoryScore Score(std::span<const TrajectoryPose> poses, const Eigen::Vector2d& waypoint_R,
                        int skip) const;

  int moving_returns() const { return static_cast<int>(moving_.size()); }
  /// The returns of the last SetScan that move, with their agent's velocity.
  std::span<const MovingReturn> moving() const { return moving_; }
  /// Whether beam i of the last SetScan's scan moves with a tracked agent.
  bool MovingBeam(int i) const { return owner_[static_cast<std::size_t>(i)] >= 0; }

 private:
  struct Keyed {
    int index;
    Eigen::Vector2d p, v;
    bool near;  // the near side of its range discontinuity (not a shadow edge behind it)
  };
  // Moves, with a moving near-side key, the unowned surface continuing from its beam.
  void ExtendAgent(const ScanData& scan, int key, double max_width, bool moving);
  PlannerConfig config_;
  // The static returns' coordinates, x and y apart so that Clearance's scan over them is dense.
  std::vector<double> static_x_, static_y_;
  std::vector<MovingReturn> moving_;
  std::vector<Keyed> keys_;  // raw gap points sorted by scan index
  std::vector<int> owner_;   // per beam: key of the agent it moves with, or −1
};

}  // namespace dgap
