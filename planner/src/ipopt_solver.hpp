// SPDX-License-Identifier: MIT
#pragma once

// The planners' one way into Ipopt. An NLP is described by NlpProblem (Ipopt's TNLP shape,
// without Ipopt types); IpoptSolver owns one IpoptApplication configured with the choices
// every planner here shares and solves any NlpProblem. ipopt_solver.cpp is the only file
// that includes Ipopt. Private to the planner library.
//
// Not thread-safe, and no two solvers may solve concurrently in one process: MUMPS inside
// Debian's Ipopt 3.11 has global state.

#include <memory>
#include <string_view>

#include "dgap/solve_status.hpp"

namespace dgap::detail {

/// min f(x) s.t. g_L ≤ g(x) ≤ g_U, x_L ≤ x ≤ x_U, with sparse Jacobian and Hessian of the
/// Lagrangian in 0-based triplets (lower triangle for the Hessian). Callbacks must not
/// allocate if the caller wants allocation-free solves.
class NlpProblem {
 public:
  struct Sizes {
    int variables{0};
    int constraints{0};
    int jacobian_entries{0};
    int hessian_entries{0};
  };
  virtual ~NlpProblem() = default;

  virtual Sizes sizes() const = 0;
  virtual void Bounds(double* x_lower, double* x_upper, double* g_lower, double* g_upper) const = 0;
  /// The primal starting point.
  virtual void StartPrimal(double* x) const = 0;
  /// The starting multipliers, asked for in warm solves only; false if there are none.
  virtual bool StartDual(double* /*z_lower*/, double* /*z_upper*/, double* /*lambda*/) const {
    return false;
  }
  /// False makes Ipopt treat the point as an evaluation error (e.g. a non-finite value).
  virtual bool Objective(const double* x, double* f) const = 0;
  virtual void Gradient(const double* x, double* grad) const = 0;
  virtual void Constraints(const double* x, double* g) const = 0;
  virtual void JacobianStructure(int* rows, int* cols) const = 0;
  virtual void JacobianValues(const double* x, double* values) const = 0;
  virtual void HessianStructure(int* rows, int* cols) const = 0;
  /// obj_factor·∇²f + Σ λ_i ∇²g_i at x.
  virtual void HessianValues(const double* x, double obj_factor, const double* lambda,
                             double* values) const = 0;
  /// The final iterate. Return false to reject it: the solve then counts as failed.
  virtual bool Finalize(const double* x, const double* z_lower, const double* z_upper,
                        const double* lambda, double objective) = 0;
};

/// How one planner uses Ipopt; everything else is shared (see ipopt_solver.cpp).
struct IpoptSettings {
  double tol{1e-8};          ///< `tol`
  int max_iter{3000};        ///< iteration budget per solve
  double max_cpu_time{1e6};  ///< CPU-time budget per solve [s]
  /// A QP: Hessian evaluated once per solve (`hessian_constant`). Constraint Jacobians are
  /// always linear here (`jac_c_constant`, `jac_d_constant`).
  bool constant_hessian{false};
  double cold_mu_init{0.1};  ///< initial barrier parameter of a cold solve
  double warm_mu_init{0.1};  ///< initial barrier parameter of a warm (primal-dual) solve
  /// Re-solve with ReOptimizeTNLP (keeps Ipopt's problem adapter): for problems whose
  /// structure and size never change between solves.
  bool reoptimize{false};
};

class IpoptSolver final {
 public:
  /// @throws std::runtime_error if Ipopt fails to initialise.
  explicit IpoptSolver(const IpoptSettings& settings);
  ~IpoptSolver();
  IpoptSolver(const IpoptSolver&) = delete;
  IpoptSolver& operator=(const IpoptSolver&) = delete;

  /// Solves `problem` from its starting point: primal-dual with warm_mu_init when `warm`,
  /// primal with cold_mu_init otherwise. With `reoptimize`, every call must pass the same
  /// problem object. Never throws.
  /// Ipopt's verdict as a SolveStatus (never kInvalidInput) and its interior-point iterations.
  SolveOutcome Solve(NlpProblem* problem, bool warm) noexcept;

  /// Sets one Ipopt option: integer-looking values as integers, then numbers, then strings.
  /// "mu_init" and "warm_mu_init" set the cold and warm barrier parameters, "max_cpu_time"
  /// the per-solve budget. False if Ipopt rejects it.
  bool SetOption(std::string_view name, std::string_view value);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dgap::detail
