// SPDX-License-Identifier: MIT
// The only file of the planner library that includes Ipopt: a TNLP forwarding to an
// NlpProblem, and one IpoptApplication per IpoptSolver.
#include "ipopt_solver.hpp"

#include <IpIpoptApplication.hpp>
#include <IpIpoptData.hpp>
#include <IpTNLP.hpp>
#include <IpUtils.hpp>
#include <charconv>
#include <exception>
#include <stdexcept>
#include <string>

namespace dgap::detail {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// Forwards every callback to the problem of the current solve; nothing allocates here.
class ProblemTnlp final : public Ipopt::TNLP {
 public:
  void Prepare(NlpProblem* problem) {
    problem_ = problem;
    iterations_ = 0;
    finalized_ = false;
  }
  int iterations() const { return iterations_; }
  bool finalized() const { return finalized_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    const NlpProblem::Sizes sizes = problem_->sizes();
    n = sizes.variables;
    m = sizes.constraints;
    nnz_jac_g = sizes.jacobian_entries;
    nnz_h_lag = sizes.hessian_entries;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index /*n*/, Number* x_l, Number* x_u, Index /*m*/, Number* g_l,
                       Number* g_u) override {
    problem_->Bounds(x_l, x_u, g_l, g_u);
    return true;
  }

  bool get_starting_point(Index /*n*/, bool init_x, Number* x, bool init_z, Number* z_L,
                          Number* z_U, Index /*m*/, bool init_lambda, Number* lambda) override {
    if (init_x) problem_->StartPrimal(x);
    if (init_z || init_lambda) return problem_->StartDual(z_L, z_U, lambda);
    return true;
  }

  bool eval_f(Index /*n*/, const Number* x, bool /*new_x*/, Number& obj_value) override {
    return problem_->Objective(x, &obj_value);
  }
  bool eval_grad_f(Index /*n*/, const Number* x, bool /*new_x*/, Number* grad_f) override {
    problem_->Gradient(x, grad_f);
    return true;
  }
  bool eval_g(Index /*n*/, const Number* x, bool /*new_x*/, Index /*m*/, Number* g) override {
    problem_->Constraints(x, g);
    return true;
  }
  bool eval_jac_g(Index /*n*/, const Number* x, bool /*new_x*/, Index /*m*/, Index /*nele_jac*/,
                  Index* iRow, Index* jCol, Number* values) override {
    if (values == nullptr) {
      problem_->JacobianStructure(iRow, jCol);
    } else {
      problem_->JacobianValues(x, values);
    }
    return true;
  }
  bool eval_h(Index /*n*/, const Number* x, bool /*new_x*/, Number obj_factor, Index /*m*/,
              const Number* lambda, bool /*new_lambda*/, Index /*nele_hess*/, Index* iRow,
              Index* jCol, Number* values) override {
    if (values == nullptr) {
      problem_->HessianStructure(iRow, jCol);
    } else {
      problem_->HessianValues(x, obj_factor, lambda, values);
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

  void finalize_solution(Ipopt::SolverReturn /*status*/, Index /*n*/, const Number* x,
                         const Number* z_L, const Number* z_U, Index /*m*/, const Number* /*g*/,
                         const Number* lambda, Number obj_value,
                         const Ipopt::IpoptData* /*ip_data*/,
                         Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) override {
    finalized_ = problem_->Finalize(x, z_L, z_U, lambda, obj_value);
  }

 private:
  NlpProblem* problem_{nullptr};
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
    // For the convex QPs a failed restoration phase means no feasible point was found.
    case Ipopt::Infeasible_Problem_Detected:
    case Ipopt::Restoration_Failed:
      return SolveStatus::kInfeasible;
    default:
      return SolveStatus::kFailed;
  }
}

bool ParseWhole(const std::string& text, double* out) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return error == std::errc() && end == text.data() + text.size();
}

bool ParseWhole(const std::string& text, int* out) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return error == std::errc() && end == text.data() + text.size();
}

}  // namespace

class IpoptSolver::Impl {
 public:
  explicit Impl(const IpoptSettings& settings)
      : app_(new Ipopt::IpoptApplication()), tnlp_(new ProblemTnlp()), settings_(settings) {
    Ipopt::OptionsList& o = *app_->Options();
    o.SetIntegerValue("print_level", 0);
    o.SetStringValue("sb", "yes");
    if (settings.constant_hessian) o.SetStringValue("hessian_constant", "yes");
    o.SetStringValue("jac_c_constant", "yes");
    o.SetStringValue("jac_d_constant", "yes");
    o.SetNumericValue("tol", settings.tol);
    o.SetIntegerValue("max_iter", settings.max_iter);
    o.SetNumericValue("max_cpu_time", settings.max_cpu_time);
    // Tuned with bench/mpc_bench.cpp on the MPC's QP and kept for every planner: monotone μ
    // beats adaptive (same iterations, cheaper ones); MUMPS by default reserves 1000 % extra
    // workspace, which it mallocs and page-faults afresh every factorisation — 5 % cuts CPU
    // time per solve by a third (Ipopt raises it itself if MUMPS runs short); MUMPS'
    // scaling/permutation buy nothing on these well-scaled KKT systems.
    o.SetStringValue("mu_strategy", "monotone");
    o.SetIntegerValue("mumps_mem_percent", 5);
    o.SetIntegerValue("mumps_permuting_scaling", 0);
    o.SetIntegerValue("mumps_scaling", 0);
    // A warm start is the previous solution shifted: keep it where it is.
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

  SolveOutcome Solve(NlpProblem* problem, bool warm) noexcept {
    SolveOutcome outcome;
    try {
      Ipopt::OptionsList& o = *app_->Options();
      o.SetStringValue("warm_start_init_point", warm ? "yes" : "no");
      o.SetNumericValue("mu_init", warm ? settings_.warm_mu_init : settings_.cold_mu_init);
      tnlp_->Prepare(problem);
      Ipopt::ApplicationReturnStatus status;
      if (have_run_) {
        // ReOptimizeTNLP keeps the TNLPAdapter and the algorithm objects. Re-initialising
        // the algorithm drops Ipopt 3.11's cached constant Jacobians, so they are still
        // re-read once per solve (a test of the MPC pins this down). It does not restart the
        // clock of max_cpu_time: Ipopt 3.11 measures from the first solve of the IpoptData
        // it keeps, so the budget is re-based on the time spent.
        const double spent = Ipopt::CpuTime() - app_->IpoptDataObject()->cpu_time_start();
        o.SetNumericValue("max_cpu_time", spent + settings_.max_cpu_time);
        status = app_->ReOptimizeTNLP(tnlp_);
      } else {
        // A fresh TNLPAdapter: structure and size are read anew.
        status = app_->OptimizeTNLP(tnlp_);
        // ReOptimizeTNLP needs a solve that got to an iterate.
        have_run_ = settings_.reoptimize && tnlp_->finalized();
      }
      outcome.status = tnlp_->finalized() ? FromIpopt(status) : SolveStatus::kFailed;
      outcome.iterations = tnlp_->iterations();
    } catch (const std::exception&) {
      outcome.status = SolveStatus::kFailed;  // e.g. bad_alloc inside Ipopt or MUMPS
    }
    return outcome;
  }

  bool SetOption(std::string_view name, std::string_view value) {
    const std::string key(name);
    const std::string text(value);
    if (key == "mu_init") return ParseWhole(text, &settings_.cold_mu_init);
    if (key == "warm_mu_init") return ParseWhole(text, &settings_.warm_mu_init);
    Ipopt::OptionsList& o = *app_->Options();
    if (key == "max_cpu_time") {
      return ParseWhole(text, &settings_.max_cpu_time) &&
             o.SetNumericValue(key, settings_.max_cpu_time);
    }
    int as_int = 0;
    if (ParseWhole(text, &as_int) && o.SetIntegerValue(key, as_int)) return true;
    double as_double = 0.0;
    if (ParseWhole(text, &as_double)) return o.SetNumericValue(key, as_double);
    return o.SetStringValue(key, text);
  }

 private:
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  Ipopt::SmartPtr<ProblemTnlp> tnlp_;
  IpoptSettings settings_;
  bool have_run_{false};  ///< with `reoptimize`: ReOptimizeTNLP from now on
};

IpoptSolver::IpoptSolver(const IpoptSettings& settings) : impl_(std::make_unique<Impl>(settings)) {}

IpoptSolver::~IpoptSolver() = default;

SolveOutcome IpoptSolver::Solve(NlpProblem* problem, bool warm) noexcept {
  return impl_->Solve(problem, warm);
}

bool IpoptSolver::SetOption(std::string_view name, std::string_view value) {
  return impl_->SetOption(name, value);
}

}  // namespace dgap::detail
