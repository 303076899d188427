// SPDX-License-Identifier: MIT
#pragma once

// Private to the MPC local planner: the QP in solver-neutral sparse form and its Ipopt
// backend behind a pImpl (on the planners' shared IpoptSolver, planner/src/ipopt_solver.hpp).
//   min ½ zᵀ diag(h) z + cᵀz + c0   s.t.  g_L ≤ J z ≤ g_U,  z_L ≤ z ≤ z_U

#include <Eigen/Core>
#include <memory>
#include <string_view>
#include <vector>

#include "dgap/baselines/mpc_local_planner.hpp"
#include "dgap/mpc/condensable_qp.hpp"
#include "dgap/mpc/mpc_qp.hpp"

namespace dgap::baselines {

/// Value Ipopt treats as an infinite bound (its default nlp_upper_bound_inf is 1e19).
inline constexpr double kIpoptInfinity = mpc::kQpInfinity;

struct MpcLocalQp {
  int num_variables{0};
  int num_constraints{0};
  std::vector<double> hess_diag;  ///< h, size num_variables
  std::vector<int> hess_index;    ///< 0, 1, …, num_variables − 1 (the diagonal's structure)
  std::vector<double> linear;     ///< c
  double constant{0.0};           ///< c0
  std::vector<int> jac_rows, jac_cols;
  std::vector<double> jac_values;
  std::vector<double> z_lower, z_upper, g_lower, g_upper;

  double Objective(const double* z) const;
  void Gradient(const double* z, double* grad) const;
  void Constraints(const double* z, double* g) const;
  /// Views for ActiveSetQp: inputs v_0..v_{N−1}, states p_1..p_N, dynamics rows first.
  mpc::CondensableQp Condensable() const;
};

/// A primal-dual point: variables, bound multipliers, constraint multipliers (the tracking
/// MPC's type, so that ActiveSetQp writes it directly).
using QpIterate = mpc::QpPoint;

struct BackendOutcome {
  SolveStatus status{SolveStatus::kFailed};
  int iterations{0};
};

class MpcLocalIpopt final {
 public:
  /// `qp` must outlive the backend. @throws std::runtime_error if Ipopt fails to initialise.
  MpcLocalIpopt(const MpcLocalConfig& config, const MpcLocalQp* qp);
  ~MpcLocalIpopt();
  MpcLocalIpopt(const MpcLocalIpopt&) = delete;
  MpcLocalIpopt& operator=(const MpcLocalIpopt&) = delete;

  /// Solves from `start` (primal and dual when `warm`) into `solution`. Never throws.
  BackendOutcome Solve(const QpIterate& start, bool warm, QpIterate* solution) noexcept;
  bool SetOption(std::string_view name, std::string_view value);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dgap::baselines
