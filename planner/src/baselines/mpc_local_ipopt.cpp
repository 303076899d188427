// SPDX-License-Identifier: MIT
// The MPC local planner's QP on the planners' shared IpoptSolver, as a QpNlp.
#include "mpc_local_ipopt.hpp"

#include <algorithm>

#include "../ipopt_solver.hpp"
#include "../qp_nlp.hpp"

namespace dgap::baselines {
namespace {

detail::QpArrays ArraysOf(const MpcLocalQp& qp) {
  return {.variables = qp.num_variables,
          .constraints = qp.num_constraints,
          .hess_index = qp.hess_index,
          .hess_values = qp.hess_diag,
          .jac_rows = qp.jac_rows,
          .jac_cols = qp.jac_cols,
          .jac_values = qp.jac_values,
          .z_lower = qp.z_lower,
          .z_upper = qp.z_upper,
          .g_lower = qp.g_lower,
          .g_upper = qp.g_upper};
}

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

mpc::CondensableQp MpcLocalQp::Condensable() const {
  return {.num_inputs = num_variables / 2,
          .num_states = num_variables / 2,
          .num_constraints = num_constraints,
          .hess_diag = hess_diag,
          .linear = linear,
          .constant = &constant,
          .jac_rows = jac_rows,
          .jac_cols = jac_cols,
          .jac_values = jac_values,
          .z_lower = z_lower,
          .z_upper = z_upper,
          .g_lower = g_lower,
          .g_upper = g_upper};
}

class MpcLocalIpopt::Impl {
 public:
  Impl(const MpcLocalConfig& config, const MpcLocalQp* qp)
      : solver_(Settings(config)), nlp_(qp, ArraysOf) {}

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
  detail::QpNlp<MpcLocalQp, QpIterate> nlp_;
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
