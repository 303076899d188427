// SPDX-License-Identifier: MIT
#pragma once

// Private to the TEB planner: one band (positions, intervals, associated obstacles, homotopy
// signature) and its Ceres least-squares solver. teb_ceres.cpp is the only file that includes
// Ceres.

#include <Eigen/Core>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "dgap/baselines/teb_planner.hpp"
#include "teb_terms.hpp"

namespace dgap::baselines {

/// Most obstacle clusters taken into the homotopy signature (the nearest to the band's
/// start → goal segment are kept).
inline constexpr int kTebMaxClusters = 48;

/// The finite scan points bucketed in a uniform grid whose cells are at least half the
/// obstacle_cutoff_dist wide: the points within the cutoff of a pose lie in the 5 × 5 cells
/// around it (3 × 3 when the points spread so far that the cells are wider than the cutoff).
/// Built once per planning call; buffers grow only with the scan's size.
class TebPointGrid {
 public:
  /// Most cells per axis (the cells widen when the points spread farther).
  static constexpr int kMaxCellsPerAxis = 64;

  void Build(std::span<const Eigen::Vector2d> points, double cutoff);
  /// Appends to `out` the indices of the points in the cells around p (cell by cell).
  void Near(const Eigen::Vector2d& p, std::vector<int>* out) const;

 private:
  double cell_{1.0};
  int reach_{1};  ///< cells searched on each side of a point's cell
  Eigen::Vector2d origin_{Eigen::Vector2d::Zero()};
  int nx_{0};
  int ny_{0};
  std::vector<int> start_;  ///< per cell, its first entry in index_ (CSR, nx·ny + 1)
  std::vector<int> index_;  ///< point indices, cell by cell, ascending within a cell
};

struct TebBand {
  /// Lower bound of every ΔT [s].
  static constexpr double kMinTimeDiff = 0.01;

  explicit TebBand(const TebConfig& config);

  /// Positions p_0..p_n and intervals ΔT_0..ΔT_{n−1}, capacity max_samples: never
  /// reallocated, so the solver's parameter blocks can point into them.
  std::vector<Eigen::Vector2d> poses;
  std::vector<double> time_diffs;
  /// diff_drive: headings θ_0..θ_n (θ_0 the robot's, θ_n the local goal's), capacity
  /// max_samples; empty for a holonomic band.
  std::vector<double> yaws;
  Eigen::Vector2d v_start{Eigen::Vector2d::Zero()};  ///< measured velocity at p_0
  /// diff_drive: measured (v, ω) at p_0, clipped to the limits [m/s, rad/s].
  Eigen::Vector2d vw_start{Eigen::Vector2d::Zero()};
  bool final_goal{false};  ///< p_n is the global goal: the band ends at rest

  /// Obstacle points associated with pose i: obstacles[i·K + j], j < obstacle_count[i].
  std::vector<Eigen::Vector2d> obstacles;
  std::vector<int> obstacle_count;

  bool active{false};        ///< the slot holds a band
  bool initial_plan{false};  ///< seeded from the global path (selection_prefer_initial_plan)
  int signature_size{0};     ///< entries of `signature` in use (the cluster count)
  double signature[kTebMaxClusters]{};  ///< winding angle about each cluster [rad]

  SolveStatus status{SolveStatus::kFailed};  ///< of the last optimisation
  int iterations{0};                         ///< solver iterations in this call
  double cost{0.0};                          ///< Σ weight·penalty² after the last solve
  double obstacle_cost{0.0};                 ///< its obstacle terms
  /// weight_adapt_factor^k in outer iteration k: multiplies weight_obstacle in the solve.
  double obstacle_weight_scale{1.0};

  int segments() const { return static_cast<int>(time_diffs.size()); }
  double Duration() const;
  /// Σ over the free poses of the squared obstacle residuals of their associated points, with
  /// the current positions: the obstacle term at sqrt_obstacle·sqrt(obstacle_weight_scale),
  /// plus the inflation term when it is on; c.capacity = obstacles_per_pose (≤ 32).
  double ObstacleCost(const teb_terms::Constants& c) const;

  /// Associates the nearest scan points with every free pose.
  void Associate(std::span<const Eigen::Vector2d> points, const TebConfig& config,
                 std::vector<Eigen::Vector2d>* scratch);
  /// The same association, the candidates of each pose taken from `grid` (built on `points`)
  /// instead of from every point: the same result whenever at most capacity() of
  /// `candidates` points lie within the cutoff of a pose.
  void Associate(std::span<const Eigen::Vector2d> points, const TebPointGrid& grid,
                 const TebConfig& config, std::vector<int>* indices,
                 std::vector<std::pair<double, int>>* candidates);

 private:
  /// The nearest obstacles_per_pose of `scratch` at least obstacle_spacing apart, for pose i.
  void SelectNearest(int i, const TebConfig& config, const std::vector<Eigen::Vector2d>& scratch);
};

struct TebSolveOutcome {
  SolveStatus status{SolveStatus::kFailed};
  int iterations{0};
};

/// The band's least-squares solver: one backend per TebConfig::solver, "banded" (a banded
/// Levenberg-Marquardt, teb_banded.cpp) or "ceres" (teb_ceres.cpp: residual blocks created once
/// for every index (max_samples), the Problem rebuilt only when the band's pose count or
/// final-goal flag changes).
class TebSolver final {
 public:
  class Backend {
   public:
    virtual ~Backend() = default;
    virtual TebSolveOutcome Solve() noexcept = 0;
  };

  TebSolver(const TebConfig& config, TebBand* band);
  ~TebSolver();
  TebSolver(const TebSolver&) = delete;
  TebSolver& operator=(const TebSolver&) = delete;

  /// Optimises the band in place from its current state (a warm start) and sets its cost
  /// and obstacle_cost. Never throws; on failure the band is left as it was.
  TebSolveOutcome Solve() noexcept { return backend_->Solve(); }

 private:
  std::unique_ptr<Backend> backend_;
};

std::unique_ptr<TebSolver::Backend> MakeCeresTebBackend(const TebConfig& config, TebBand* band);
std::unique_ptr<TebSolver::Backend> MakeBandedTebBackend(const TebConfig& config, TebBand* band);
/// The diff_drive band's backend (teb_diff_drive.cpp): poses (x, y, θ) on Ceres.
std::unique_ptr<TebSolver::Backend> MakeDiffDriveTebBackend(const TebConfig& config, TebBand* band);

}  // namespace dgap::baselines
