// SPDX-License-Identifier: MIT
#include "dgap/solve_status.hpp"

namespace dgap {

std::string_view ToString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kSolved:
      return "solved";
    case SolveStatus::kAcceptable:
      return "acceptable";
    case SolveStatus::kMaxIter:
      return "max_iter";
    case SolveStatus::kCpuTime:
      return "cpu_time";
    case SolveStatus::kInfeasible:
      return "infeasible";
    case SolveStatus::kFailed:
      return "failed";
    case SolveStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

}  // namespace dgap
