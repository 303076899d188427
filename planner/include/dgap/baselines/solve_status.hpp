// SPDX-License-Identifier: MIT
#pragma once

// Outcome of one solve of a classical baseline planner (MPC local planner, TEB). Only kSolved
// and kAcceptable carry a solution; every other value means the caller got the braking
// fallback.

#include <string_view>

namespace dgap::baselines {

enum class SolveStatus {
  kSolved,        ///< Ipopt converged to `tol`.
  kAcceptable,    ///< Ipopt stopped at its "acceptable" tolerance; solution used.
  kMaxIter,       ///< iteration budget exhausted.
  kCpuTime,       ///< CPU-time guard exhausted (should never bind in normal runs).
  kInfeasible,    ///< no feasible point found (local infeasibility or restoration failure).
  kFailed,        ///< any other solver failure, or a non-finite solution.
  kInvalidInput,  ///< non-finite or malformed inputs; the solver was not called.
};

/// Number of SolveStatus values, for per-status counters.
inline constexpr int kNumSolveStatus = 7;

/// Short stable name of `status` ("solved", "max_iter", ...), for metrics files.
std::string_view ToString(SolveStatus status);

/// True when the result carries a usable solution.
inline bool HasSolution(SolveStatus status) {
  return status == SolveStatus::kSolved || status == SolveStatus::kAcceptable;
}

}  // namespace dgap::baselines
