// SPDX-License-Identifier: MIT
#pragma once

// A convex QP with a diagonal Hessian, held in flat sparse arrays (the shape both MPCs build),
// as an NlpProblem for IpoptSolver. Private to the planner library.

#include <algorithm>
#include <span>

#include "ipopt_solver.hpp"

namespace dgap::detail {

/// Views of a QP's arrays, valid while the QP is not resized.
struct QpArrays {
  int variables{0};
  int constraints{0};
  std::span<const int> hess_index;      ///< variables with a Hessian diagonal entry
  std::span<const double> hess_values;  ///< the entries, aligned with hess_index
  std::span<const int> jac_rows, jac_cols;
  std::span<const double> jac_values;
  std::span<const double> z_lower, z_upper, g_lower, g_upper;
};

/// `Qp` provides Objective(z), Gradient(z, grad) and Constraints(z, g); `arrays` maps it to
/// its QpArrays. `Point` has Eigen vectors z, z_lower, z_upper, lambda and a double objective.
/// Callbacks copy between buffers sized at construction: nothing allocates per evaluation.
template <class Qp, class Point>
class QpNlp final : public NlpProblem {
 public:
  using ArraysOf = QpArrays (*)(const Qp&);
  QpNlp(const Qp* qp, ArraysOf arrays) : qp_(qp), arrays_(arrays) {}

  /// Points the next solve at its starting point and output buffer.
  void Prepare(const Point* start, Point* solution) {
    start_ = start;
    solution_ = solution;
  }

  Sizes sizes() const override {
    const QpArrays a = arrays_(*qp_);
    return {.variables = a.variables,
            .constraints = a.constraints,
            .jacobian_entries = static_cast<int>(a.jac_values.size()),
            .hessian_entries = static_cast<int>(a.hess_values.size())};
  }
  void Bounds(double* x_l, double* x_u, double* g_l, double* g_u) const override {
    const QpArrays a = arrays_(*qp_);
    std::copy(a.z_lower.begin(), a.z_lower.end(), x_l);
    std::copy(a.z_upper.begin(), a.z_upper.end(), x_u);
    std::copy(a.g_lower.begin(), a.g_lower.end(), g_l);
    std::copy(a.g_upper.begin(), a.g_upper.end(), g_u);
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
    const QpArrays a = arrays_(*qp_);
    std::copy(a.jac_rows.begin(), a.jac_rows.end(), rows);
    std::copy(a.jac_cols.begin(), a.jac_cols.end(), cols);
  }
  void JacobianValues(const double* /*x*/, double* values) const override {
    const QpArrays a = arrays_(*qp_);
    std::copy(a.jac_values.begin(), a.jac_values.end(), values);
  }
  void HessianStructure(int* rows, int* cols) const override {  // diagonal
    const QpArrays a = arrays_(*qp_);
    std::copy(a.hess_index.begin(), a.hess_index.end(), rows);
    std::copy(a.hess_index.begin(), a.hess_index.end(), cols);
  }
  void HessianValues(const double* /*x*/, double obj_factor, const double* /*lambda*/,
                     double* values) const override {
    const QpArrays a = arrays_(*qp_);
    for (std::size_t i = 0; i < a.hess_values.size(); ++i)
      values[i] = obj_factor * a.hess_values[i];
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
  const Qp* qp_;
  ArraysOf arrays_;
  const Point* start_{nullptr};
  Point* solution_{nullptr};
};

}  // namespace dgap::detail
