// SPDX-License-Identifier: MIT
#pragma once

// Outcome of one solve of an optimisation-based planner or controller: the tracking MPC
// (mpc::MpcStatus), the classical baselines, MPC local planner and TEB
// (baselines::SolveStatus), and the solvers under them (Ipopt, the QP backend) are this one
// enum. Only kSolved and kAcceptable carry a
// solution; every other value means the caller got the braking fallback.

#include <string_view>

namespace dgap {

enum class SolveStatus {
  kSolved,        ///< converged: Ipopt to `tol`, or an exact active-set solution.
  kAcceptable,    ///< Ipopt stopped at its "acceptable" tolerance; solution used.
  kMaxIter,       ///< iteration budget exhausted.
  kCpuTime,       ///< CPU-time budget exhausted (should never bind in normal runs).
  kInfeasible,    ///< no feasible point found (local infeasibility or restoration failure).
  kFailed,        ///< any other solver failure, or a non-finite solution.
  kInvalidInput,  ///< non-finite or malformed inputs; the solver was not called.
};

/// Number of SolveStatus values, for per-status counters.
inline constexpr int kNumSolveStatus = 7;
static_assert(static_cast<int>(SolveStatus::kInvalidInput) + 1 == kNumSolveStatus);

/// The verdict of one solver call and what it took.
struct SolveOutcome {
  SolveStatus status{SolveStatus::kFailed};
  int iterations{0};  ///< solver iterations of this call [-]
};

/// Short stable name of `status` ("solved", "max_iter", ...), for metrics files.
std::string_view ToString(SolveStatus status);

/// True when the result carries a usable solution.
inline bool HasSolution(SolveStatus status) {
  return status == SolveStatus::kSolved || status == SolveStatus::kAcceptable;
}

}  // namespace dgap
