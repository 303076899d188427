// SPDX-License-Identifier: MIT
// The TEB planner's band as an NlpProblem for the planners' shared IpoptSolver.
#include <cmath>

#include "../ipopt_solver.hpp"
#include "teb_problem.hpp"

namespace dgap::baselines {
namespace {

class TebNlp final : public detail::NlpProblem {
 public:
  explicit TebNlp(TebProblem* problem) : problem_(problem) {}

  void Prepare() { objective_ = 0.0; }
  double objective() const { return objective_; }

  Sizes sizes() const override {
    return {.variables = problem_->num_variables(),
            .constraints = problem_->num_constraints(),
            .jacobian_entries = problem_->num_jacobian_entries(),
            .hessian_entries = problem_->num_hessian_entries()};
  }
  void Bounds(double* x_l, double* x_u, double* g_l, double* g_u) const override {
    problem_->Bounds(x_l, x_u, g_l, g_u);
  }
  // Primal start only (the previous band); StartDual keeps the default "none".
  void StartPrimal(double* x) const override { problem_->Pack(x); }
  bool Objective(const double* x, double* f) const override {
    *f = problem_->Objective(x);
    return std::isfinite(*f);
  }
  void Gradient(const double* x, double* grad) const override { problem_->Gradient(x, grad); }
  void Constraints(const double* x, double* g) const override { problem_->Constraints(x, g); }
  void JacobianStructure(int* rows, int* cols) const override {
    problem_->JacobianStructure(rows, cols);
  }
  void JacobianValues(const double* /*x*/, double* values) const override {
    problem_->JacobianValues(values);
  }
  void HessianStructure(int* rows, int* cols) const override {
    problem_->HessianStructure(rows, cols);
  }
  void HessianValues(const double* x, double obj_factor, const double* /*lambda*/,
                     double* values) const override {
    problem_->HessianValues(x, obj_factor, values);
  }
  bool Finalize(const double* x, const double* /*z_l*/, const double* /*z_u*/,
                const double* /*lambda*/, double objective) override {
    for (int i = 0; i < problem_->num_variables(); ++i) {
      if (!std::isfinite(x[i])) return false;  // leave the band as it was
    }
    problem_->Unpack(x);
    objective_ = objective;
    return true;
  }

 private:
  TebProblem* problem_;
  double objective_{0.0};
};

detail::IpoptSettings Settings(const TebConfig& config) {
  detail::IpoptSettings s;
  s.tol = config.tol;
  s.max_iter = config.no_inner_iterations;
  s.max_cpu_time = config.max_cpu_time;
  s.constant_hessian = false;  // the objective's Hessian changes with the iterate
  // The start is the previous band: close to optimal, so start with a small barrier.
  s.cold_mu_init = 1e-3;
  s.reoptimize = false;  // the band's size changes between solves
  return s;
}

}  // namespace

class TebIpopt::Impl {
 public:
  Impl(const TebConfig& config, TebProblem* problem) : solver_(Settings(config)), nlp_(problem) {
    solver_.SetOption("bound_push", "1e-4");
    solver_.SetOption("bound_frac", "1e-4");
  }

  TebSolveOutcome Solve() noexcept {
    nlp_.Prepare();
    const detail::NlpOutcome outcome = solver_.Solve(&nlp_, /*warm=*/false);
    TebSolveOutcome result;
    result.status = detail::ToStatus<SolveStatus>(outcome.status);
    result.iterations = outcome.iterations;
    result.objective = nlp_.objective();
    return result;
  }

  bool SetOption(std::string_view name, std::string_view value) {
    return solver_.SetOption(name, value);
  }

 private:
  detail::IpoptSolver solver_;
  TebNlp nlp_;
};

TebIpopt::TebIpopt(const TebConfig& config, TebProblem* problem)
    : impl_(std::make_unique<Impl>(config, problem)) {}
TebIpopt::~TebIpopt() = default;
TebSolveOutcome TebIpopt::Solve() noexcept { return impl_->Solve(); }
bool TebIpopt::SetOption(std::string_view name, std::string_view value) {
  return impl_->SetOption(name, value);
}

}  // namespace dgap::baselines
