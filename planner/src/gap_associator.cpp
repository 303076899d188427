// SPDX-License-Identifier: MIT
#include "dgap/gap_associator.hpp"

#include <Eigen/Geometry>
#include <cassert>

namespace dgap {

Transform2 Transform2::FromPose(const Eigen::Vector2d& position, double yaw) {
  Transform2 t;
  t.rotation = Eigen::Rotation2Dd(yaw).toRotationMatrix();
  t.translation = position;
  return t;
}

Transform2 Transform2::Inverse() const {
  Transform2 t;
  t.rotation = rotation.transpose();
  t.translation = -(t.rotation * translation);
  return t;
}

GapAssociator::GapAssociator(double assoc_thresh, int max_points)
    : assoc_thresh_(assoc_thresh),
      max_points_(max_points),
      solver_(max_points),
      cost_(static_cast<std::size_t>(max_points) * static_cast<std::size_t>(max_points)) {}

void GapAssociator::Associate(std::span<const Eigen::Vector2d> current,
                              std::span<const Eigen::Vector2d> previous, const Transform2& X_CP,
                              std::span<int> current_to_previous) {
  const int rows = static_cast<int>(current.size());
  const int cols = static_cast<int>(previous.size());
  assert(rows <= max_points_ && cols <= max_points_);
  for (int j = 0; j < cols; ++j) {
    const Eigen::Vector2d p_C = X_CP * previous[static_cast<std::size_t>(j)];
    for (int i = 0; i < rows; ++i) {
      cost_[static_cast<std::size_t>(i * cols + j)] =
          (current[static_cast<std::size_t>(i)] - p_C).norm();
    }
  }
  solver_.Solve(std::span<const double>(cost_.data(), static_cast<std::size_t>(rows * cols)), rows,
                cols, current_to_previous);
  for (int i = 0; i < rows; ++i) {
    int& j = current_to_previous[static_cast<std::size_t>(i)];
    if (j >= 0 && cost_[static_cast<std::size_t>(i * cols + j)] > assoc_thresh_) j = -1;
  }
}

}  // namespace dgap
