// SPDX-License-Identifier: MIT
// MpcQp on the planners' shared IpoptSolver, as a QpNlp over its flat arrays.
#include "dgap/mpc/ipopt_qp_backend.hpp"

#include "../ipopt_solver.hpp"
#include "../qp_nlp.hpp"

namespace dgap::mpc {
namespace {

detail::QpArrays ArraysOf(const MpcQp& qp) {
  return {.variables = qp.num_variables(),
          .constraints = qp.num_constraints(),
          .hess_index = qp.hess_indices(),
          .hess_values = qp.hess_values(),
          .jac_rows = qp.jac_rows(),
          .jac_cols = qp.jac_cols(),
          .jac_values = qp.jac_values(),
          .z_lower = qp.z_lower(),
          .z_upper = qp.z_upper(),
          .g_lower = qp.g_lower(),
          .g_upper = qp.g_upper()};
}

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
  Impl(const MpcConfig& config, const MpcQp* qp) : solver_(Settings(config)), nlp_(qp, ArraysOf) {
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
  detail::QpNlp<MpcQp, QpPoint> nlp_;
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
