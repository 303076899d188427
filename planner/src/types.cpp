// SPDX-License-Identifier: MIT
#include "dgap/types.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "dgap/angles.hpp"

namespace dgap {

namespace {

/// (cos, sin) of every beam's bearing for one scan geometry, kept per thread: the scans of an
/// episode share their geometry, so the table is computed once (a pure function's memo).
class BeamDirections {
 public:
  std::span<const Eigen::Vector2d> Of(double angle_min, double angle_increment, std::size_t n) {
    if (n != cos_sin_.size() || angle_min != angle_min_ || angle_increment != angle_increment_) {
      cos_sin_.clear();
      for (std::size_t i = 0; i < n; ++i) {
        const double bearing = angle_min + angle_increment * static_cast<double>(i);
        cos_sin_.emplace_back(std::cos(bearing), std::sin(bearing));
      }
      angle_min_ = angle_min;
      angle_increment_ = angle_increment;
    }
    return cos_sin_;
  }

 private:
  double angle_min_{0.0};
  double angle_increment_{0.0};
  std::vector<Eigen::Vector2d> cos_sin_;
};

}  // namespace

void ScanToWorldPoints(const ScanView& scan, const Eigen::Vector2d& p_W, double yaw,
                       std::vector<Eigen::Vector2d>* points_W) {
  points_W->clear();
  thread_local BeamDirections directions;
  const std::span<const Eigen::Vector2d> cos_sin =
      directions.Of(scan.angle_min, scan.angle_increment, scan.ranges.size());
  const Eigen::Matrix2d R_WR = Eigen::Rotation2Dd(yaw).toRotationMatrix();
  for (std::size_t i = 0; i < scan.ranges.size() && points_W->size() < points_W->capacity(); ++i) {
    const double r = scan.ranges[i];
    if (r < scan.range_min || !IsReturn(r, scan.range_max)) continue;
    const Eigen::Vector2d& d = cos_sin[i];
    points_W->push_back(p_W + R_WR * Eigen::Vector2d(r * d.x(), r * d.y()));
  }
}

Eigen::Vector2d ScanData::Direction(int i) const {
  if (!directions.empty()) return directions[static_cast<std::size_t>(i)];
  const double b = Bearing(i);
  return {std::cos(b), std::sin(b)};
}

int ScanData::Neighbour(int i, int offset) const {
  const int n = size();
  const int j = i + offset;
  if (j >= 0 && j < n) return j;
  if (!full_circle) return -1;
  const int wrapped = j % n;
  return wrapped < 0 ? wrapped + n : wrapped;
}

int ScanData::IndexOf(double bearing) const {
  const int n = size();
  const double k = std::round(CcwAngle(angle_min, bearing) / angle_increment);
  if (full_circle) {
    const int i = static_cast<int>(k) % n;
    return i < 0 ? i + n : i;
  }
  // Partial scan: a bearing outside the field goes to the nearer edge.
  const double past_end = CcwAngle(angle_min, bearing) - angle_increment * (n - 1);
  if (past_end <= 0.0) return static_cast<int>(k);
  return past_end < kTwoPi - angle_increment * (n - 1) - past_end ? n - 1 : 0;
}

double ScanData::RangeAt(double bearing) const {
  if (!full_circle) {
    const double from_start = CcwAngle(angle_min, bearing);
    if (from_start > angle_increment * (size() - 0.5) &&
        from_start < kTwoPi - 0.5 * angle_increment) {
      return range_max;
    }
  }
  return Range(IndexOf(bearing));
}

double GapSpan(const Eigen::Vector2d& p_left, const Eigen::Vector2d& p_right) {
  return CcwAngle(std::atan2(p_right.y(), p_right.x()), std::atan2(p_left.y(), p_left.x()));
}

void Classify(double radial_near_angle, Gap* gap) {
  // Right type first: the radial test needs the near side (the original did it the other way
  // round for fresh gaps, notes §0.2).
  gap->right_type = gap->right.range < gap->left.range;
  const double c_angle = GapSpan(gap->left.p_R, gap->right.p_R);
  const double chord = (gap->left.p_R - gap->right.p_R).norm();
  if (c_angle >= kPi || chord <= 1e-12) {
    gap->radial = false;
    return;
  }
  const double near = std::min(gap->left.range, gap->right.range);
  // Angle at the far point (law of sines; acute since it faces the shorter side).
  const double far_angle = std::asin(std::clamp(near * std::sin(c_angle) / chord, 0.0, 1.0));
  const double near_angle = kPi - far_angle - c_angle;
  gap->radial = near_angle > radial_near_angle;
}

}  // namespace dgap
