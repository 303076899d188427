// SPDX-License-Identifier: MIT
#include "dgap/mpc/mpc_config.hpp"

#include <cmath>
#include <sstream>

#include "../require_field.hpp"

namespace dgap::mpc {
namespace {

using detail::Require;

using detail::NonNegativeFinite;
using detail::PositiveFinite;

}  // namespace

Violations Validate(const MpcConfig& c) {
  Violations errors;
  Require(c.horizon_steps > 0 && c.horizon_steps <= 200, "horizon_steps", "in [1, 200]",
          c.horizon_steps, &errors);
  Require(PositiveFinite(c.dt), "dt", "> 0", c.dt, &errors);
  Require(NonNegativeFinite(c.q_position), "q_position", ">= 0", c.q_position, &errors);
  Require(NonNegativeFinite(c.qf_position), "qf_position", ">= 0", c.qf_position, &errors);
  // R > 0 keeps the QP strictly convex in the inputs, hence a unique solution.
  Require(PositiveFinite(c.r_acceleration), "r_acceleration", "> 0", c.r_acceleration, &errors);
  Require(PositiveFinite(c.v_max), "v_max", "> 0", c.v_max, &errors);
  Require(PositiveFinite(c.a_max), "a_max", "> 0", c.a_max, &errors);
  Require(std::isfinite(c.barrier_gamma) && c.barrier_gamma > 0.0 && c.barrier_gamma <= 1.0,
          "barrier_gamma", "in (0, 1]", c.barrier_gamma, &errors);
  Require(c.num_barrier_points >= 0 && c.num_barrier_points <= 64, "num_barrier_points",
          "in [0, 64]", c.num_barrier_points, &errors);
  Require(NonNegativeFinite(c.barrier_range), "barrier_range", ">= 0", c.barrier_range, &errors);
  Require(NonNegativeFinite(c.inflation_margin), "inflation_margin", ">= 0", c.inflation_margin,
          &errors);
  Require(c.active_set_changes >= 0 && c.active_set_changes <= 1000, "active_set_changes",
          "in [0, 1000]", c.active_set_changes, &errors);
  Require(c.max_iter > 0, "max_iter", "> 0", c.max_iter, &errors);
  Require(PositiveFinite(c.max_cpu_time), "max_cpu_time", "> 0", c.max_cpu_time, &errors);
  Require(PositiveFinite(c.tol), "tol", "> 0", c.tol, &errors);
  return errors;
}

}  // namespace dgap::mpc
