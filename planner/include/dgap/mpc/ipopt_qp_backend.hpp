// SPDX-License-Identifier: MIT
#pragma once

// Ipopt behind a pImpl for the QPs both MPCs build (the tracking MPC's MpcQp, the MPC local
// planner baseline's): a convex QP with a diagonal Hessian and linear constraints, read through
// its CondensableQp views, solved with constant Hessian and Jacobians. The IpoptApplication and
// the problem adapter are created once and reused for every solve. No Ipopt type appears here:
// it runs on the planners' shared IpoptSolver (planner/src/ipopt_solver.cpp, the only file that
// includes Ipopt).

#include <memory>
#include <string_view>

#include "dgap/mpc/condensable_qp.hpp"
#include "dgap/mpc/mpc_qp.hpp"
#include "dgap/solve_status.hpp"

namespace dgap::mpc {

/// How one MPC uses Ipopt on its QP; everything else is shared (planner/src/ipopt_solver.cpp).
struct IpoptQpSettings {
  double tol{1e-8};          ///< Ipopt's convergence tolerance `tol` [-]
  int max_iter{3000};        ///< iteration budget per solve [-]
  double max_cpu_time{1e6};  ///< CPU-time budget per solve [s]
  /// Initial barrier parameter of a warm (primal-dual) solve; a cold solve starts at 0.1 [-].
  double warm_mu_init{0.1};
  /// Ipopt's `min_refinement_steps`: iterative-refinement solves per step even when the
  /// residual is already small (Ipopt's default 1) [-].
  int min_refinement_steps{1};
  /// Re-solve with ReOptimizeTNLP, keeping Ipopt's problem adapter: for QPs whose structure
  /// never changes between solves. Otherwise a fresh adapter per solve (OptimizeTNLP).
  bool reoptimize{false};
};

class IpoptQpBackend final {
 public:
  /// The views of `qp` must stay valid (its arrays not resized) for the backend's life; their
  /// values may change between solves. @throws std::runtime_error if Ipopt fails to initialise.
  IpoptQpBackend(const IpoptQpSettings& settings, const CondensableQp& qp);
  ~IpoptQpBackend();
  IpoptQpBackend(const IpoptQpBackend&) = delete;
  IpoptQpBackend& operator=(const IpoptQpBackend&) = delete;

  /// Solves the QP in its current state from `start` (primal only if !warm; primal and dual
  /// if warm) and writes the final iterate to `solution`; Ipopt's verdict (never
  /// kInvalidInput) and its iterations. Not thread-safe (MUMPS).
  SolveOutcome Solve(const QpPoint& start, bool warm, QpPoint* solution) noexcept;

  /// Sets one Ipopt option; numeric-looking values are set as numbers. False if rejected.
  bool SetOption(std::string_view name, std::string_view value);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dgap::mpc
