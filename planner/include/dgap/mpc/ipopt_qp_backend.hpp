// SPDX-License-Identifier: MIT
#pragma once

// Ipopt behind a pImpl: solves an MpcQp as a QP with constant Hessian and Jacobians. The
// IpoptApplication and the TNLP are created once and reused for every solve. No Ipopt type
// appears here: it runs on the planners' shared IpoptSolver (planner/src/ipopt_solver.cpp, the
// only file that includes Ipopt).

#include <memory>
#include <string_view>

#include "dgap/mpc/mpc_config.hpp"
#include "dgap/mpc/mpc_qp.hpp"

namespace dgap::mpc {

/// Ipopt's verdict, reduced to what the MPC distinguishes.
enum class QpSolveStatus {
  kSolved,
  kAcceptable,
  kMaxIter,
  kCpuTime,
  kInfeasible,
  kFailed,
};

struct QpSolveOutcome {
  QpSolveStatus status{QpSolveStatus::kFailed};
  int iterations{0};  ///< interior-point iterations of this solve
};

class IpoptQpBackend final {
 public:
  /// Configures Ipopt from `config` (tolerances, budgets, QP flags, warm-start pushes).
  /// `qp` must outlive the backend. @throws std::runtime_error if Ipopt fails to initialise.
  IpoptQpBackend(const MpcConfig& config, const MpcQp* qp);
  ~IpoptQpBackend();
  IpoptQpBackend(const IpoptQpBackend&) = delete;
  IpoptQpBackend& operator=(const IpoptQpBackend&) = delete;

  /// Solves the QP in its current state from `start` (primal only if !warm; primal and dual
  /// if warm) and writes the final iterate to `solution`. Not thread-safe (MUMPS).
  QpSolveOutcome Solve(const QpPoint& start, bool warm, QpPoint* solution);

  /// Sets one Ipopt option; numeric-looking values are set as numbers. False if rejected.
  bool SetOption(std::string_view name, std::string_view value);

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dgap::mpc
