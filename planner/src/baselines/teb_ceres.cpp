// SPDX-License-Identifier: MIT
// The TEB band as a sparse nonlinear least-squares problem on Ceres: positions and intervals
// as parameter blocks, every soft term of teb_local_planner's graph (time optimality, velocity,
// acceleration, obstacle distance) as a residual block sqrt(weight)·penalty, derivatives by
// automatic differentiation. Levenberg-Marquardt like the original's g2o setup.
#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>

#include "teb_band.hpp"

namespace dgap::baselines {
namespace {

/// max(0, |a| − limit): the original's interval penalty around [−limit, limit].
template <typename T>
T Outside(const T& a, double limit) {
  if (a > T(limit)) return a - limit;
  if (a < T(-limit)) return -a - limit;
  return T(0.0);
}

/// One block per segment (fewer blocks: Ceres' cost is mostly per block): time optimality
/// sqrt(w_t)·ΔT_i, per-axis velocity sqrt(w_v)·max(0, |Δp/ΔT| − (max_vel_x − ε)), and
/// shortest path sqrt(w_s)·Δp (the original's edge has error |Δp|: the same cost, smooth at 0).
struct SegmentTerm {
  double sqrt_time;
  double sqrt_velocity;
  double limit;
  double sqrt_path;
  template <typename T>
  bool operator()(const T* p1, const T* p2, const T* dt, T* r) const {
    r[0] = sqrt_time * dt[0];
    for (int a = 0; a < 2; ++a) {
      const T d = p2[a] - p1[a];
      r[1 + a] = sqrt_velocity * Outside(d / dt[0], limit);
      r[3 + a] = sqrt_path * d;
    }
    return true;
  }
};

/// Per axis sqrt(w)·max(0, |a| − (acc_lim_x − ε)), a = 2(v_i − v_{i−1})/(ΔT_{i−1} + ΔT_i).
struct AccelerationTerm {
  double sqrt_weight;
  double limit;
  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* p2, const T* dt1, const T* dt2, T* r) const {
    for (int a = 0; a < 2; ++a) {
      const T v1 = (p1[a] - p0[a]) / dt1[0];
      const T v2 = (p2[a] - p1[a]) / dt2[0];
      r[a] = sqrt_weight * Outside(2.0 * (v2 - v1) / (dt1[0] + dt2[0]), limit);
    }
    return true;
  }
};

/// The start acceleration from the measured velocity, (Δp_0/ΔT_0 − v_start)/ΔT_0.
struct StartAccelerationTerm {
  double sqrt_weight;
  double limit;
  const Eigen::Vector2d* v_start;
  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* dt, T* r) const {
    for (int a = 0; a < 2; ++a) {
      const T v = (p1[a] - p0[a]) / dt[0];
      r[a] = sqrt_weight * Outside((v - (*v_start)[a]) / dt[0], limit);
    }
    return true;
  }
};

/// At the global goal the band ends at rest: −(Δp_{n−1}/ΔT_{n−1})/ΔT_{n−1}.
struct GoalAccelerationTerm {
  double sqrt_weight;
  double limit;
  template <typename T>
  bool operator()(const T* p1, const T* p2, const T* dt, T* r) const {
    for (int a = 0; a < 2; ++a) {
      r[a] = sqrt_weight * Outside((p2[a] - p1[a]) / (dt[0] * dt[0]), limit);
    }
    return true;
  }
};

/// For each obstacle point associated with pose i: sqrt(w)·max(0, clearance − ‖p_i − o‖);
/// K residuals, the unused ones zero (the block's shape does not depend on the association).
struct ObstacleTerm {
  double sqrt_weight;
  double clearance;
  int capacity;
  const Eigen::Vector2d* points;  ///< capacity entries
  const int* count;
  template <typename T>
  bool operator()(const T* p, T* r) const {
    for (int j = 0; j < capacity; ++j) {
      r[j] = T(0.0);
      if (j >= *count) continue;
      const T dx = p[0] - points[j].x();
      const T dy = p[1] - points[j].y();
      const T d2 = dx * dx + dy * dy;
      if (d2 < T(1e-18)) continue;
      const T d = sqrt(d2);
      if (d < T(clearance)) r[j] = sqrt_weight * (clearance - d);
    }
    return true;
  }
};

SolveStatus ToStatus(const ceres::Solver::Summary& summary) {
  switch (summary.termination_type) {
    case ceres::CONVERGENCE:
    case ceres::USER_SUCCESS:
      return SolveStatus::kSolved;
    case ceres::NO_CONVERGENCE:
      return SolveStatus::kMaxIter;
    default:
      return SolveStatus::kFailed;
  }
}

}  // namespace

TebBand::TebBand(const TebConfig& config) {
  const auto n = static_cast<std::size_t>(config.max_samples);
  poses.reserve(n);
  time_diffs.reserve(n);
  obstacles.assign(n * static_cast<std::size_t>(config.obstacles_per_pose),
                   Eigen::Vector2d::Zero());
  obstacle_count.assign(n, 0);
}

double TebBand::Duration() const {
  double t = 0.0;
  for (const double dt : time_diffs) t += dt;
  return t;
}

class TebSolver::Impl {
 public:
  Impl(const TebConfig& config, TebBand* band) : config_(config), band_(band) {
    const int n = config.max_samples;
    const int k = config.obstacles_per_pose;
    const double eps = config.penalty_epsilon;
    const double clearance = config.robot_radius + config.min_obstacle_dist + eps;
    const double w_time = std::sqrt(config.weight_optimaltime);
    const double w_vel = std::sqrt(config.weight_max_vel_x);
    const double w_acc = std::sqrt(config.weight_acc_lim_x);
    const double w_obst = std::sqrt(config.weight_obstacle);
    const double v_limit = std::max(config.max_vel_x - eps, 0.0);
    const double a_limit = config.acc_lim_x - eps;
    for (int i = 0; i < n; ++i) {
      segment_.emplace_back(new ceres::AutoDiffCostFunction<SegmentTerm, 5, 2, 2, 1>(
          new SegmentTerm{w_time, w_vel, v_limit, std::sqrt(config.weight_shortest_path)}));
      acceleration_.emplace_back(
          new ceres::AutoDiffCostFunction<AccelerationTerm, 2, 2, 2, 2, 1, 1>(
              new AccelerationTerm{w_acc, a_limit}));
      if (k > 0) {
        obstacle_.emplace_back(new ceres::AutoDiffCostFunction<ObstacleTerm, ceres::DYNAMIC, 2>(
            new ObstacleTerm{w_obst, clearance, k,
                             band->obstacles.data() + static_cast<std::size_t>(i) * k,
                             band->obstacle_count.data() + i},
            k));
      }
    }
    start_.reset(new ceres::AutoDiffCostFunction<StartAccelerationTerm, 2, 2, 2, 1>(
        new StartAccelerationTerm{w_acc, a_limit, &band->v_start}));
    goal_.reset(new ceres::AutoDiffCostFunction<GoalAccelerationTerm, 2, 2, 2, 1>(
        new GoalAccelerationTerm{w_acc, a_limit}));
    obstacle_ids_.reserve(static_cast<std::size_t>(n));
    backup_poses_.reserve(static_cast<std::size_t>(n));
    backup_times_.reserve(static_cast<std::size_t>(n));

    options_.minimizer_type = ceres::TRUST_REGION;
    options_.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    // Measured on the classic_bench cases (README): sparse normal Cholesky on Eigen's
    // simplicial LDLT beats CHOLMOD, DENSE_QR, DENSE_NORMAL_CHOLESKY and SPARSE_SCHUR at
    // these sizes (10–60 poses).
    options_.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    options_.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
    options_.max_num_iterations = config.no_inner_iterations;
    options_.num_threads = 1;
    options_.logging_type = ceres::SILENT;
    options_.minimizer_progress_to_stdout = false;
  }

  TebSolveOutcome Solve() noexcept {
    TebSolveOutcome outcome;
    TebBand& b = *band_;
    if (b.segments() < 1) return outcome;
    try {
      Build();
      backup_poses_.assign(b.poses.begin(), b.poses.end());
      backup_times_.assign(b.time_diffs.begin(), b.time_diffs.end());
      ceres::Solver::Summary summary;
      ceres::Solve(options_, problem_.get(), &summary);
      outcome.status = ToStatus(summary);
      outcome.iterations = std::max(0, static_cast<int>(summary.iterations.size()) - 1);
      const bool finite = std::all_of(b.poses.begin(), b.poses.end(),
                                      [](const Eigen::Vector2d& p) { return p.allFinite(); }) &&
                          std::all_of(b.time_diffs.begin(), b.time_diffs.end(),
                                      [](double t) { return std::isfinite(t); });
      if (!finite || !summary.IsSolutionUsable()) {
        outcome.status = SolveStatus::kFailed;
        std::copy(backup_poses_.begin(), backup_poses_.end(), b.poses.begin());
        std::copy(backup_times_.begin(), backup_times_.end(), b.time_diffs.begin());
      }
      Costs(2.0 * summary.final_cost);
    } catch (...) {
      outcome.status = SolveStatus::kFailed;
    }
    return outcome;
  }

 private:
  /// (Re)builds the Problem when the band's shape changed; otherwise keeps it: the blocks
  /// point into the band's arrays, whose addresses never change.
  void Build() {
    TebBand& b = *band_;
    const int n = b.segments();
    if (problem_ && built_segments_ == n && built_final_goal_ == b.final_goal) return;
    ceres::Problem::Options po;
    po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    problem_ = std::make_unique<ceres::Problem>(po);
    obstacle_ids_.clear();
    auto pose = [&](int i) { return b.poses[static_cast<std::size_t>(i)].data(); };
    auto dt = [&](int i) { return &b.time_diffs[static_cast<std::size_t>(i)]; };
    for (int i = 0; i <= n; ++i) problem_->AddParameterBlock(pose(i), 2);
    for (int i = 0; i < n; ++i) {
      problem_->AddParameterBlock(dt(i), 1);
      problem_->SetParameterLowerBound(dt(i), 0, TebBand::kMinTimeDiff);
    }
    problem_->SetParameterBlockConstant(pose(0));
    problem_->SetParameterBlockConstant(pose(n));
    for (int i = 0; i < n; ++i) {
      problem_->AddResidualBlock(segment_[i].get(), nullptr, pose(i), pose(i + 1), dt(i));
    }
    problem_->AddResidualBlock(start_.get(), nullptr, pose(0), pose(1), dt(0));
    for (int i = 1; i < n; ++i) {
      problem_->AddResidualBlock(acceleration_[i].get(), nullptr, pose(i - 1), pose(i), pose(i + 1),
                                 dt(i - 1), dt(i));
    }
    if (b.final_goal)
      problem_->AddResidualBlock(goal_.get(), nullptr, pose(n - 1), pose(n), dt(n - 1));
    if (!obstacle_.empty()) {
      for (int i = 1; i < n; ++i) {
        obstacle_ids_.push_back(problem_->AddResidualBlock(obstacle_[i].get(), nullptr, pose(i)));
      }
    }
    built_segments_ = n;
    built_final_goal_ = b.final_goal;
  }

  void Costs(double total) {
    double obstacle = 0.0;
    for (const ceres::ResidualBlockId id : obstacle_ids_) {
      double cost = 0.0;
      problem_->EvaluateResidualBlock(id, false, &cost, nullptr, nullptr);
      obstacle += 2.0 * cost;
    }
    band_->cost = total;
    band_->obstacle_cost = obstacle;
  }

  TebConfig config_;
  TebBand* band_;
  std::vector<std::unique_ptr<ceres::CostFunction>> segment_, acceleration_, obstacle_;
  std::unique_ptr<ceres::CostFunction> start_, goal_;
  std::unique_ptr<ceres::Problem> problem_;
  std::vector<ceres::ResidualBlockId> obstacle_ids_;
  std::vector<Eigen::Vector2d> backup_poses_;
  std::vector<double> backup_times_;
  ceres::Solver::Options options_;
  int built_segments_{-1};
  bool built_final_goal_{false};
};

TebSolver::TebSolver(const TebConfig& config, TebBand* band)
    : impl_(std::make_unique<Impl>(config, band)) {}
TebSolver::~TebSolver() = default;
TebSolveOutcome TebSolver::Solve() noexcept { return impl_->Solve(); }

}  // namespace dgap::baselines
