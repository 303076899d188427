// SPDX-License-Identifier: MIT
// The TEB planner's Ipopt adapter: a TNLP forwarding to TebProblem, one IpoptApplication.
// The only file of the TEB that includes Ipopt.
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <charconv>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>

#include "teb_problem.hpp"

namespace dgap::baselines {
namespace {

using Ipopt::Index;
using Ipopt::Number;

class TebTnlp final : public Ipopt::TNLP {
 public:
  explicit TebTnlp(TebProblem* problem) : problem_(problem) {}

  void Prepare() {
    iterations_ = 0;
    finalized_ = false;
    objective_ = 0.0;
  }
  int iterations() const { return iterations_; }
  bool finalized() const { return finalized_; }
  double objective() const { return objective_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = problem_->num_variables();
    m = problem_->num_constraints();
    nnz_jac_g = problem_->num_jacobian_entries();
    nnz_h_lag = problem_->num_hessian_entries();
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    problem_->Bounds(x_l, x_u, g_l, g_u);
    return true;
  }

  bool get_starting_point(Index, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (init_z || init_lambda) return false;  // primal warm start only
    if (init_x) problem_->Pack(x);
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj_value) override {
    obj_value = problem_->Objective(x);
    return std::isfinite(obj_value);
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* grad_f) override {
    problem_->Gradient(x, grad_f);
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    problem_->Constraints(x, g);
    return true;
  }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    if (values == nullptr) {
      problem_->JacobianStructure(iRow, jCol);
    } else {
      problem_->JacobianValues(values);
    }
    return true;
  }
  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* iRow, Index* jCol, Number* values) override {
    if (values == nullptr) {
      problem_->HessianStructure(iRow, jCol);
    } else {
      problem_->HessianValues(x, obj_factor, values);
    }
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj_value,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    for (Index i = 0; i < n; ++i) {
      if (!std::isfinite(x[i])) return;  // leave the band as it was; not finalized
    }
    problem_->Unpack(x);
    objective_ = obj_value;
    finalized_ = true;
  }

 private:
  TebProblem* problem_;
  int iterations_{0};
  bool finalized_{false};
  double objective_{0.0};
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

class TebIpopt::Impl {
 public:
  Impl(const TebConfig& config, TebProblem* problem)
      : app_(new Ipopt::IpoptApplication()), tnlp_(new TebTnlp(problem)) {
    Ipopt::OptionsList& o = *app_->Options();
    o.SetIntegerValue("print_level", 0);
    o.SetStringValue("sb", "yes");
    // Velocity rows are linear; the objective's Hessian changes with the iterate.
    o.SetStringValue("jac_c_constant", "yes");
    o.SetStringValue("jac_d_constant", "yes");
    o.SetNumericValue("tol", config.tol);
    o.SetIntegerValue("max_iter", config.no_inner_iterations);
    o.SetNumericValue("max_cpu_time", config.max_cpu_time);
    // The start is the previous band: close to optimal, so start with a small barrier.
    o.SetStringValue("mu_strategy", "monotone");
    o.SetNumericValue("mu_init", 1e-3);
    o.SetNumericValue("bound_push", 1e-4);
    o.SetNumericValue("bound_frac", 1e-4);
    o.SetIntegerValue("mumps_mem_percent", 5);
    o.SetIntegerValue("mumps_permuting_scaling", 0);
    o.SetIntegerValue("mumps_scaling", 0);
    if (app_->Initialize("") != Ipopt::Solve_Succeeded) {  // "": no ipopt.opt file
      throw std::runtime_error("Ipopt failed to initialise");
    }
  }

  TebSolveOutcome Solve() noexcept {
    TebSolveOutcome outcome;
    try {
      tnlp_->Prepare();
      // A fresh TNLPAdapter per call: the band's size changes between solves.
      const Ipopt::ApplicationReturnStatus status = app_->OptimizeTNLP(tnlp_);
      outcome.status = tnlp_->finalized() ? FromIpopt(status) : SolveStatus::kFailed;
      outcome.iterations = tnlp_->iterations();
      outcome.objective = tnlp_->objective();
    } catch (const std::exception&) {
      outcome.status = SolveStatus::kFailed;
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
  Ipopt::SmartPtr<TebTnlp> tnlp_;
};

TebIpopt::TebIpopt(const TebConfig& config, TebProblem* problem)
    : impl_(std::make_unique<Impl>(config, problem)) {}
TebIpopt::~TebIpopt() = default;
TebSolveOutcome TebIpopt::Solve() noexcept { return impl_->Solve(); }
bool TebIpopt::SetOption(std::string_view name, std::string_view value) {
  return impl_->SetOption(name, value);
}

}  // namespace dgap::baselines
