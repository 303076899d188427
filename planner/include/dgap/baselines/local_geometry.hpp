// SPDX-License-Identifier: MIT
#pragma once

// Geometry shared by the classical baselines: progress along a polyline global path and the
// selection of a bounded set of nearby obstacle (scan) points. All points in one frame.

#include <Eigen/Core>
#include <span>
#include <vector>

namespace dgap::baselines {

/// Arc length [m] of the point of `path` closest to `p`, searching segments from
/// `*segment` on (never backwards, so a path that doubles back is followed in order) and
/// updating `*segment` to the segment of that point. `path` needs at least one point.
double ProjectOntoPath(std::span<const Eigen::Vector2d> path, const Eigen::Vector2d& p,
                       int* segment);

/// The point at arc length `s` [m] along `path`, clamped to its ends.
Eigen::Vector2d PointAtArcLength(std::span<const Eigen::Vector2d> path, double s);

/// Total length of `path` [m].
double PathLength(std::span<const Eigen::Vector2d> path);

/// Writes into `out` (cleared; capacity reserved by the caller) up to `count` points of
/// `points` nearest to `p` and within `cutoff` [m] of it, nearest first, skipping any point
/// closer than `min_spacing` [m] to one already chosen, so that a dense wall does not use up
/// every slot. Non-finite points are ignored. O(|points|·count), no allocation.
void SelectNearestPoints(const Eigen::Vector2d& p, std::span<const Eigen::Vector2d> points,
                         int count, double min_spacing, double cutoff,
                         std::vector<Eigen::Vector2d>* out);

}  // namespace dgap::baselines
