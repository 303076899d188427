// SPDX-License-Identifier: MIT
#pragma once

// Small exact geometry on 2-D segments, shared by the static-map sources (internal header).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace dgap::sim::geometry {

/// Closest point to p on the segment a-b (a when the segment is a point).
inline Eigen::Vector2d ClosestPointOnSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                             const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

inline double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                   const Eigen::Vector2d& b) {
  return (p - ClosestPointOnSegment(p, a, b)).norm();
}

inline double Cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
  return u.x() * v.y() - u.y() * v.x();
}

/// True when the closed segments p0-p1 and q0-q1 share at least one point.
inline bool SegmentsIntersect(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                              const Eigen::Vector2d& q0, const Eigen::Vector2d& q1) {
  const double d1 = Cross(q1 - q0, p0 - q0);
  const double d2 = Cross(q1 - q0, p1 - q0);
  const double d3 = Cross(p1 - p0, q0 - p0);
  const double d4 = Cross(p1 - p0, q1 - p0);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  // Touching or collinear cases: an endpoint lies on the other segment.
  return (d1 == 0 && PointSegmentDistance(p0, q0, q1) == 0.0) ||
         (d2 == 0 && PointSegmentDistance(p1, q0, q1) == 0.0) ||
         (d3 == 0 && PointSegmentDistance(q0, p0, p1) == 0.0) ||
         (d4 == 0 && PointSegmentDistance(q1, p0, p1) == 0.0);
}

/// Smallest distance between two closed segments (0 when they intersect).
inline double SegmentSegmentDistance(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                                     const Eigen::Vector2d& q0, const Eigen::Vector2d& q1) {
  if (SegmentsIntersect(p0, p1, q0, q1)) return 0.0;
  return std::min({PointSegmentDistance(p0, q0, q1), PointSegmentDistance(p1, q0, q1),
                   PointSegmentDistance(q0, p0, p1), PointSegmentDistance(q1, p0, p1)});
}

/// Distance from p to the axis-aligned box [lo, hi] (0 inside).
inline double PointBoxDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& lo,
                               const Eigen::Vector2d& hi) {
  const double dx = std::max({lo.x() - p.x(), 0.0, p.x() - hi.x()});
  const double dy = std::max({lo.y() - p.y(), 0.0, p.y() - hi.y()});
  return std::hypot(dx, dy);
}

/// True when the segment a-b meets the closed box [lo, hi] (Liang–Barsky clipping).
inline bool SegmentTouchesBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                              const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  double t0 = 0.0;
  double t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (a[axis] < lo[axis] || a[axis] > hi[axis]) return false;
      continue;
    }
    double ta = (lo[axis] - a[axis]) / d[axis];
    double tb = (hi[axis] - a[axis]) / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace dgap::sim::geometry
