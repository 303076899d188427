// SPDX-License-Identifier: MIT
#include "teb_problem.hpp"

#include <algorithm>
#include <cmath>

#include "dgap/baselines/local_geometry.hpp"

namespace dgap::baselines {
namespace {

constexpr double kInfinity = 2e19;  // Ipopt's infinite bound

/// One term's sparse gradient: at most 8 variables.
struct TermGradient {
  int index[8];
  double value[8];
  int count{0};
  void Add(int i, double d) {
    if (i < 0) return;  // a fixed pose
    index[count] = i;
    value[count] = d;
    ++count;
  }
};

/// Error of a penalty pushing |a| below `limit`: |a| − limit if positive, with its sign.
bool Excess(double a, double limit, double* error, double* sign) {
  if (std::abs(a) <= limit) return false;
  *error = std::abs(a) - limit;
  *sign = a > 0.0 ? 1.0 : -1.0;
  return true;
}

}  // namespace

TebProblem::TebProblem(const TebConfig& config) : config_(config) {
  const auto n = static_cast<std::size_t>(config.max_samples);
  poses.reserve(n);
  time_diffs.reserve(n);
  obstacles.assign(n * static_cast<std::size_t>(config.obstacles_per_pose),
                   Eigen::Vector2d::Zero());
  obstacle_count.assign(n, 0);
  hess_band_.assign(3 * n * (kBand + 1), 0.0);
  scratch_.reserve(static_cast<std::size_t>(config.obstacles_per_pose));
}

int TebProblem::num_hessian_entries() const {
  const int nv = num_variables();
  int count = 0;
  for (int r = 0; r < nv; ++r) count += std::min(r, kBand) + 1;
  return count;
}

int TebProblem::num_jacobian_entries() const {
  // Per segment and axis two rows of: ΔT_i, p_{i+1} (unless the goal), p_i (unless the start).
  const int n = segments();
  int per_axis_row = 0;
  for (int i = 0; i < n; ++i) per_axis_row += 1 + (i + 1 < n ? 1 : 0) + (i > 0 ? 1 : 0);
  return 4 * per_axis_row;
}

void TebProblem::Associate(std::span<const Eigen::Vector2d> points) {
  const int k = config_.obstacles_per_pose;
  std::fill(obstacle_count.begin(), obstacle_count.end(), 0);
  for (int i = 1; i + 1 < static_cast<int>(poses.size()); ++i) {
    SelectNearestPoints(poses[i], points, k, config_.obstacle_spacing, config_.obstacle_cutoff_dist,
                        &scratch_);
    obstacle_count[i] = static_cast<int>(scratch_.size());
    std::copy(scratch_.begin(), scratch_.end(), obstacles.begin() + i * k);
  }
}

void TebProblem::Pack(double* z) const {
  const int n = segments();
  for (int i = 0; i < n; ++i) z[TimeIndex(i)] = time_diffs[i];
  for (int i = 1; i < n; ++i) {
    z[PoseIndex(i)] = poses[i].x();
    z[PoseIndex(i) + 1] = poses[i].y();
  }
}

void TebProblem::Unpack(const double* z) {
  const int n = segments();
  for (int i = 0; i < n; ++i) time_diffs[i] = z[TimeIndex(i)];
  for (int i = 1; i < n; ++i) poses[i] = Eigen::Vector2d(z[PoseIndex(i)], z[PoseIndex(i) + 1]);
}

Eigen::Vector2d TebProblem::Pose(const double* z, int i) const {
  if (i == 0 || i == segments()) return poses[i];
  return Eigen::Vector2d(z[PoseIndex(i)], z[PoseIndex(i) + 1]);
}

void TebProblem::Bounds(double* z_l, double* z_u, double* g_l, double* g_u) const {
  const int n = segments();
  std::fill_n(z_l, num_variables(), -kInfinity);
  std::fill_n(z_u, num_variables(), kInfinity);
  for (int i = 0; i < n; ++i) z_l[TimeIndex(i)] = kMinTimeDiff;
  for (int r = 0; r < num_constraints(); r += 2) {
    g_l[r] = -kInfinity;  // Δ − v·ΔT ≤ 0
    g_u[r] = 0.0;
    g_l[r + 1] = 0.0;  // Δ + v·ΔT ≥ 0
    g_u[r + 1] = kInfinity;
  }
}

void TebProblem::Constraints(const double* z, double* g) const {
  const int n = segments();
  const double v = config_.max_vel_x;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d d = Pose(z, i + 1) - Pose(z, i);
    const double dt = z[TimeIndex(i)];
    for (int a = 0; a < 2; ++a) {
      g[4 * i + 2 * a] = d[a] - v * dt;
      g[4 * i + 2 * a + 1] = d[a] + v * dt;
    }
  }
}

void TebProblem::JacobianStructure(int* rows, int* cols) const {
  const int n = segments();
  int e = 0;
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < 2; ++a) {
      for (int side = 0; side < 2; ++side) {
        const int row = 4 * i + 2 * a + side;
        rows[e] = row;
        cols[e++] = TimeIndex(i);
        if (i + 1 < n) {
          rows[e] = row;
          cols[e++] = PoseIndex(i + 1) + a;
        }
        if (i > 0) {
          rows[e] = row;
          cols[e++] = PoseIndex(i) + a;
        }
      }
    }
  }
}

void TebProblem::JacobianValues(double* values) const {
  const int n = segments();
  const double v = config_.max_vel_x;
  int e = 0;
  for (int i = 0; i < n; ++i) {
    for (int a = 0; a < 2; ++a) {
      for (int side = 0; side < 2; ++side) {
        values[e++] = side == 0 ? -v : v;
        if (i + 1 < n) values[e++] = 1.0;
        if (i > 0) values[e++] = -1.0;
      }
    }
  }
}

template <class Sink>
void TebProblem::ForEachTerm(const double* z, Sink&& sink) const {
  const int n = segments();
  const auto pose_index = [&](int i, int a) { return i == 0 || i == n ? -1 : PoseIndex(i) + a; };
  const double acc_limit = config_.acc_lim_x - config_.penalty_epsilon;

  // Time optimality: w·ΔT_i².
  for (int i = 0; i < n; ++i) {
    TermGradient g;
    g.Add(TimeIndex(i), 1.0);
    sink(config_.weight_optimaltime, z[TimeIndex(i)], g);
  }

  // Acceleration at the start, from the measured velocity: a = (Δ_0/ΔT_0 − v_start)/ΔT_0.
  {
    const double t = z[TimeIndex(0)];
    const Eigen::Vector2d d = Pose(z, 1) - Pose(z, 0);
    for (int a = 0; a < 2; ++a) {
      const double acc = (d[a] / t - v_start[a]) / t;
      double e = 0.0, s = 0.0;
      if (!Excess(acc, acc_limit, &e, &s)) continue;
      TermGradient g;
      g.Add(pose_index(1, a), s / (t * t));
      g.Add(TimeIndex(0), s * (-2.0 * d[a] / (t * t * t) + v_start[a] / (t * t)));
      sink(config_.weight_acc_lim_x, e, g);
    }
  }

  // Interior accelerations a = 2(v_i − v_{i−1})/(ΔT_{i−1} + ΔT_i).
  for (int i = 1; i < n; ++i) {
    const double t1 = z[TimeIndex(i - 1)];
    const double t2 = z[TimeIndex(i)];
    const double sum = t1 + t2;
    const Eigen::Vector2d d1 = Pose(z, i) - Pose(z, i - 1);
    const Eigen::Vector2d d2 = Pose(z, i + 1) - Pose(z, i);
    for (int a = 0; a < 2; ++a) {
      const double acc = 2.0 * (d2[a] / t2 - d1[a] / t1) / sum;
      double e = 0.0, s = 0.0;
      if (!Excess(acc, acc_limit, &e, &s)) continue;
      TermGradient g;
      g.Add(pose_index(i - 1, a), s * 2.0 / (sum * t1));
      g.Add(TimeIndex(i - 1), s * (2.0 / sum * d1[a] / (t1 * t1) - acc / sum));
      g.Add(pose_index(i, a), s * (-2.0 / (sum * t2) - 2.0 / (sum * t1)));
      g.Add(TimeIndex(i), s * (-2.0 / sum * d2[a] / (t2 * t2) - acc / sum));
      g.Add(pose_index(i + 1, a), s * 2.0 / (sum * t2));
      sink(config_.weight_acc_lim_x, e, g);
    }
  }

  // At the global goal the band ends at rest: a = −(Δ_{n−1}/ΔT_{n−1})/ΔT_{n−1}.
  if (final_goal) {
    const double t = z[TimeIndex(n - 1)];
    const Eigen::Vector2d d = Pose(z, n) - Pose(z, n - 1);
    for (int a = 0; a < 2; ++a) {
      const double acc = -d[a] / (t * t);
      double e = 0.0, s = 0.0;
      if (!Excess(acc, acc_limit, &e, &s)) continue;
      TermGradient g;
      g.Add(pose_index(n - 1, a), s / (t * t));
      g.Add(TimeIndex(n - 1), s * 2.0 * d[a] / (t * t * t));
      sink(config_.weight_acc_lim_x, e, g);
    }
  }

  // Obstacles: (r + ε − ‖p_i − o‖) where positive.
  const double clearance =
      config_.robot_radius + config_.min_obstacle_dist + config_.penalty_epsilon;
  const int k = config_.obstacles_per_pose;
  for (int i = 1; i < n; ++i) {
    const Eigen::Vector2d p = Pose(z, i);
    for (int j = 0; j < obstacle_count[i]; ++j) {
      const Eigen::Vector2d diff = p - obstacles[i * k + j];
      const double dist = diff.norm();
      if (dist >= clearance || dist < 1e-9) continue;
      TermGradient g;
      g.Add(PoseIndex(i), -diff.x() / dist);
      g.Add(PoseIndex(i) + 1, -diff.y() / dist);
      sink(config_.weight_obstacle, clearance - dist, g);
    }
  }
}

double TebProblem::Objective(const double* z) const {
  double f = 0.0;
  ForEachTerm(z, [&](double w, double e, const TermGradient&) { f += w * e * e; });
  return f;
}

void TebProblem::Gradient(const double* z, double* grad) const {
  std::fill_n(grad, num_variables(), 0.0);
  ForEachTerm(z, [&](double w, double e, const TermGradient& g) {
    for (int a = 0; a < g.count; ++a) grad[g.index[a]] += 2.0 * w * e * g.value[a];
  });
}

void TebProblem::HessianStructure(int* rows, int* cols) const {
  int e = 0;
  for (int r = 0; r < num_variables(); ++r) {
    for (int c = std::max(0, r - kBand); c <= r; ++c) {
      rows[e] = r;
      cols[e++] = c;
    }
  }
}

void TebProblem::HessianValues(const double* z, double factor, double* values) {
  const int nv = num_variables();
  std::fill_n(hess_band_.begin(), static_cast<std::size_t>(nv) * (kBand + 1), 0.0);
  ForEachTerm(z, [&](double w, double, const TermGradient& g) {
    for (int a = 0; a < g.count; ++a) {
      for (int b = 0; b < g.count; ++b) {
        const int r = g.index[a], c = g.index[b];
        if (c > r) continue;
        hess_band_[static_cast<std::size_t>(r) * (kBand + 1) + (r - c)] +=
            2.0 * w * g.value[a] * g.value[b];
      }
    }
  });
  int e = 0;
  for (int r = 0; r < nv; ++r) {
    for (int c = std::max(0, r - kBand); c <= r; ++c) {
      values[e++] = factor * hess_band_[static_cast<std::size_t>(r) * (kBand + 1) + (r - c)];
    }
  }
}

}  // namespace dgap::baselines
