// SPDX-License-Identifier: MIT
#include "../../planner/src/ipopt_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dgap::detail {
namespace {

/// min (x₀ − 2)² + (x₁ − 1)² s.t. x₀ + x₁ ≤ 2, 0 ≤ x ≤ 10: the solution is (1.5, 0.5) with
/// multiplier 1 on the constraint.
class Projection final : public NlpProblem {
 public:
  Sizes sizes() const override { return {2, 1, 2, 2}; }
  void Bounds(double* x_lower, double* x_upper, double* g_lower, double* g_upper) const override {
    x_lower[0] = x_lower[1] = 0.0;
    x_upper[0] = x_upper[1] = 10.0;
    g_lower[0] = -1e20;
    g_upper[0] = 2.0;
  }
  void StartPrimal(double* x) const override { x[0] = x[1] = start_; }
  bool Objective(const double* x, double* f) const override {
    *f = (x[0] - 2.0) * (x[0] - 2.0) + (x[1] - 1.0) * (x[1] - 1.0);
    return std::isfinite(*f);
  }
  void Gradient(const double* x, double* grad) const override {
    grad[0] = 2.0 * (x[0] - 2.0);
    grad[1] = 2.0 * (x[1] - 1.0);
  }
  void Constraints(const double* x, double* g) const override { g[0] = x[0] + x[1]; }
  void JacobianStructure(int* rows, int* cols) const override {
    rows[0] = rows[1] = 0;
    cols[0] = 0;
    cols[1] = 1;
  }
  void JacobianValues(const double*, double* values) const override { values[0] = values[1] = 1.0; }
  void HessianStructure(int* rows, int* cols) const override {
    rows[0] = cols[0] = 0;
    rows[1] = cols[1] = 1;
  }
  void HessianValues(const double*, double obj_factor, const double*,
                     double* values) const override {
    values[0] = values[1] = 2.0 * obj_factor;
  }
  bool Finalize(const double* x, const double*, const double*, const double* lambda,
                double objective) override {
    x_[0] = x[0];
    x_[1] = x[1];
    lambda_ = lambda[0];
    objective_ = objective;
    return accept_;
  }

  double start_{0.2};
  bool accept_{true};
  double x_[2]{};
  double lambda_{0.0};
  double objective_{0.0};
};

TEST(IpoptSolverTest, SolvesASmallConstrainedProblem) {
  IpoptSolver solver(IpoptSettings{});
  Projection problem;
  const SolveOutcome outcome = solver.Solve(&problem, false);
  ASSERT_EQ(outcome.status, SolveStatus::kSolved);
  EXPECT_GT(outcome.iterations, 0);
  EXPECT_NEAR(problem.x_[0], 1.5, 1e-6);
  EXPECT_NEAR(problem.x_[1], 0.5, 1e-6);
  EXPECT_NEAR(problem.objective_, 0.5, 1e-6);
  EXPECT_NEAR(std::abs(problem.lambda_), 1.0, 1e-5);
}

TEST(IpoptSolverTest, ARejectedFinalIterateIsAFailure) {
  IpoptSolver solver(IpoptSettings{});
  Projection problem;
  problem.accept_ = false;
  EXPECT_EQ(solver.Solve(&problem, false).status, SolveStatus::kFailed);
}

TEST(IpoptSolverTest, TheIterationBudgetBinds) {
  IpoptSettings settings;
  settings.max_iter = 1;
  IpoptSolver solver(settings);
  Projection problem;
  problem.start_ = 9.0;
  EXPECT_EQ(solver.Solve(&problem, false).status, SolveStatus::kMaxIter);
}

TEST(IpoptSolverTest, OptionsAreCheckedByIpopt) {
  IpoptSolver solver(IpoptSettings{});
  EXPECT_TRUE(solver.SetOption("max_iter", "20"));
  EXPECT_TRUE(solver.SetOption("mu_init", "0.01"));
  EXPECT_FALSE(solver.SetOption("no_such_ipopt_option", "1"));
}

}  // namespace
}  // namespace dgap::detail
