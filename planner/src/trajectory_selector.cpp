// SPDX-License-Identifier: MIT
#include "dgap/trajectory_selector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dgap/trajectory_generator.hpp"

namespace dgap {

TrajectorySelector::TrajectorySelector(const PlannerConfig& config) {
  const auto n = static_cast<std::size_t>(MaxTrajectoryPoses(config));
  poses_O_.reserve(n);
  scratch_R_.reserve(n);
}

void TrajectorySelector::Clear() {
  poses_O_.clear();
  gap_ = GapId{};
  kind_ = CandidateKind::kStandStill;
}

SwitchReason TrajectorySelector::Decide(const Transform2& X_RO, double scan_time,
                                        std::span<const GapId> feasible,
                                        const TrajectoryScorer& scorer,
                                        const Eigen::Vector2d& waypoint_R) {
  if (poses_O_.empty()) return SwitchReason::kNoCurrent;
  if (kind_ == CandidateKind::kStandStill || kind_ == CandidateKind::kGlobalPath) {
    return SwitchReason::kCurrentStandStill;
  }
  if (std::find(feasible.begin(), feasible.end(), gap_) == feasible.end()) {
    return SwitchReason::kGapVanished;
  }
  scratch_R_.clear();
  std::size_t closest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poses_O_.size(); ++i) {
    const TrajectoryPose& p = poses_O_[i];
    const Eigen::Vector2d p_R = X_RO * p.p;
    scratch_R_.push_back(TrajectoryPose{
        p.time - scan_time, p_R, p.yaw + std::atan2(X_RO.rotation(1, 0), X_RO.rotation(0, 0))});
    if (p_R.norm() < best) {
      best = p_R.norm();
      closest = i;
    }
  }
  const std::size_t first = closest + 1;
  if (scratch_R_.size() < first + 2) return SwitchReason::kConsumed;
  const std::span<const TrajectoryPose> rest(scratch_R_.data() + first, scratch_R_.size() - first);
  if (scorer.Score(rest, waypoint_R, 0).collision) return SwitchReason::kPredictedCollision;
  poses_O_.erase(poses_O_.begin(), poses_O_.begin() + static_cast<std::ptrdiff_t>(first));
  return SwitchReason::kKept;
}

void TrajectorySelector::Adopt(CandidateKind kind, GapId gap,
                               std::span<const TrajectoryPose> poses_R, const Transform2& X_OR,
                               double scan_time) {
  kind_ = kind;
  gap_ = gap;
  poses_O_.clear();
  const double yaw_OR = std::atan2(X_OR.rotation(1, 0), X_OR.rotation(0, 0));
  for (const TrajectoryPose& p : poses_R) {
    PushBounded(&poses_O_, TrajectoryPose{p.time + scan_time, X_OR * p.p, p.yaw + yaw_OR});
  }
}

}  // namespace dgap
