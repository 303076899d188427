// SPDX-License-Identifier: MIT
// MpcQp as an NlpProblem for the planners' shared IpoptSolver: callbacks copy from/to the
// QP's flat arrays and buffers sized at construction, so nothing allocates per evaluation.
#include "dgap/mpc/ipopt_qp_backend.hpp"

#include <algorithm>

#include "../ipopt_solver.hpp"

namespace dgap::mpc {
namespace {

class MpcQpNlp final : public detail::NlpProblem {
 public:
  explicit MpcQpNlp(const MpcQp* qp) : qp_(qp) {}

  // Points the next solve at its starting point and output buffer.
  void Prepare(const QpPoint* start, QpPoint* solution) {
    start_ = start;
    solution_ = solution;
  }

  Sizes sizes() const override {
    return {.variables = qp_->num_variables(),
            .constraints = qp_->num_constraints(),
            .jacobian_entries = static_cast<int>(qp_->jac_values().size()),
            .hessian_entries = static_cast<int>(qp_->hess_values().size())};
  }
  void Bounds(double* x_l, double* x_u, double* g_l, double* g_u) const override {
    std::copy(qp_->z_lower().begin(), qp_->z_lower().end(), x_l);
    std::copy(qp_->z_upper().begin(), qp_->z_upper().end(), x_u);
    std::copy(qp_->g_lower().begin(), qp_->g_lower().end(), g_l);
    std::copy(qp_->g_upper().begin(), qp_->g_upper().end(), g_u);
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
    std::copy(qp_->jac_rows().begin(), qp_->jac_rows().end(), rows);
    std::copy(qp_->jac_cols().begin(), qp_->jac_cols().end(), cols);
  }
  void JacobianValues(const double* /*x*/, double* values) const override {
    std::copy(qp_->jac_values().begin(), qp_->jac_values().end(), values);
  }
  void HessianStructure(int* rows, int* cols) const override {  // diagonal
    std::copy(qp_->hess_indices().begin(), qp_->hess_indices().end(), rows);
    std::copy(qp_->hess_indices().begin(), qp_->hess_indices().end(), cols);
  }
  void HessianValues(const double* /*x*/, double obj_factor, const double* /*lambda*/,
                     double* values) const override {
    const auto h = qp_->hess_values();
    for (std::size_t i = 0; i < h.size(); ++i) values[i] = obj_factor * h[i];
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
  const MpcQp* qp_;
  const QpPoint* start_{nullptr};
  QpPoint* solution_{nullptr};
};

detail::IpoptSettings Settings(const MpcConfig& config) {
  detail::IpoptSettings s;
  s.tol = config.tol;
  s.max_iter = config.max_iter;
  s.max_cpu_time = config.max_cpu_time;
  s.constant_hessian = true;
  // Small: the shifted solution is already near-central. 1e-5 rather than smaller: fewer
  // iterations on the bench replay (4.16 vs 4.43 at 1e-6; 1e-7 and 1e-4 both need more).
  s.warm_mu_init = 1e-5;
  // The QP's structure is fixed (MpcQp), so Ipopt's problem adapter is kept between solves.
  // warm_start_same_structure would also skip re-reading the sparsity and MUMPS' setup, but
  // saves under 1 % and freezes the NLP scaling at the first solve's.
  s.reoptimize = true;
  return s;
}

}  // namespace

class IpoptQpBackend::Impl {
 public:
  Impl(const MpcConfig& config, const MpcQp* qp) : solver_(Settings(config)), nlp_(qp) {
    // MUMPS dominates the solve (≈ 85 % of instructions), at a near-fixed cost per call: one
    // back-solve costs a third of a factorisation on this 300-row KKT system. By default
    // Ipopt always does one refinement solve per step; with 0 it still computes the residual
    // and refines only if that is above residual_ratio_max, which a direct solve of this
    // system never is. Same iteration counts on the replay, ≈ 20 % fewer instructions.
    solver_.SetOption("min_refinement_steps", "0");
  }

  QpSolveOutcome Solve(const QpPoint& start, bool warm, QpPoint* solution) {
    nlp_.Prepare(&start, solution);
    const detail::NlpOutcome outcome = solver_.Solve(&nlp_, warm);
    return {.status = detail::ToStatus<QpSolveStatus>(outcome.status),
            .iterations = outcome.iterations};
  }

  bool SetOption(std::string_view name, std::string_view value) {
    return solver_.SetOption(name, value);
  }

 private:
  detail::IpoptSolver solver_;
  MpcQpNlp nlp_;
};

IpoptQpBackend::IpoptQpBackend(const MpcConfig& config, const MpcQp* qp)
    : impl_(std::make_unique<Impl>(config, qp)) {}

IpoptQpBackend::~IpoptQpBackend() = default;

QpSolveOutcome IpoptQpBackend::Solve(const QpPoint& start, bool warm, QpPoint* solution) {
  return impl_->Solve(start, warm, solution);
}

bool IpoptQpBackend::SetOption(std::string_view name, std::string_view value) {
  return impl_->SetOption(name, value);
}

}  // namespace dgap::mpc
