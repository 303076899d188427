// SPDX-License-Identifier: MIT
#pragma once

// What the QP solvers (ActiveSetQp, IpoptQpBackend) read from a QP held elsewhere: views into
// its sparse arrays, shared by the tracking MPC (MpcQp) and the MPC local planner baseline.
//   min ½ zᵀ diag(h) z + cᵀz + c0   s.t.  g_L ≤ J z ≤ g_U,  z_L ≤ z ≤ z_U
// with z = [u (num_inputs entries), x (num_states entries)] and the first num_states rows the
// dynamics equalities M_u u + M x = b (b = g_L = g_U of those rows) with M invertible; the
// inequality rows follow them. The views must stay valid (the arrays not resized) for as long
// as a solver holds them; their values may change between solves.

#include <span>

namespace dgap::mpc {

struct CondensableQp {
  int num_inputs{0};
  int num_states{0};
  int num_constraints{0};
  std::span<const double> hess_diag;  ///< h, one entry per variable
  /// Variables whose h entry a sparse solver gets (the Hessian's structure; h is 0 elsewhere).
  std::span<const int> hess_index;
  std::span<const double> linear;   ///< c
  const double* constant{nullptr};  ///< c0
  std::span<const int> jac_rows, jac_cols;
  std::span<const double> jac_values;
  std::span<const double> z_lower, z_upper, g_lower, g_upper;

  int num_variables() const { return num_inputs + num_states; }
  /// ½ zᵀ diag(h) z + cᵀz + c0.
  double Objective(const double* z) const {
    double f = *constant;
    for (int i = 0; i < num_variables(); ++i) f += (0.5 * hess_diag[i] * z[i] + linear[i]) * z[i];
    return f;
  }
  /// ∇f = diag(h) z + c.
  void Gradient(const double* z, double* grad) const {
    for (int i = 0; i < num_variables(); ++i) grad[i] = hess_diag[i] * z[i] + linear[i];
  }
  /// g = J z.
  void Constraints(const double* z, double* g) const {
    for (int r = 0; r < num_constraints; ++r) g[r] = 0.0;
    for (std::size_t e = 0; e < jac_values.size(); ++e)
      g[jac_rows[e]] += jac_values[e] * z[jac_cols[e]];
  }
};

}  // namespace dgap::mpc
