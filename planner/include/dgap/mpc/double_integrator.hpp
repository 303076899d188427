// SPDX-License-Identifier: MIT
#pragma once

// Planar double integrator x = [p_x, p_y, v_x, v_y], u = [a_x, a_y], discretised exactly for a
// zero-order-hold input: x_{k+1} = A x_k + B u_k. Frame-agnostic: p, v, a share one frame.

#include <Eigen/Core>

namespace dgap::mpc {

using State = Eigen::Vector4d;  ///< [p_x, p_y, v_x, v_y] [m, m, m/s, m/s]
using Input = Eigen::Vector2d;  ///< [a_x, a_y] [m/s²]

/// Exact discretisation of the double integrator over a step `dt` [s].
struct DoubleIntegrator {
  Eigen::Matrix4d A;              ///< state transition
  Eigen::Matrix<double, 4, 2> B;  ///< input matrix

  explicit DoubleIntegrator(double dt) {
    A.setIdentity();
    A(0, 2) = dt;
    A(1, 3) = dt;
    B.setZero();
    B(0, 0) = 0.5 * dt * dt;
    B(1, 1) = 0.5 * dt * dt;
    B(2, 0) = dt;
    B(3, 1) = dt;
  }

  /// One step from `x` under constant input `u`.
  State Step(const State& x, const Input& u) const { return A * x + B * u; }
};

}  // namespace dgap::mpc
