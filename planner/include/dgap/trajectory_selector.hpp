// SPDX-License-Identifier: MIT
#pragma once

// Keeping or switching the followed trajectory (spec §5, notes §8): the current trajectory is
// kept unless it is empty, it is the stand-still one, its gap (left/right model ids) is no
// longer among the feasible gaps, fewer than 2 poses remain after the robot's closest pose, or
// its remainder now predicts a collision. A better score alone never causes a switch.

#include <cstdint>
#include <span>
#include <vector>

#include "dgap/config.hpp"
#include "dgap/gap_associator.hpp"
#include "dgap/trajectory_scorer.hpp"
#include "dgap/types.hpp"

namespace dgap {

enum class CandidateKind {
  kGap,         ///< pursuit of a gap
  kGoToGoal,    ///< straight to the visible global goal
  kStandStill,  ///< hold the current position
  kGlobalPath,  ///< along the visible global path (stall recovery only)
};

/// Why the selector switched (or kKept).
enum class SwitchReason {
  kKept,                ///< the current trajectory stays
  kNoCurrent,           ///< nothing was being followed
  kCurrentStandStill,   ///< standing still (or the stall recovery's path) is re-decided every cycle
  kGapVanished,         ///< its gap is gone or infeasible
  kConsumed,            ///< fewer than 2 poses remain
  kPredictedCollision,  ///< its remainder now hits the predicted scan
};

/// Identity of a gap across cycles: its ends' model ids.
struct GapId {
  std::int64_t left{-1};
  std::int64_t right{-1};
  bool operator==(const GapId&) const = default;
};

class TrajectorySelector final {
 public:
  explicit TrajectorySelector(const PlannerConfig& config);

  /// Decides whether the current trajectory stays. `X_RO` maps odometry to the scan's robot
  /// frame; on kKept the stored trajectory is cut to the poses after the closest one.
  SwitchReason Decide(const Transform2& X_RO, double scan_time, std::span<const GapId> feasible,
                      const TrajectoryScorer& scorer, const Eigen::Vector2d& waypoint_R);

  /// Follows `poses_R` (robot frame of the scan, times relative to it) from now on.
  void Adopt(CandidateKind kind, GapId gap, std::span<const TrajectoryPose> poses_R,
             const Transform2& X_OR, double scan_time);
  void Clear();

  bool empty() const { return poses_O_.empty(); }
  CandidateKind kind() const { return kind_; }
  GapId gap() const { return gap_; }
  /// The followed trajectory in the odometry frame, absolute times.
  std::span<const TrajectoryPose> poses_O() const { return poses_O_; }

 private:
  CandidateKind kind_{CandidateKind::kStandStill};
  GapId gap_;
  std::vector<TrajectoryPose> poses_O_;
  std::vector<TrajectoryPose> scratch_R_;  // remainder in the robot frame, for re-scoring
};

}  // namespace dgap
