// SPDX-License-Identifier: MIT
#pragma once

// The baselines' name for the one solve-status enum (dgap/solve_status.hpp), shared with the
// tracking MPC's mpc::MpcStatus.

#include "dgap/solve_status.hpp"

namespace dgap::baselines {

using dgap::HasSolution;
using dgap::kNumSolveStatus;
using dgap::SolveStatus;
using dgap::ToString;

}  // namespace dgap::baselines
