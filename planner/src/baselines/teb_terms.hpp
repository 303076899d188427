// SPDX-License-Identifier: MIT
#pragma once

// Private to the TEB planner: the soft terms of the band with hand-written derivatives, free
// of Ceres so that tests can check them against finite differences. Each term writes its
// residuals r and, for every non-null Jacobian pointer, ∂r/∂(that parameter block) row-major
// (rows = residuals, columns = the block's entries), as Ceres expects. Residuals are
// sqrt(weight)·penalty like the original's g2o edges.

#include <algorithm>
#include <cmath>

#include "dgap/baselines/teb_planner.hpp"

namespace dgap::baselines::teb_terms {

/// max(0, |a| − limit) and its derivative in a (0 inside the interval).
struct Interval {
  double value;
  double slope;
};
inline Interval Outside(double a, double limit) {
  if (a > limit) return {a - limit, 1.0};
  if (a < -limit) return {-a - limit, -1.0};
  return {0.0, 0.0};
}

/// Constants of the segment term.
struct SegmentWeights {
  double sqrt_time;      ///< sqrt(weight_optimaltime)
  double sqrt_velocity;  ///< sqrt(weight_max_vel_x)
  double limit;          ///< max_vel_x − penalty_epsilon
  double sqrt_path;      ///< sqrt(weight_shortest_path)
};

/// The weights and limits of every term, from the configuration (both backends).
struct Constants {
  SegmentWeights segment;
  double sqrt_acceleration;    ///< sqrt(weight_acc_lim_x)
  double acceleration_limit;   ///< acc_lim_x − penalty_epsilon
  double sqrt_obstacle;        ///< sqrt(weight_obstacle), before the band's obstacle_weight_scale
  double clearance;            ///< robot_radius + min_obstacle_dist + penalty_epsilon
  double sqrt_inflation;       ///< sqrt(weight_inflation), 0: no inflation rows
  double inflation_clearance;  ///< robot_radius + inflation_dist
  int capacity;                ///< obstacles_per_pose

  /// Obstacle rows: capacity, twice that with the inflation term.
  int ObstacleRows() const { return sqrt_inflation > 0.0 ? 2 * capacity : capacity; }
};

inline Constants ConstantsOf(const TebConfig& config) {
  const double eps = config.penalty_epsilon;
  return {
      .segment = {std::sqrt(config.weight_optimaltime), std::sqrt(config.weight_max_vel_x),
                  std::max(config.max_vel_x - eps, 0.0), std::sqrt(config.weight_shortest_path)},
      .sqrt_acceleration = std::sqrt(config.weight_acc_lim_x),
      .acceleration_limit = config.acc_lim_x - eps,
      .sqrt_obstacle = std::sqrt(config.weight_obstacle),
      .clearance = config.robot_radius + config.min_obstacle_dist + eps,
      .sqrt_inflation = std::sqrt(config.weight_inflation),
      .inflation_clearance = config.robot_radius + config.inflation_dist,
      .capacity = config.obstacles_per_pose};
}

/// One segment p1 → p2 over dt, 5 residuals: time sqrt(w_t)·ΔT, per-axis velocity
/// sqrt(w_v)·max(0, |Δp/ΔT| − limit) and shortest path sqrt(w_s)·Δp (the original's edge has
/// error |Δp|: the same cost, smooth at 0). Jacobians 5×2, 5×2, 5×1.
[[gnu::always_inline]] inline void Segment(const SegmentWeights& w, const double* p1,
                                           const double* p2, double dt, double* r, double* j_p1,
                                           double* j_p2, double* j_dt) {
  r[0] = w.sqrt_time * dt;
  if (j_p1) std::fill(j_p1, j_p1 + 10, 0.0);
  if (j_p2) std::fill(j_p2, j_p2 + 10, 0.0);
  if (j_dt) {
    std::fill(j_dt, j_dt + 5, 0.0);
    j_dt[0] = w.sqrt_time;
  }
  const double inv = 1.0 / dt;
  for (int a = 0; a < 2; ++a) {
    const double d = p2[a] - p1[a];
    const double v = d * inv;
    const Interval o = Outside(v, w.limit);
    r[1 + a] = w.sqrt_velocity * o.value;
    r[3 + a] = w.sqrt_path * d;
    const double g = w.sqrt_velocity * o.slope;  // ∂r/∂v
    if (j_p1) {
      j_p1[(1 + a) * 2 + a] = -g * inv;
      j_p1[(3 + a) * 2 + a] = -w.sqrt_path;
    }
    if (j_p2) {
      j_p2[(1 + a) * 2 + a] = g * inv;
      j_p2[(3 + a) * 2 + a] = w.sqrt_path;
    }
    if (j_dt) j_dt[1 + a] = -g * v * inv;
  }
}

/// Acceleration at the pose between segments p0 → p1 (dt1) and p1 → p2 (dt2), per axis
/// sqrt(w)·max(0, |a| − limit) with a = 2(v2 − v1)/(dt1 + dt2). Jacobians 2×2 (three), 2×1 (two).
[[gnu::always_inline]] inline void Acceleration(double sqrt_weight, double limit, const double* p0,
                                                const double* p1, const double* p2, double dt1,
                                                double dt2, double* r, double* j_p0, double* j_p1,
                                                double* j_p2, double* j_dt1, double* j_dt2) {
  if (j_p0) std::fill(j_p0, j_p0 + 4, 0.0);
  if (j_p1) std::fill(j_p1, j_p1 + 4, 0.0);
  if (j_p2) std::fill(j_p2, j_p2 + 4, 0.0);
  const double inv1 = 1.0 / dt1;
  const double inv2 = 1.0 / dt2;
  const double k = 2.0 / (dt1 + dt2);
  for (int a = 0; a < 2; ++a) {
    const double v1 = (p1[a] - p0[a]) * inv1;
    const double v2 = (p2[a] - p1[a]) * inv2;
    const double acc = k * (v2 - v1);
    const Interval o = Outside(acc, limit);
    r[a] = sqrt_weight * o.value;
    const double g = sqrt_weight * o.slope;  // ∂r/∂acc
    if (j_p0) j_p0[a * 2 + a] = g * k * inv1;
    if (j_p1) j_p1[a * 2 + a] = -g * k * (inv1 + inv2);
    if (j_p2) j_p2[a * 2 + a] = g * k * inv2;
    // ∂acc/∂dt1 = k·v1/dt1 − acc·k/2, ∂acc/∂dt2 = −k·v2/dt2 − acc·k/2.
    if (j_dt1) j_dt1[a] = g * (k * v1 * inv1 - 0.5 * k * acc);
    if (j_dt2) j_dt2[a] = g * (-k * v2 * inv2 - 0.5 * k * acc);
  }
}

/// The start acceleration from the measured velocity, per axis (Δp_0/ΔT_0 − v_start)/ΔT_0.
/// Jacobians 2×2, 2×2, 2×1.
[[gnu::always_inline]] inline void StartAcceleration(double sqrt_weight, double limit,
                                                     const double* v_start, const double* p0,
                                                     const double* p1, double dt, double* r,
                                                     double* j_p0, double* j_p1, double* j_dt) {
  if (j_p0) std::fill(j_p0, j_p0 + 4, 0.0);
  if (j_p1) std::fill(j_p1, j_p1 + 4, 0.0);
  const double inv = 1.0 / dt;
  for (int a = 0; a < 2; ++a) {
    const double v = (p1[a] - p0[a]) * inv;
    const Interval o = Outside((v - v_start[a]) * inv, limit);
    r[a] = sqrt_weight * o.value;
    const double g = sqrt_weight * o.slope;
    if (j_p0) j_p0[a * 2 + a] = -g * inv * inv;
    if (j_p1) j_p1[a * 2 + a] = g * inv * inv;
    if (j_dt) j_dt[a] = g * (v_start[a] - 2.0 * v) * inv * inv;
  }
}

/// At the global goal the band ends at rest, per axis (Δp_{n−1}/ΔT_{n−1})/ΔT_{n−1}.
/// Jacobians 2×2, 2×2, 2×1.
[[gnu::always_inline]] inline void GoalAcceleration(double sqrt_weight, double limit,
                                                    const double* p1, const double* p2, double dt,
                                                    double* r, double* j_p1, double* j_p2,
                                                    double* j_dt) {
  if (j_p1) std::fill(j_p1, j_p1 + 4, 0.0);
  if (j_p2) std::fill(j_p2, j_p2 + 4, 0.0);
  const double inv = 1.0 / dt;
  for (int a = 0; a < 2; ++a) {
    const double d = p2[a] - p1[a];
    const Interval o = Outside(d * inv * inv, limit);
    r[a] = sqrt_weight * o.value;
    const double g = sqrt_weight * o.slope;
    if (j_p1) j_p1[a * 2 + a] = -g * inv * inv;
    if (j_p2) j_p2[a * 2 + a] = g * inv * inv;
    if (j_dt) j_dt[a] = -2.0 * g * d * inv * inv * inv;
  }
}

/// For each of the `count` obstacle points: sqrt(w)·max(0, clearance − ‖p − o_j‖); the
/// residuals from count to capacity are zero (the block's shape does not depend on the
/// association). Jacobian capacity×2.
[[gnu::always_inline]] inline void Obstacles(double sqrt_weight, double clearance, int capacity,
                                             int count, const double* points_xy, const double* p,
                                             double* r, double* j_p) {
  for (int j = 0; j < capacity; ++j) {
    r[j] = 0.0;
    if (j_p) j_p[2 * j] = j_p[2 * j + 1] = 0.0;
    if (j >= count) continue;
    const double dx = p[0] - points_xy[2 * j];
    const double dy = p[1] - points_xy[2 * j + 1];
    const double d2 = dx * dx + dy * dy;
    if (d2 < 1e-18) continue;
    const double d = std::sqrt(d2);
    if (d >= clearance) continue;
    r[j] = sqrt_weight * (clearance - d);
    if (j_p) {
      j_p[2 * j] = -sqrt_weight * dx / d;
      j_p[2 * j + 1] = -sqrt_weight * dy / d;
    }
  }
}

}  // namespace dgap::baselines::teb_terms
