// SPDX-License-Identifier: MIT
#pragma once

// Association of gap points between consecutive scans (spec §2): a rectangular assignment with
// Euclidean cost, after expressing the previous points in the current robot frame (ego-motion
// compensation, which the original lacked). Pairs farther apart than assoc_thresh are cut.

#include <Eigen/Core>
#include <span>
#include <vector>

#include "dgap/hungarian.hpp"

namespace dgap {

/// Planar rigid transform: p_A = rotation·p_B + translation.
struct Transform2 {
  Eigen::Matrix2d rotation{Eigen::Matrix2d::Identity()};
  Eigen::Vector2d translation{0.0, 0.0};
  Eigen::Vector2d operator*(const Eigen::Vector2d& p) const { return rotation * p + translation; }
  /// Pose of frame B (position, heading) in frame A.
  static Transform2 FromPose(const Eigen::Vector2d& position, double yaw);
  Transform2 Inverse() const;
};

class GapAssociator final {
 public:
  /// Workspace for up to `max_points` points per scan.
  GapAssociator(double assoc_thresh, int max_points);

  /// For each current point, the index of its previous point, or −1 (no partner within
  /// assoc_thresh). `X_CP` maps previous-frame positions into the current robot frame.
  /// Does not allocate.
  void Associate(std::span<const Eigen::Vector2d> current,
                 std::span<const Eigen::Vector2d> previous, const Transform2& X_CP,
                 std::span<int> current_to_previous);

 private:
  double assoc_thresh_;
  int max_points_;
  HungarianSolver solver_;
  std::vector<double> cost_;  // row-major (current × previous)
};

}  // namespace dgap
