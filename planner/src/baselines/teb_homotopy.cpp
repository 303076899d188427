// SPDX-License-Identifier: MIT
#include "teb_homotopy.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dgap::baselines {
namespace {

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

/// Whether the segment a → b keeps at least `clearance` from every point.
bool SegmentClear(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                  std::span<const Eigen::Vector2d> points, double clearance) {
  const Eigen::Vector2d lo = a.cwiseMin(b).array() - clearance;
  const Eigen::Vector2d hi = a.cwiseMax(b).array() + clearance;
  for (const Eigen::Vector2d& q : points) {
    if ((q.array() < lo.array()).any() || (q.array() > hi.array()).any()) continue;
    if (SegmentDistance(q, a, b) < clearance) return false;
  }
  return true;
}

/// A uniform double in [0, 1) from 53 bits of the generator (the same on every platform,
/// unlike std::uniform_real_distribution).
double Uniform(std::mt19937& rng) {
  const std::uint64_t hi = rng() >> 5;  // 27 bits
  const std::uint64_t lo = rng() >> 6;  // 26 bits
  return static_cast<double>((hi << 26) | lo) * 0x1.0p-53;
}

}  // namespace

void ClusterObstacles(std::span<const Eigen::Vector2d> points, double gap,
                      const Eigen::Vector2d& start, const Eigen::Vector2d& goal, double max_dist,
                      int max_clusters, std::vector<Eigen::Vector2d>* reps) {
  reps->clear();
  const std::size_t n = points.size();
  std::size_t first = 0;
  // Distances of the kept clusters, to keep the nearest when there are too many.
  auto consider = [&](std::size_t begin, std::size_t end) {  // [begin, end)
    const Eigen::Vector2d& rep = points[begin + (end - begin) / 2];
    if (!rep.allFinite() || SegmentDistance(rep, start, goal) > max_dist) return;
    if (static_cast<int>(reps->size()) < max_clusters) {
      reps->push_back(rep);
      return;
    }
    // Full: replace the farthest if this one is nearer.
    auto farthest = std::max_element(reps->begin(), reps->end(), [&](const auto& a, const auto& b) {
      return SegmentDistance(a, start, goal) < SegmentDistance(b, start, goal);
    });
    if (SegmentDistance(rep, start, goal) < SegmentDistance(*farthest, start, goal)) {
      *farthest = rep;
    }
  };
  for (std::size_t i = 1; i <= n; ++i) {
    if (i == n || !((points[i] - points[i - 1]).norm() < gap)) {
      consider(first, i);
      first = i;
    }
  }
}

void WindingAngles(std::span<const Eigen::Vector2d> polyline, std::span<const Eigen::Vector2d> reps,
                   double* out) {
  for (std::size_t l = 0; l < reps.size(); ++l) {
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
      const Eigen::Vector2d a = polyline[i] - reps[l];
      const Eigen::Vector2d b = polyline[i + 1] - reps[l];
      // Signed angle from a to b in (−π, π].
      sum += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    }
    out[l] = sum;
  }
}

bool SameClass(const double* a, const double* b, int n) {
  for (int l = 0; l < n; ++l) {
    if (!(std::abs(a[l] - b[l]) < std::numbers::pi)) return false;
  }
  return true;
}

TebRoadmap::TebRoadmap(const TebConfig& config)
    : config_(config),
      position_(kMaxNodes),
      progress_(kMaxNodes),
      edge_(static_cast<std::size_t>(kMaxNodes) * kMaxNodes, 0),
      path_(kMaxNodes),
      polyline_(kMaxNodes) {}

void TebRoadmap::Reset() { rng_.seed(std::mt19937::default_seed); }

void TebRoadmap::Build(const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                       std::span<const Eigen::Vector2d> points) {
  nodes_ = 0;
  const Eigen::Vector2d diff = goal - start;
  const double dist = diff.norm();
  if (!(dist > 1e-6)) return;
  const Eigen::Vector2d dir = diff / dist;
  const Eigen::Vector2d normal(-dir.y(), dir.x());
  const double length = dist * config_.roadmap_graph_area_length_scale;
  const Eigen::Vector2d centre = 0.5 * (start + goal);
  const double sample_clearance = config_.robot_radius + config_.min_obstacle_dist;

  // Samples (drawn even when rejected, so the sequence does not depend on the scan).
  position_[nodes_] = start;
  progress_[nodes_++] = 0.0;
  const int samples = std::min(config_.roadmap_graph_no_samples, kMaxSamples);
  for (int k = 0; k < samples; ++k) {
    const double u = Uniform(rng_) - 0.5;
    const double w = Uniform(rng_) - 0.5;
    const Eigen::Vector2d q =
        centre + u * length * dir + w * config_.roadmap_graph_area_width * normal;
    bool clear = true;
    for (const Eigen::Vector2d& o : points) {
      if ((o - q).squaredNorm() < sample_clearance * sample_clearance) {
        clear = false;
        break;
      }
    }
    if (!clear) continue;
    position_[nodes_] = q;
    progress_[nodes_++] = (q - start).dot(dir);
  }
  // Samples by progress (insertion sort: few and fixed buffers).
  for (int i = 2; i < nodes_; ++i) {
    for (int j = i; j > 1 && progress_[j] < progress_[j - 1]; --j) {
      std::swap(progress_[j], progress_[j - 1]);
      std::swap(position_[j], position_[j - 1]);
    }
  }
  position_[nodes_] = goal;
  progress_[nodes_++] = dist;

  std::fill(edge_.begin(), edge_.end(), 0);
  for (int i = 0; i < nodes_; ++i) {
    for (int j = i + 1; j < nodes_; ++j) {
      const Eigen::Vector2d e = position_[j] - position_[i];
      const double len = e.norm();
      if (!(progress_[j] > progress_[i]) || len < 1e-9) continue;
      if (e.dot(dir) / len <= config_.obstacle_heading_threshold) continue;
      if (!SegmentClear(position_[i], position_[j], points, config_.robot_radius)) continue;
      edge_[static_cast<std::size_t>(i) * kMaxNodes + j] = 1;
    }
  }
}

}  // namespace dgap::baselines
