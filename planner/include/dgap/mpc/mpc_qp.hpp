// SPDX-License-Identifier: MIT
#pragma once

// The MPC quadratic program in solver-neutral sparse form (no Ipopt types):
//   min_z ½ zᵀH z + cᵀz + c0   s.t.  g_L ≤ J z ≤ g_U,  z_L ≤ z ≤ z_U
// with z = [u_0 .. u_{N−1}, x_1 .. x_N] (u_k ∈ R², x_k = [p, v] ∈ R⁴; x_0 is data).
// Rows: 4N dynamics equalities, 2N gap-cone rows (two per v_k, k = 1..N), then M·N barrier
// rows (point j, step k = 0..N−1). The sparsity pattern depends on N and M only: inactive
// cone and barrier rows get zero coefficients and the trivially true bound 0 ≥ −1, so the
// structure never changes between solves. H, J are constant within a solve.

#include <Eigen/Core>
#include <span>
#include <vector>

#include "dgap/mpc/condensable_qp.hpp"
#include "dgap/mpc/double_integrator.hpp"
#include "dgap/mpc/mpc_config.hpp"

namespace dgap::mpc {

/// The selected gap's two end points in the MPC frame F [m]. Left = counter-clockwise end,
/// right = clockwise end, as seen from the robot (spec conventions).
struct GapCone {
  Eigen::Vector2d p_left{Eigen::Vector2d::Zero()};
  Eigen::Vector2d p_right{Eigen::Vector2d::Zero()};
};

/// A primal-dual point of the QP: z, bound multipliers and constraint multipliers.
struct QpPoint {
  Eigen::VectorXd z;        ///< decision variables
  Eigen::VectorXd z_lower;  ///< multipliers of z ≥ z_L (≥ 0)
  Eigen::VectorXd z_upper;  ///< multipliers of z ≤ z_U (≥ 0)
  Eigen::VectorXd lambda;   ///< constraint multipliers
  double objective{0.0};

  void Resize(int num_variables, int num_constraints);
};

/// Value that solvers treat as an infinite bound.
inline constexpr double kQpInfinity = 2e19;

/// Builds and holds the QP. Construct from a validated config; Update() per solve.
class MpcQp final {
 public:
  /// `r_infl`: the robot's inflated radius (≥ 0, finite) [m]; the barriers keep
  /// config.inflation_margin times it.
  MpcQp(const MpcConfig& config, double r_infl);

  /// Rewrites costs, bounds and Jacobian values for one solve (structure unchanged).
  /// `p_des` has exactly N entries; `gap` may be null. Does not allocate.
  /// Gap cone: with bearings β_r, β_l of the gap points seen from p_0 and α the
  /// counter-clockwise angle from right to left, α < π gives the two half-planes
  /// n_r·v ≥ 0, n_l·v ≥ 0 (inward normals of the bearing rays); a gap at least π wide is not
  /// convex and is replaced by its inscribed half-plane η_c·v ≥ 0 about the centre bearing.
  /// The cone applies to v_1..v_{K−1}, K being the first step whose desired position lies
  /// past the gap line (p_r→p_l); it is dropped when p_0 is already past that line.
  /// Barriers: the nearest finite scan point within `barrier_range` in each of M bearing
  /// sectors around p_0 (nearest-overall would put every barrier on the closest wall), each
  /// with the half-plane h(p) = n·(p − o) − r_b ≥ 0 chained as h_{k+1} ≥ (1 − γ) h_k, r_b
  /// being barrier_radius(). Every tangent normal n keeps ‖p − o‖ ≥ r_b; of those with
  /// h(p_0) > 0 the one
  /// closest to the radial direction (p_0 − o)/‖p_0 − o‖ that also keeps every desired
  /// position outside, else the one with the largest worst-case desired margin. A tangent
  /// fixed radially at p_0 would wall off a doorway whose post corner the path rounds.
  void Update(const State& x0, std::span<const Eigen::Vector2d> p_des, const GapCone* gap,
              std::span<const Eigen::Vector2d> obstacles);

  int horizon() const { return n_; }
  int num_variables() const { return 6 * n_; }
  int num_constraints() const { return (6 + m_) * n_; }
  int num_barrier_slots() const { return m_; }
  /// r_b = config.inflation_margin · r_infl, the clearance every barrier keeps [m].
  double barrier_radius() const { return r_barrier_; }

  /// Index of u_k (k = 0..N−1) and of x_k (k = 1..N) in z.
  int InputIndex(int k) const { return 2 * k; }
  int StateIndex(int k) const { return 2 * n_ + 4 * (k - 1); }
  /// First row of the dynamics block x_{k+1} = A x_k + B u_k (k = 0..N−1).
  int DynamicsRow(int k) const { return 4 * k; }
  /// Cone row on v_k (k = 1..N), side 0 = right ray, 1 = left ray.
  int ConeRow(int k, int side) const { return 4 * n_ + 2 * (k - 1) + side; }
  /// Barrier row of point slot j at step k: h_{k+1} ≥ (1 − γ) h_k (k = 0..N−1).
  int BarrierRow(int j, int k) const { return 6 * n_ + j * n_ + k; }

  /// Views of this QP for its solvers (ActiveSetQp, IpoptQpBackend; objective, gradient and
  /// constraint values): inputs u_0..u_{N−1}, states x_1..x_N, dynamics rows first. Valid for
  /// the life of this object.
  CondensableQp Condensable() const;

  // Sparse structure (0-based triplets).
  std::span<const int> jac_rows() const { return jac_rows_; }
  std::span<const int> jac_cols() const { return jac_cols_; }
  std::span<const double> jac_values() const { return jac_values_; }
  std::span<const double> z_lower() const { return z_lower_; }
  std::span<const double> z_upper() const { return z_upper_; }
  std::span<const double> g_lower() const { return g_lower_; }
  std::span<const double> g_upper() const { return g_upper_; }

  /// Steps carrying the cone in the last Update, and barrier slots in use.
  int cone_steps() const { return cone_steps_; }
  int active_barriers() const { return active_barriers_; }
  /// Obstacle point and unit normal of barrier slot j; only meaningful if barrier_active(j).
  const Eigen::Vector2d& barrier_point(int j) const { return barrier_points_[j]; }
  const Eigen::Vector2d& barrier_normal(int j) const { return barrier_normals_[j]; }
  bool barrier_active(int j) const { return barrier_active_[j] != 0; }

 private:
  int AddJacobianEntry(int row, int col, double value);
  void UpdateCone(const State& x0, std::span<const Eigen::Vector2d> p_des, const GapCone* gap);
  void SelectBarrierPoints(const Eigen::Vector2d& p0, std::span<const Eigen::Vector2d> obstacles,
                           std::span<const Eigen::Vector2d> p_des);
  void UpdateBarriers(const Eigen::Vector2d& p0);
  Eigen::Vector2d BarrierNormal(const Eigen::Vector2d& p0, const Eigen::Vector2d& o, double d0,
                                std::span<const Eigen::Vector2d> p_des) const;

  MpcConfig config_;
  int n_;             ///< horizon N
  int m_;             ///< barrier slots M
  double r_barrier_;  ///< barrier_radius() [m]

  // Cost ½ zᵀ diag(h) z + cᵀz + c0.
  std::vector<double> hess_diag_;    ///< diagonal of H, size 6N
  std::vector<double> linear_cost_;  ///< c
  double constant_cost_{0.0};        ///< c0
  std::vector<int> hess_index_;      ///< variables with a nonzero Hessian diagonal

  // Constraint Jacobian triplets and per-row offsets into them.
  std::vector<int> jac_rows_, jac_cols_;
  std::vector<double> jac_values_;
  std::vector<int> cone_nz_;     ///< first triplet of each cone row (2 entries: v_x, v_y)
  std::vector<int> barrier_nz_;  ///< first triplet of each barrier row (p_{k+1}[, p_k])

  std::vector<double> z_lower_, z_upper_, g_lower_, g_upper_;

  // Barrier selection scratch, one slot per bearing sector.
  std::vector<Eigen::Vector2d> barrier_points_;
  std::vector<Eigen::Vector2d> barrier_normals_;
  std::vector<double> barrier_distance_;
  std::vector<char> barrier_active_;

  int cone_steps_{0};
  int active_barriers_{0};
};

}  // namespace dgap::mpc
