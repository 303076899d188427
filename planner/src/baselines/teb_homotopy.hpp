// SPDX-License-Identifier: MIT
#pragma once

// Private to the TEB planner: homotopy classes as teb_local_planner explores them.
//  * Obstacles: the scan split into clusters (runs of consecutive points closer than the
//    robot's diameter: the robot cannot pass between them), each represented by its middle
//    point.
//  * Signature of a start → goal path: its winding angle about every cluster point. Two
//    paths with the same start and goal have winding angles that differ by multiples of 2π;
//    they are in the same class when every difference is below π (the winding-angle form of
//    Bhattacharya's H-signature, without its complex weights, which lose precision past
//    ~100 obstacles, teb#279).
//  * Candidates: a roadmap of samples in the start → goal rectangle, edges pointing forward
//    and clear of the scan by the robot radius, and a depth-first search of start → goal
//    paths, as the original's graph_search (the sampler a fixed-seed mt19937).

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "dgap/baselines/teb_planner.hpp"

namespace dgap::baselines {

/// Representative points of the clusters of `points` (in scan order) whose distance to the
/// segment start → goal is at most `max_dist`, at most `max_clusters`, the nearest kept.
void ClusterObstacles(std::span<const Eigen::Vector2d> points, double gap,
                      const Eigen::Vector2d& start, const Eigen::Vector2d& goal, double max_dist,
                      int max_clusters, std::vector<Eigen::Vector2d>* reps);

/// Winding angle of the polyline about each of `reps` into out[0..reps.size()) [rad].
void WindingAngles(std::span<const Eigen::Vector2d> polyline, std::span<const Eigen::Vector2d> reps,
                   double* out);

/// Same homotopy class: every winding angle differs by less than π.
bool SameClass(const double* a, const double* b, int n);

/// The exploration roadmap; buffers sized once.
class TebRoadmap {
 public:
  static constexpr int kMaxSamples = 62;
  static constexpr int kMaxExpansions = 4000;

  explicit TebRoadmap(const TebConfig& config);
  /// Restarts the sampler (episode start).
  void Reset();

  /// Samples a new roadmap between start and goal around `points`.
  void Build(const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
             std::span<const Eigen::Vector2d> points);

  /// Depth-first search of start → goal paths (the direct edge first); calls
  /// visit(std::span<const Eigen::Vector2d>) for each until it returns false or the search
  /// budget is used up.
  template <class Visit>
  void Search(Visit&& visit) {
    expansions_ = 0;
    stack_size_ = 0;
    if (nodes_ < 2) return;
    Dfs(0, visit);
  }

 private:
  template <class Visit>
  bool Dfs(int node, Visit& visit) {
    path_[stack_size_++] = node;
    bool go_on = true;
    const int goal = nodes_ - 1;
    if (node == goal) {
      for (int i = 0; i < stack_size_; ++i) polyline_[i] = position_[path_[i]];
      go_on = visit(std::span<const Eigen::Vector2d>(polyline_.data(), stack_size_));
    } else {
      // Goal first, then the samples in order of progress.
      for (int k = 0; k < nodes_ && go_on; ++k) {
        const int next = k == 0 ? goal : k;
        if (next == goal && k != 0) continue;
        if (!edge_[node * kMaxNodes + next]) continue;
        if (++expansions_ > kMaxExpansions) {
          go_on = false;
          break;
        }
        go_on = Dfs(next, visit);
      }
    }
    --stack_size_;
    return go_on;
  }

  static constexpr int kMaxNodes = kMaxSamples + 2;

  TebConfig config_;
  std::mt19937 rng_;
  int nodes_{0};
  std::vector<Eigen::Vector2d> position_;  ///< start, samples by progress, goal
  std::vector<double> progress_;
  std::vector<char> edge_;  ///< kMaxNodes² adjacency
  std::vector<int> path_;
  std::vector<Eigen::Vector2d> polyline_;
  int stack_size_{0};
  int expansions_{0};
};

}  // namespace dgap::baselines
