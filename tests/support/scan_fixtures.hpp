// SPDX-License-Identifier: MIT
#pragma once

// Synthetic scans for planner tests: ray casting from the origin against segments and discs.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "dgap/types.hpp"

namespace dgap::test {

class SyntheticScan {
 public:
  explicit SyntheticScan(int beams, double range_max = 5.0)
      : beams_(beams), range_max_(range_max) {}

  SyntheticScan& Segment(Eigen::Vector2d a, Eigen::Vector2d b) {
    segments_.push_back({a, b});
    return *this;
  }
  SyntheticScan& Disc(Eigen::Vector2d c, double r) {
    discs_.push_back({c, r});
    return *this;
  }
  /// Axis-aligned box outline.
  SyntheticScan& Box(double x0, double y0, double x1, double y1) {
    return Segment({x0, y0}, {x1, y0})
        .Segment({x1, y0}, {x1, y1})
        .Segment({x1, y1}, {x0, y1})
        .Segment({x0, y1}, {x0, y0});
  }

  double angle_min() const { return -std::numbers::pi; }
  double increment() const { return 2.0 * std::numbers::pi / beams_; }

  /// Ranges seen from `origin`.
  std::vector<double> Cast(Eigen::Vector2d origin = Eigen::Vector2d::Zero()) const {
    std::vector<double> r(static_cast<std::size_t>(beams_), range_max_);
    for (int i = 0; i < beams_; ++i) {
      const double b = angle_min() + increment() * i;
      const Eigen::Vector2d d(std::cos(b), std::sin(b));
      double best = range_max_;
      for (const auto& s : segments_) {
        const Eigen::Vector2d e = s.b - s.a;
        const double den = d.x() * e.y() - d.y() * e.x();
        if (std::abs(den) < 1e-12) continue;
        const Eigen::Vector2d w = s.a - origin;
        const double t = (w.x() * e.y() - w.y() * e.x()) / den;
        const double u = (w.x() * d.y() - w.y() * d.x()) / den;
        if (t > 0.0 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
      }
      for (const auto& c : discs_) {
        const Eigen::Vector2d w = c.c - origin;
        const double proj = w.dot(d);
        const double disc = proj * proj - (w.squaredNorm() - c.r * c.r);
        if (disc < 0.0) continue;
        const double t = proj - std::sqrt(disc);
        if (t > 0.0) best = std::min(best, t);
      }
      r[static_cast<std::size_t>(i)] = best;
    }
    return r;
  }

  ScanView View(const std::vector<double>& ranges) const {
    return ScanView{angle_min(), increment(), 0.0, range_max_, ranges};
  }

 private:
  struct Seg {
    Eigen::Vector2d a, b;
  };
  struct Circle {
    Eigen::Vector2d c;
    double r;
  };
  int beams_;
  double range_max_;
  std::vector<Seg> segments_;
  std::vector<Circle> discs_;
};

/// ScanData over `ranges` (full circle from −π).
inline ScanData MakeScanData(const std::vector<double>& ranges, double range_max = 5.0) {
  ScanData s;
  s.angle_min = -std::numbers::pi;
  s.angle_increment = 2.0 * std::numbers::pi / static_cast<double>(ranges.size());
  s.range_max = range_max;
  s.full_circle = true;
  s.ranges = ranges;
  return s;
}

}  // namespace dgap::test
