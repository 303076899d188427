// SPDX-License-Identifier: MIT
// A CondensableQp as an NlpProblem on the planners' shared IpoptSolver. Callbacks copy
// between buffers sized at construction: nothing allocates per evaluation.
#include "dgap/mpc/ipopt_qp_backend.hpp"

#include <algorithm>
#include <string>

#include "../ipopt_solver.hpp"

namespace dgap::mpc {
namespace {

detail::IpoptSettings SolverSettings(const IpoptQpSettings& settings) {
  detail::IpoptSettings s;
  s.tol = settings.tol;
  s.max_iter = settings.max_iter;
  s.max_cpu_time = settings.max_cpu_time;
  s.constant_hessian = true;
  s.warm_mu_init = settings.warm_mu_init;
  s.reoptimize = settings.reoptimize;
  return s;
}

/// min ½ zᵀ diag(h) z + cᵀz + c0 s.t. g_L ≤ J z ≤ g_U, z_L ≤ z ≤ z_U; the Hessian's structure
/// is the QP's hess_index.
class QpNlp final : public detail::NlpProblem {
 public:
  explicit QpNlp(const CondensableQp& qp) : qp_(qp) {}

  /// Points the next solve at its starting point and output buffer.
  void Prepare(const QpPoint* start, QpPoint* solution) {
    start_ = start;
    solution_ = solution;
  }

  Sizes sizes() const override {
    return {.variables = qp_.num_variables(),
            .constraints = qp_.num_constraints,
            .jacobian_entries = static_cast<int>(qp_.jac_values.size()),
            .hessian_entries = static_cast<int>(qp_.hess_index.size())};
  }
  void Bounds(double* x_l, double* x_u, double* g_l, double* g_u) const override {
    std::copy(qp_.z_lower.begin(), qp_.z_lower.end(), x_l);
    std::copy(qp_.z_upper.begin(), qp_.z_upper.end(), x_u);
    std::copy(qp_.g_lower.begin(), qp_.g_lower.end(), g_l);
    std::copy(qp_.g_upper.begin(), qp_.g_upper.end(), g_u);
  }
  void StartPrimal(double* x) const override { std::copy_n(start_->z.data(), start_->z.size(), x); }
  bool StartDual(double* z_l, double* z_u, double* lambda) const override {
    std::copy_n(start_->z_lower.data(), start_->z_lower.size(), z_l);
    std::copy_n(start_->z_upper.data(), start_->z_upper.size(), z_u);
    std::copy_n(start_->lambda.data(), start_->lambda.size(), lambda);
    return true;
  }
  bool Objective(const double* x, double* f) const override {
    *f = qp_.Objective(x);
    return true;
  }
  void Gradient(const double* x, double* grad) const override { qp_.Gradient(x, grad); }
  void Constraints(const double* x, double* g) const override { qp_.Constraints(x, g); }
  void JacobianStructure(int* rows, int* cols) const override {
    std::copy(qp_.jac_rows.begin(), qp_.jac_rows.end(), rows);
    std::copy(qp_.jac_cols.begin(), qp_.jac_cols.end(), cols);
  }
  void JacobianValues(const double* /*x*/, double* values) const override {
    std::copy(qp_.jac_values.begin(), qp_.jac_values.end(), values);
  }
  void HessianStructure(int* rows, int* cols) const override {  // diagonal
    std::copy(qp_.hess_index.begin(), qp_.hess_index.end(), rows);
    std::copy(qp_.hess_index.begin(), qp_.hess_index.end(), cols);
  }
  void HessianValues(const double* /*x*/, double obj_factor, const double* /*lambda*/,
                     double* values) const override {
    for (std::size_t i = 0; i < qp_.hess_index.size(); ++i) {
      values[i] = obj_factor * qp_.hess_diag[static_cast<std::size_t>(qp_.hess_index[i])];
    }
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
  CondensableQp qp_;
  const QpPoint* start_{nullptr};
  QpPoint* solution_{nullptr};
};

}  // namespace

class IpoptQpBackend::Impl {
 public:
  Impl(const IpoptQpSettings& settings, const CondensableQp& qp)
      : solver_(SolverSettings(settings)), nlp_(qp) {
    solver_.SetOption("min_refinement_steps", std::to_string(settings.min_refinement_steps));
  }

  SolveOutcome Solve(const QpPoint& start, bool warm, QpPoint* solution) noexcept {
    nlp_.Prepare(&start, solution);
    return solver_.Solve(&nlp_, warm);
  }

  bool SetOption(std::string_view name, std::string_view value) {
    return solver_.SetOption(name, value);
  }

 private:
  detail::IpoptSolver solver_;
  QpNlp nlp_;
};

IpoptQpBackend::IpoptQpBackend(const IpoptQpSettings& settings, const CondensableQp& qp)
    : impl_(std::make_unique<Impl>(settings, qp)) {}

IpoptQpBackend::~IpoptQpBackend() = default;

SolveOutcome IpoptQpBackend::Solve(const QpPoint& start, bool warm, QpPoint* solution) noexcept {
  return impl_->Solve(start, warm, solution);
}

bool IpoptQpBackend::SetOption(std::string_view name, std::string_view value) {
  return impl_->SetOption(name, value);
}

}  // namespace dgap::mpc
