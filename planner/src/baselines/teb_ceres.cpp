// SPDX-License-Identifier: MIT
// The TEB band as a sparse nonlinear least-squares problem on Ceres: positions and intervals
// as parameter blocks, every soft term of teb_local_planner's graph (time optimality, velocity,
// acceleration, obstacle distance) as a residual block sqrt(weight)·penalty, hand-written
// derivatives (teb_terms.hpp). Levenberg-Marquardt like the original's g2o setup.
#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>

#include "teb_band.hpp"
#include "teb_terms.hpp"

namespace dgap::baselines {
namespace {

/// The terms of teb_terms.hpp as Ceres cost functions with hand-written Jacobians (autodiff
/// cost most of a solve's evaluation time).
class SegmentCost final : public ceres::SizedCostFunction<5, 2, 2, 1> {
 public:
  explicit SegmentCost(const teb_terms::SegmentWeights& w) : w_(w) {}
  bool Evaluate(const double* const* x, double* r, double** j) const override {
    teb_terms::Segment(w_, x[0], x[1], x[2][0], r, j ? j[0] : nullptr, j ? j[1] : nullptr,
                       j ? j[2] : nullptr);
    return true;
  }

 private:
  teb_terms::SegmentWeights w_;
};

class AccelerationCost final : public ceres::SizedCostFunction<2, 2, 2, 2, 1, 1> {
 public:
  AccelerationCost(double sqrt_weight, double limit) : sqrt_weight_(sqrt_weight), limit_(limit) {}
  bool Evaluate(const double* const* x, double* r, double** j) const override {
    auto jac = [&](int i) { return j ? j[i] : nullptr; };
    teb_terms::Acceleration(sqrt_weight_, limit_, x[0], x[1], x[2], x[3][0], x[4][0], r, jac(0),
                            jac(1), jac(2), jac(3), jac(4));
    return true;
  }

 private:
  double sqrt_weight_, limit_;
};

class StartAccelerationCost final : public ceres::SizedCostFunction<2, 2, 2, 1> {
 public:
  StartAccelerationCost(double sqrt_weight, double limit, const Eigen::Vector2d* v_start)
      : sqrt_weight_(sqrt_weight), limit_(limit), v_start_(v_start) {}
  bool Evaluate(const double* const* x, double* r, double** j) const override {
    auto jac = [&](int i) { return j ? j[i] : nullptr; };
    teb_terms::StartAcceleration(sqrt_weight_, limit_, v_start_->data(), x[0], x[1], x[2][0], r,
                                 jac(0), jac(1), jac(2));
    return true;
  }

 private:
  double sqrt_weight_, limit_;
  const Eigen::Vector2d* v_start_;
};

class GoalAccelerationCost final : public ceres::SizedCostFunction<2, 2, 2, 1> {
 public:
  GoalAccelerationCost(double sqrt_weight, double limit)
      : sqrt_weight_(sqrt_weight), limit_(limit) {}
  bool Evaluate(const double* const* x, double* r, double** j) const override {
    auto jac = [&](int i) { return j ? j[i] : nullptr; };
    teb_terms::GoalAcceleration(sqrt_weight_, limit_, x[0], x[1], x[2][0], r, jac(0), jac(1),
                                jac(2));
    return true;
  }

 private:
  double sqrt_weight_, limit_;
};

/// The obstacle points associated with one pose: K residuals, the unused ones zero.
class ObstacleCost final : public ceres::CostFunction {
 public:
  ObstacleCost(double sqrt_weight, double clearance, int capacity, const Eigen::Vector2d* points,
               const int* count)
      : sqrt_weight_(sqrt_weight),
        clearance_(clearance),
        capacity_(capacity),
        points_(points),
        count_(count) {
    set_num_residuals(capacity);
    mutable_parameter_block_sizes()->push_back(2);
  }
  bool Evaluate(const double* const* x, double* r, double** j) const override {
    // Eigen::Vector2d is two packed doubles, so the points are x0, y0, x1, y1, ...
    teb_terms::Obstacles(sqrt_weight_, clearance_, capacity_, *count_, points_->data(), x[0], r,
                         j ? j[0] : nullptr);
    return true;
  }

 private:
  double sqrt_weight_, clearance_;
  int capacity_;
  const Eigen::Vector2d* points_;  ///< capacity entries
  const int* count_;
};
static_assert(sizeof(Eigen::Vector2d) == 2 * sizeof(double));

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
    const teb_terms::SegmentWeights segment{w_time, w_vel, v_limit,
                                            std::sqrt(config.weight_shortest_path)};
    for (int i = 0; i < n; ++i) {
      segment_.emplace_back(new SegmentCost(segment));
      acceleration_.emplace_back(new AccelerationCost(w_acc, a_limit));
      if (k > 0) {
        obstacle_.emplace_back(new ObstacleCost(
            w_obst, clearance, k, band->obstacles.data() + static_cast<std::size_t>(i) * k,
            band->obstacle_count.data() + i));
      }
    }
    start_.reset(new StartAccelerationCost(w_acc, a_limit, &band->v_start));
    goal_.reset(new GoalAccelerationCost(w_acc, a_limit));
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
