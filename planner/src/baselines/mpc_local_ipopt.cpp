// SPDX-License-Identifier: MIT
// The MPC local planner's Ipopt adapter: a TNLP over MpcLocalQp's flat arrays and one
// IpoptApplication configured for a convex QP. The only file of the MPC that includes Ipopt.
#include "mpc_local_ipopt.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <charconv>
#include <exception>
#include <stdexcept>
#include <string>

namespace dgap::baselines {
namespace {

using Ipopt::Index;
using Ipopt::Number;

class QpTnlp final : public Ipopt::TNLP {
 public:
  explicit QpTnlp(const MpcLocalQp* qp) : qp_(qp) {}

  void Prepare(const QpIterate* start, QpIterate* solution) {
    start_ = start;
    solution_ = solution;
    iterations_ = 0;
    finalized_ = false;
  }
  int iterations() const { return iterations_; }
  bool finalized() const { return finalized_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = qp_->num_variables;
    m = qp_->num_constraints;
    nnz_jac_g = static_cast<Index>(qp_->jac_values.size());
    nnz_h_lag = n;  // diagonal
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    std::copy_n(qp_->z_lower.data(), n, x_l);
    std::copy_n(qp_->z_upper.data(), n, x_u);
    std::copy_n(qp_->g_lower.data(), m, g_l);
    std::copy_n(qp_->g_upper.data(), m, g_u);
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                          Index m, bool init_lambda, Number* lambda) override {
    if (init_x) std::copy_n(start_->z.data(), n, x);
    if (init_z) {
      std::copy_n(start_->z_lower.data(), n, z_L);
      std::copy_n(start_->z_upper.data(), n, z_U);
    }
    if (init_lambda) std::copy_n(start_->lambda.data(), m, lambda);
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj_value) override {
    obj_value = qp_->Objective(x);
    return true;
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* grad_f) override {
    qp_->Gradient(x, grad_f);
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    qp_->Constraints(x, g);
    return true;
  }

  bool eval_jac_g(Index, const Number*, bool, Index, Index nele_jac, Index* iRow, Index* jCol,
                  Number* values) override {
    if (values == nullptr) {
      std::copy_n(qp_->jac_rows.data(), nele_jac, iRow);
      std::copy_n(qp_->jac_cols.data(), nele_jac, jCol);
    } else {
      std::copy_n(qp_->jac_values.data(), nele_jac, values);
    }
    return true;
  }

  bool eval_h(Index n, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* iRow, Index* jCol, Number* values) override {
    if (values == nullptr) {
      for (Index i = 0; i < n; ++i) iRow[i] = jCol[i] = i;
    } else {
      for (Index i = 0; i < n; ++i) values[i] = obj_factor * qp_->hess_diag[i];
    }
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number*, const Number* lambda,
                         Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    std::copy_n(x, n, solution_->z.data());
    std::copy_n(z_L, n, solution_->z_lower.data());
    std::copy_n(z_U, n, solution_->z_upper.data());
    std::copy_n(lambda, m, solution_->lambda.data());
    solution_->objective = obj_value;
    finalized_ = true;
  }

 private:
  const MpcLocalQp* qp_;
  const QpIterate* start_{nullptr};
  QpIterate* solution_{nullptr};
  int iterations_{0};
  bool finalized_{false};
};

SolveStatus FromIpopt(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return SolveStatus::kSolved;
    case Ipopt::Solved_To_Acceptable_Level:
      return SolveStatus::kAcceptable;
    case Ipopt::Maximum_Iterations_Exceeded:
      return SolveStatus::kMaxIter;
    case Ipopt::Maximum_CpuTime_Exceeded:
      return SolveStatus::kCpuTime;
    // For a convex QP a failed restoration phase means no feasible point was found.
    case Ipopt::Infeasible_Problem_Detected:
    case Ipopt::Restoration_Failed:
      return SolveStatus::kInfeasible;
    default:
      return SolveStatus::kFailed;
  }
}

bool ParseDouble(const std::string& text, double* out) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return error == std::errc() && end == text.data() + text.size();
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
  Impl(const MpcLocalConfig& config, const MpcLocalQp* qp)
      : app_(new Ipopt::IpoptApplication()), tnlp_(new QpTnlp(qp)) {
    Ipopt::OptionsList& o = *app_->Options();
    o.SetIntegerValue("print_level", 0);
    o.SetStringValue("sb", "yes");
    o.SetStringValue("hessian_constant", "yes");
    o.SetStringValue("jac_c_constant", "yes");
    o.SetStringValue("jac_d_constant", "yes");
    o.SetNumericValue("tol", config.tol);
    o.SetIntegerValue("max_iter", config.max_iter);
    o.SetNumericValue("max_cpu_time", config.max_cpu_time);
    // Same choices as the dynamic gap MPC (see mpc/ipopt_nlp.cpp): monotone μ, small MUMPS
    // workspace, no MUMPS scaling, tiny warm-start pushes.
    o.SetStringValue("mu_strategy", "monotone");
    o.SetIntegerValue("mumps_mem_percent", 5);
    o.SetIntegerValue("mumps_permuting_scaling", 0);
    o.SetIntegerValue("mumps_scaling", 0);
    o.SetNumericValue("warm_start_bound_push", 1e-6);
    o.SetNumericValue("warm_start_bound_frac", 1e-6);
    o.SetNumericValue("warm_start_slack_bound_push", 1e-6);
    o.SetNumericValue("warm_start_slack_bound_frac", 1e-6);
    o.SetNumericValue("warm_start_mult_bound_push", 1e-6);
    if (app_->Initialize("") != Ipopt::Solve_Succeeded) {  // "": no ipopt.opt file
      throw std::runtime_error("Ipopt failed to initialise");
    }
  }

  BackendOutcome Solve(const QpIterate& start, bool warm, QpIterate* solution) noexcept {
    BackendOutcome outcome;
    try {
      Ipopt::OptionsList& o = *app_->Options();
      o.SetStringValue("warm_start_init_point", warm ? "yes" : "no");
      // Warm μ measured with bench/classic_bench.cpp: 1e-4 needs fewer iterations than
      // 1e-6 (the shifted point is not central once pedestrians move the half-planes).
      o.SetNumericValue("mu_init", warm ? 1e-4 : 0.1);
      tnlp_->Prepare(&start, solution);
      // A fresh TNLPAdapter per call, so the constant Jacobian is re-read every solve (the
      // obstacle half-planes change between solves).
      const Ipopt::ApplicationReturnStatus status = app_->OptimizeTNLP(tnlp_);
      outcome.status = tnlp_->finalized() ? FromIpopt(status) : SolveStatus::kFailed;
      outcome.iterations = tnlp_->iterations();
    } catch (const std::exception&) {
      outcome.status = SolveStatus::kFailed;  // e.g. bad_alloc inside Ipopt or MUMPS
    }
    return outcome;
  }

  bool SetOption(std::string_view name, std::string_view value) {
    const std::string key(name), text(value);
    Ipopt::OptionsList& o = *app_->Options();
    int as_int = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), as_int);
    if (error == std::errc() && end == text.data() + text.size() &&
        o.SetIntegerValue(key, as_int)) {
      return true;
    }
    double as_double = 0.0;
    if (ParseDouble(text, &as_double)) return o.SetNumericValue(key, as_double);
    return o.SetStringValue(key, text);
  }

 private:
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  Ipopt::SmartPtr<QpTnlp> tnlp_;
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
