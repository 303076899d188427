// SPDX-License-Identifier: MIT
#pragma once

// Private to the TEB planner: the band as an NLP over
//   z = [ΔT_0, p_1, ΔT_1, p_2, …, p_{n−1}, ΔT_{n−1}]   (3n − 2 variables, p_0 and p_n fixed)
// with 4n linear velocity rows and a soft least-squares objective Σ w·e(z)². The Hessian is
// the Gauss-Newton one, Σ 2w ∇e ∇eᵀ (as g2o uses), banded: no term spans more than 8
// consecutive variables. teb_ipopt.cpp is the only file that includes Ipopt.

#include <Eigen/Core>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "dgap/baselines/teb_planner.hpp"

namespace dgap::baselines {

struct TebProblem {
  /// Hessian half-bandwidth: an acceleration term spans p_{i−1}..p_{i+1}, ΔT_{i−1}, ΔT_i.
  static constexpr int kBand = 7;
  /// Lower bound of every ΔT [s].
  static constexpr double kMinTimeDiff = 0.01;

  explicit TebProblem(const TebConfig& config);

  // The band (positions p_0..p_n, intervals ΔT_0..ΔT_{n−1}), capacity max_samples.
  std::vector<Eigen::Vector2d> poses;
  std::vector<double> time_diffs;
  Eigen::Vector2d v_start{Eigen::Vector2d::Zero()};  ///< measured velocity at p_0
  bool final_goal{false};  ///< p_n is the global goal: the band ends at rest

  /// Obstacle points associated with pose i: obstacles[i·K + j], j < obstacle_count[i].
  std::vector<Eigen::Vector2d> obstacles;
  std::vector<int> obstacle_count;

  int segments() const { return static_cast<int>(time_diffs.size()); }
  int num_variables() const { return 3 * segments() - 2; }
  int num_constraints() const { return 4 * segments(); }
  int num_hessian_entries() const;
  int num_jacobian_entries() const;
  static int TimeIndex(int i) { return 3 * i; }
  static int PoseIndex(int i) { return 3 * i - 2; }  ///< x; y is +1 (i = 1..n−1)

  /// Associates the nearest scan points with every free pose.
  void Associate(std::span<const Eigen::Vector2d> points);

  /// Band → z and z → band.
  void Pack(double* z) const;
  void Unpack(const double* z);

  void Bounds(double* z_l, double* z_u, double* g_l, double* g_u) const;
  double Objective(const double* z) const;
  void Gradient(const double* z, double* grad) const;
  void Constraints(const double* z, double* g) const;
  void JacobianStructure(int* rows, int* cols) const;
  void JacobianValues(double* values) const;
  void HessianStructure(int* rows, int* cols) const;
  /// Gauss-Newton Hessian of the objective, scaled by `factor`, in HessianStructure order.
  void HessianValues(const double* z, double factor, double* values);

 private:
  /// Calls sink(weight, error, indices, derivatives, count) for every active term.
  template <class Sink>
  void ForEachTerm(const double* z, Sink&& sink) const;
  Eigen::Vector2d Pose(const double* z, int i) const;

  TebConfig config_;
  std::vector<double> hess_band_;         ///< row-major lower band, (kBand + 1) per variable
  std::vector<Eigen::Vector2d> scratch_;  ///< SelectNearestPoints output, capacity K
};

struct TebSolveOutcome {
  SolveStatus status{SolveStatus::kFailed};
  int iterations{0};
  double objective{0.0};
};

/// Ipopt behind a pImpl; one application reused for every solve.
class TebIpopt final {
 public:
  /// @throws std::runtime_error if Ipopt fails to initialise.
  TebIpopt(const TebConfig& config, TebProblem* problem);
  ~TebIpopt();
  TebIpopt(const TebIpopt&) = delete;
  TebIpopt& operator=(const TebIpopt&) = delete;

  /// Optimises the band in place from its current state. Never throws.
  TebSolveOutcome Solve() noexcept;
  bool SetOption(std::string_view name, std::string_view value);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dgap::baselines
