// SPDX-License-Identifier: MIT
// The MPC local planner's QP as an NlpProblem for the planners' shared IpoptSolver.
#include "mpc_local_ipopt.hpp"

#include <algorithm>

#include "../ipopt_solver.hpp"

namespace dgap::baselines {
namespace {

class LocalQpNlp final : public detail::NlpProblem {
 public:
  explicit LocalQpNlp(const MpcLocalQp* qp) : qp_(qp) {}

  void Prepare(const QpIterate* start, QpIterate* solution) {
    start_ = start;
    solution_ = solution;
  }

  Sizes sizes() const override {
    return {.variables = qp_->num_variables,
            .constraints = qp_->num_constraints,
            .jacobian_entries = static_cast<int>(qp_->jac_values.size()),
            .hessian_entries = qp_->num_variables};  // diagonal
  }
  void Bounds(double* x_l, double* x_u, double* g_l, double* g_u) const override {
    std::copy(qp_->z_lower.begin(), qp_->z_lower.end(), x_l);
    std::copy(qp_->z_upper.begin(), qp_->z_upper.end(), x_u);
    std::copy(qp_->g_lower.begin(), qp_->g_lower.end(), g_l);
    std::copy(qp_->g_upper.begin(), qp_->g_upper.end(), g_u);
  }
  void StartPrimal(double* x) const override { std::copy_n(start_->z.data(), start_->z.size(), x); }
  bool StartDual(double* z_l, double* z_u, double* lambda) const override {
    std::copy_n(start_->z_lower.data(), start_->z_lower.size(), z_l);
    std::copy_n(start_->z_upper.data(), start_->z_upper.size(), z_u);
    std::copy_n(start_->lambda.data(), start_->lambda.size(), lambda);
    return true;
  }
  bool Objective(const double* x, double* f) const override {
    *f = qp_->Objective(x);
    return true;
  }
  void Gradient(const double* x, double* grad) const override { qp_->Gradient(x, grad); }
  void Constraints(const double* x, double* g) const override { qp_->Constraints(x, g); }
  void JacobianStructure(int* rows, int* cols) const override {
    std::copy(qp_->jac_rows.begin(), qp_->jac_rows.end(), rows);
    std::copy(qp_->jac_cols.begin(), qp_->jac_cols.end(), cols);
  }
  void JacobianValues(const double* /*x*/, double* values) const override {
    std::copy(qp_->jac_values.begin(), qp_->jac_values.end(), values);
  }
  void HessianStructure(int* rows, int* cols) const override {
    for (int i = 0; i < qp_->num_variables; ++i) rows[i] = cols[i] = i;
  }
  void HessianValues(const double* /*x*/, double obj_factor, const double* /*lambda*/,
                     double* values) const override {
    for (int i = 0; i < qp_->num_variables; ++i) values[i] = obj_factor * qp_->hess_diag[i];
  }
  bool Finalize(const double* x, const double* z_l, const double* z_u, const double* lambda,
                double objective) override {
    std::copy_n(x, solution_->z.size(), solution_->z.data());
    std::copy_n(z_l, solution_->z_lower.size(), solution_->z_lower.data());
    std::copy_n(z_u, solution_->z_upper.size(), solution_->z_upper.data());
    std::copy_n(lambda, solution_->lambda.size(), solution_->lambda.data());
    solution_->objective = objective;
    return true;
  }

 private:
  const MpcLocalQp* qp_;
  const QpIterate* start_{nullptr};
  QpIterate* solution_{nullptr};
};

detail::IpoptSettings Settings(const MpcLocalConfig& config) {
  detail::IpoptSettings s;
  s.tol = config.tol;
  s.max_iter = config.max_iter;
  s.max_cpu_time = config.max_cpu_time;
  s.constant_hessian = true;
  // Measured with bench/classic_bench.cpp: 1e-4 needs fewer iterations than 1e-6 (the
  // shifted point is not central once pedestrians move the half-planes).
  s.warm_mu_init = 1e-4;
  // A fresh problem adapter per solve (OptimizeTNLP), as this planner was tuned with.
  s.reoptimize = false;
  return s;
}

}  // namespace

double MpcLocalQp::Objective(const double* z) const {
  double f = constant;
  for (int i = 0; i < num_variables; ++i) f += (0.5 * hess_diag[i] * z[i] + linear[i]) * z[i];
  return f;
}

void MpcLocalQp::Gradient(const double* z, double* grad) const {
  for (int i = 0; i < num_variables; ++i) grad[i] = hess_diag[i] * z[i] + linear[i];
}

void MpcLocalQp::Constraints(const double* z, double* g) const {
  std::fill_n(g, num_constraints, 0.0);
  for (std::size_t e = 0; e < jac_values.size(); ++e) {
    g[jac_rows[e]] += jac_values[e] * z[jac_cols[e]];
  }
}

class MpcLocalIpopt::Impl {
 public:
  Impl(const MpcLocalConfig& config, const MpcLocalQp* qp) : solver_(Settings(config)), nlp_(qp) {}

  BackendOutcome Solve(const QpIterate& start, bool warm, QpIterate* solution) noexcept {
    nlp_.Prepare(&start, solution);
    const detail::NlpOutcome outcome = solver_.Solve(&nlp_, warm);
    return {.status = detail::ToStatus<SolveStatus>(outcome.status),
            .iterations = outcome.iterations};
  }

  bool SetOption(std::string_view name, std::string_view value) {
    return solver_.SetOption(name, value);
  }

 private:
  detail::IpoptSolver solver_;
  LocalQpNlp nlp_;
};

MpcLocalIpopt::MpcLocalIpopt(const MpcLocalConfig& config, const MpcLocalQp* qp)
    : impl_(std::make_unique<Impl>(config, qp)) {}
MpcLocalIpopt::~MpcLocalIpopt() = default;
BackendOutcome MpcLocalIpopt::Solve(const QpIterate& start, bool warm,
                                    QpIterate* solution) noexcept {
  return impl_->Solve(start, warm, solution);
}
bool MpcLocalIpopt::SetOption(std::string_view name, std::string_view value) {
  return impl_->SetOption(name, value);
}

}  // namespace dgap::baselines
