// SPDX-License-Identifier: MIT
// The only file that includes Ipopt. A TNLP that forwards to MpcQp's flat arrays, and one
// IpoptApplication configured for a convex QP.
#include <IpIpoptApplication.hpp>
#include <IpIpoptData.hpp>
#include <IpTNLP.hpp>
#include <IpUtils.hpp>
#include <algorithm>
#include <charconv>
#include <stdexcept>
#include <string>

#include "dgap/mpc/ipopt_qp_backend.hpp"

namespace dgap::mpc {
namespace {

using Ipopt::Index;
using Ipopt::Number;

/*----------------------------------- TNLP ------------------------------------------------*/

// Callbacks copy from/to buffers sized at construction: nothing allocates per evaluation.
class QpTnlp final : public Ipopt::TNLP {
 public:
  explicit QpTnlp(const MpcQp* qp) : qp_(qp) {}

  // Points the next solve at its starting point and output buffer.
  void Prepare(const QpPoint* start, QpPoint* solution) {
    start_ = start;
    solution_ = solution;
    iterations_ = 0;
    finalized_ = false;
  }
  int iterations() const { return iterations_; }
  bool finalized() const { return finalized_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = qp_->num_variables();
    m = qp_->num_constraints();
    nnz_jac_g = static_cast<Index>(qp_->jac_values().size());
    nnz_h_lag = static_cast<Index>(qp_->hess_values().size());
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    std::copy_n(qp_->z_lower().data(), n, x_l);
    std::copy_n(qp_->z_upper().data(), n, x_u);
    std::copy_n(qp_->g_lower().data(), m, g_l);
    std::copy_n(qp_->g_upper().data(), m, g_u);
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

  bool eval_f(Index /*n*/, const Number* x, bool /*new_x*/, Number& obj_value) override {
    obj_value = qp_->Objective(x);
    return true;
  }

  bool eval_grad_f(Index /*n*/, const Number* x, bool /*new_x*/, Number* grad_f) override {
    qp_->Gradient(x, grad_f);
    return true;
  }

  bool eval_g(Index /*n*/, const Number* x, bool /*new_x*/, Index /*m*/, Number* g) override {
    qp_->Constraints(x, g);
    return true;
  }

  bool eval_jac_g(Index /*n*/, const Number* /*x*/, bool /*new_x*/, Index /*m*/, Index nele_jac,
                  Index* iRow, Index* jCol, Number* values) override {
    if (values == nullptr) {
      std::copy_n(qp_->jac_rows().data(), nele_jac, iRow);
      std::copy_n(qp_->jac_cols().data(), nele_jac, jCol);
    } else {
      std::copy_n(qp_->jac_values().data(), nele_jac, values);
    }
    return true;
  }

  bool eval_h(Index /*n*/, const Number* /*x*/, bool /*new_x*/, Number obj_factor, Index /*m*/,
              const Number* /*lambda*/, bool /*new_lambda*/, Index nele_hess, Index* iRow,
              Index* jCol, Number* values) override {
    const auto index = qp_->hess_indices();
    if (values == nullptr) {
      std::copy_n(index.data(), nele_hess, iRow);
      std::copy_n(index.data(), nele_hess, jCol);
    } else {
      const auto h = qp_->hess_values();
      for (Index i = 0; i < nele_hess; ++i) values[i] = obj_factor * h[i];
    }
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode /*mode*/, Index iter, Number /*obj_value*/,
                             Number /*inf_pr*/, Number /*inf_du*/, Number /*mu*/, Number /*d_norm*/,
                             Number /*regularization_size*/, Number /*alpha_du*/,
                             Number /*alpha_pr*/, Index /*ls_trials*/,
                             const Ipopt::IpoptData* /*ip_data*/,
                             Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) override {
    iterations_ = iter;
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn /*status*/, Index n, const Number* x,
                         const Number* z_L, const Number* z_U, Index m, const Number* /*g*/,
                         const Number* lambda, Number obj_value,
                         const Ipopt::IpoptData* /*ip_data*/,
                         Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) override {
    std::copy_n(x, n, solution_->z.data());
    std::copy_n(z_L, n, solution_->z_lower.data());
    std::copy_n(z_U, n, solution_->z_upper.data());
    std::copy_n(lambda, m, solution_->lambda.data());
    solution_->objective = obj_value;
    finalized_ = true;
  }

 private:
  const MpcQp* qp_;
  const QpPoint* start_{nullptr};
  QpPoint* solution_{nullptr};
  int iterations_{0};
  bool finalized_{false};
};

QpSolveStatus FromIpopt(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return QpSolveStatus::kSolved;
    case Ipopt::Solved_To_Acceptable_Level:
      return QpSolveStatus::kAcceptable;
    case Ipopt::Maximum_Iterations_Exceeded:
      return QpSolveStatus::kMaxIter;
    case Ipopt::Maximum_CpuTime_Exceeded:
      return QpSolveStatus::kCpuTime;
    // For a convex QP, a failed restoration phase means no feasible point was found.
    case Ipopt::Infeasible_Problem_Detected:
    case Ipopt::Restoration_Failed:
      return QpSolveStatus::kInfeasible;
    default:
      return QpSolveStatus::kFailed;
  }
}

}  // namespace

/*----------------------------------- backend ---------------------------------------------*/

class IpoptQpBackend::Impl {
 public:
  Impl(const MpcConfig& config, const MpcQp* qp)
      : app_(new Ipopt::IpoptApplication()),
        tnlp_(new QpTnlp(qp)),
        max_cpu_time_(config.max_cpu_time) {
    Ipopt::OptionsList& o = *app_->Options();
    o.SetIntegerValue("print_level", 0);
    o.SetStringValue("sb", "yes");
    o.SetStringValue("hessian_constant", "yes");
    o.SetStringValue("jac_c_constant", "yes");
    o.SetStringValue("jac_d_constant", "yes");
    o.SetNumericValue("tol", config.tol);
    o.SetIntegerValue("max_iter", config.max_iter);
    o.SetNumericValue("max_cpu_time", config.max_cpu_time);
    // Tuned with bench/mpc_bench.cpp (iterations and CPU time per solve on its replay):
    // monotone μ beats adaptive (same iterations, cheaper ones); MUMPS by default reserves
    // 1000 % extra workspace, which it mallocs and page-faults afresh every factorisation —
    // 5 % cuts CPU time per solve by a third (Ipopt raises it itself if MUMPS runs short);
    // MUMPS' scaling/permutation buy nothing on this well-scaled KKT system.
    o.SetStringValue("mu_strategy", "monotone");
    o.SetIntegerValue("mumps_mem_percent", 5);
    o.SetIntegerValue("mumps_permuting_scaling", 0);
    o.SetIntegerValue("mumps_scaling", 0);
    // MUMPS dominates the solve (≈ 85 % of instructions), at a near-fixed cost per call: one
    // back-solve costs a third of a factorisation on this 300-row KKT system. By default
    // Ipopt always does one refinement solve per step; with 0 it still computes the residual
    // and refines only if that is above residual_ratio_max, which a direct solve of this
    // system never is. Same iteration counts on the replay, ≈ 20 % fewer instructions.
    o.SetIntegerValue("min_refinement_steps", 0);
    o.SetNumericValue("warm_start_bound_push", 1e-6);
    o.SetNumericValue("warm_start_bound_frac", 1e-6);
    o.SetNumericValue("warm_start_slack_bound_push", 1e-6);
    o.SetNumericValue("warm_start_slack_bound_frac", 1e-6);
    o.SetNumericValue("warm_start_mult_bound_push", 1e-6);
    // "" skips reading an ipopt.opt from the working directory.
    if (app_->Initialize("") != Ipopt::Solve_Succeeded) {
      throw std::runtime_error("Ipopt failed to initialise");
    }
  }

  QpSolveOutcome Solve(const QpPoint& start, bool warm, QpPoint* solution) {
    Ipopt::OptionsList& o = *app_->Options();
    o.SetStringValue("warm_start_init_point", warm ? "yes" : "no");
    o.SetNumericValue("mu_init", warm ? warm_mu_init_ : cold_mu_init_);
    tnlp_->Prepare(&start, solution);
    Ipopt::ApplicationReturnStatus status;
    if (have_run_) {
      // ReOptimizeTNLP keeps the TNLPAdapter and the algorithm objects. Re-initialising the
      // algorithm drops Ipopt 3.11's cached constant Jacobians, so they are still re-read
      // once per solve (the barrier and cone normals change between solves; a test pins this
      // down). It does not restart the clock of max_cpu_time: Ipopt 3.11 measures from the
      // first solve of the IpoptData it keeps, so the budget is re-based on the time spent.
      // warm_start_same_structure would also skip re-reading the sparsity and MUMPS' setup,
      // but saves under 1 % and freezes the NLP scaling at the first solve's.
      const double spent = Ipopt::CpuTime() - app_->IpoptDataObject()->cpu_time_start();
      o.SetNumericValue("max_cpu_time", spent + max_cpu_time_);
      status = app_->ReOptimizeTNLP(tnlp_);
    } else {
      status = app_->OptimizeTNLP(tnlp_);
      have_run_ = tnlp_->finalized();  // ReOptimizeTNLP needs a solve that got to an iterate
    }
    QpSolveOutcome outcome;
    outcome.status = tnlp_->finalized() ? FromIpopt(status) : QpSolveStatus::kFailed;
    outcome.iterations = tnlp_->iterations();
    return outcome;
  }

  bool SetOption(std::string_view name, std::string_view value) {
    const std::string key(name);
    const std::string text(value);
    if (key == "mu_init") return ParseDouble(text, &cold_mu_init_);
    if (key == "warm_mu_init") return ParseDouble(text, &warm_mu_init_);
    if (key == "max_cpu_time") {
      return ParseDouble(text, &max_cpu_time_) &&
             app_->Options()->SetNumericValue(key, max_cpu_time_);
    }
    Ipopt::OptionsList& o = *app_->Options();
    int as_int = 0;
    const auto [int_end, int_error] =
        std::from_chars(text.data(), text.data() + text.size(), as_int);
    if (int_error == std::errc() && int_end == text.data() + text.size() &&
        o.SetIntegerValue(key, as_int)) {
      return true;
    }
    double as_double = 0.0;
    if (ParseDouble(text, &as_double)) return o.SetNumericValue(key, as_double);
    return o.SetStringValue(key, text);
  }

 private:
  static bool ParseDouble(const std::string& text, double* out) {
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *out);
    return error == std::errc() && end == text.data() + text.size();
  }

  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  Ipopt::SmartPtr<QpTnlp> tnlp_;
  double cold_mu_init_{0.1};  ///< Ipopt's default barrier parameter for a cold start
  // Small: the shifted solution is already near-central. 1e-5 rather than smaller: fewer
  // iterations on the bench replay (4.16 vs 4.43 at 1e-6; 1e-7 and 1e-4 both need more).
  double warm_mu_init_{1e-5};
  double max_cpu_time_;   ///< budget per solve [s]; see Solve() for the re-basing
  bool have_run_{false};  ///< a solve has run: ReOptimizeTNLP from now on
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
