// SPDX-License-Identifier: MIT
#pragma once

// Private to the TEB planner: what its two Ceres backends (the holonomic band of teb_ceres.cpp
// and the diff-drive band of teb_diff_drive.cpp) set up alike.

#include <ceres/ceres.h>

#include <memory>

#include "dgap/solve_status.hpp"

namespace dgap::baselines::teb_ceres {

/// Levenberg–Marquardt, single-threaded and silent, at most `max_iterations` iterations.
inline ceres::Solver::Options SolverOptions(int max_iterations) {
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  // Measured on the classic_bench cases (README): sparse normal Cholesky on Eigen's
  // simplicial LDLT beats CHOLMOD, DENSE_QR, DENSE_NORMAL_CHOLESKY and SPARSE_SCHUR at
  // these sizes (10–60 poses).
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
  options.max_num_iterations = max_iterations;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  return options;
}

/// An empty problem that owns none of the terms and manifolds the backend keeps.
inline std::unique_ptr<ceres::Problem> NewProblem() {
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  po.disable_all_safety_checks = true;
  return std::make_unique<ceres::Problem>(po);
}

/// The planner's status for a Ceres termination.
inline SolveStatus ToStatus(const ceres::Solver::Summary& summary) {
  switch (summary.termination_type) {
    case ceres::CONVERGENCE:
    case ceres::USER_SUCCESS:
      return SolveStatus::kSolved;
    case ceres::NO_CONVERGENCE:
      return SolveStatus::kMaxIter;
    default:
      return SolveStatus::kFailed;
  }
}

}  // namespace dgap::baselines::teb_ceres
