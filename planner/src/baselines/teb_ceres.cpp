// SPDX-License-Identifier: MIT
// The TEB band as a sparse nonlinear least-squares problem on Ceres: positions and intervals
// as parameter blocks, every soft term of teb_local_planner's graph (time optimality, velocity,
// acceleration, obstacle distance) as a residual block sqrt(weight)·penalty, hand-written
// derivatives (teb_terms.hpp). Levenberg-Marquardt like the original's g2o setup.
#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>

#include "teb_band.hpp"
#include "teb_ceres_common.hpp"
#include "teb_terms.hpp"

namespace dgap::baselines {
namespace {

/// Each parameter block is one pose with the interval after it, (x_i, y_i, ΔT_i), for
/// i = 0..n (x_0, y_0 held by a subset manifold, the last block constant, its ΔT unused): few
/// blocks, as Ceres' cost is mostly per block.
constexpr int kBlock = 3;

/// Copies a term's Jacobian of one position (2 columns) into columns `col`, `col + 1` of a
/// block Jacobian with kBlock columns, rows from `row`.
void ScatterPosition(const double* j, int rows, int row, int col, double* block) {
  if (block == nullptr) return;
  for (int r = 0; r < rows; ++r) {
    block[(row + r) * kBlock + col] = j[2 * r];
    block[(row + r) * kBlock + col + 1] = j[2 * r + 1];
  }
}

/// Copies a term's Jacobian of one interval (1 column) into column 2 of a block Jacobian.
void ScatterInterval(const double* j, int rows, int row, double* block) {
  if (block == nullptr) return;
  for (int r = 0; r < rows; ++r) block[(row + r) * kBlock + 2] += j[r];
}

using TermConstants = teb_terms::Constants;

/// The terms of pose i (0 < i < n) on blocks i−1, i, i+1 (teb_terms.hpp, hand-written
/// Jacobians): the segment i−1 → i (5 residuals), the acceleration at i (2), the obstacle
/// points associated with i (capacity, the unused ones zero) and, for i = 1, the start
/// acceleration from the measured velocity (2).
class PoseCost final : public ceres::CostFunction {
 public:
  PoseCost(const TermConstants& c, const Eigen::Vector2d* points, const int* count,
           const Eigen::Vector2d* v_start, const double* obstacle_scale)
      : c_(c), points_(points), count_(count), v_start_(v_start), scale_(obstacle_scale) {
    set_num_residuals(7 + c.ObstacleRows() + (v_start ? 2 : 0));
    for (int b = 0; b < 3; ++b) mutable_parameter_block_sizes()->push_back(kBlock);
  }
  bool Evaluate(const double* const* x, double* r, double** j) const override {
    const double* a = x[0];
    const double* b = x[1];
    const double* c = x[2];
    double* ja = j ? j[0] : nullptr;
    double* jb = j ? j[1] : nullptr;
    double* jc = j ? j[2] : nullptr;
    const int rows = num_residuals();
    for (double* block : {ja, jb, jc}) {
      if (block) std::fill(block, block + rows * kBlock, 0.0);
    }
    const bool jac = j != nullptr;
    double j1[10], j2[10], j3[4], jt1[5], jt2[2];
    teb_terms::Segment(c_.segment, a, b, a[2], r, jac ? j1 : nullptr, jac ? j2 : nullptr,
                       jac ? jt1 : nullptr);
    ScatterPosition(j1, 5, 0, 0, ja);
    ScatterInterval(jt1, 5, 0, ja);
    ScatterPosition(j2, 5, 0, 0, jb);
    teb_terms::Acceleration(c_.sqrt_acceleration, c_.acceleration_limit, a, b, c, a[2], b[2], r + 5,
                            jac ? j1 : nullptr, jac ? j2 : nullptr, jac ? j3 : nullptr,
                            jac ? jt1 : nullptr, jac ? jt2 : nullptr);
    ScatterPosition(j1, 2, 5, 0, ja);
    ScatterInterval(jt1, 2, 5, ja);
    ScatterPosition(j2, 2, 5, 0, jb);
    ScatterInterval(jt2, 2, 5, jb);
    ScatterPosition(j3, 2, 5, 0, jc);
    const int k = c_.capacity;
    if (k > 0) {
      // Eigen::Vector2d is two packed doubles, so the points are x0, y0, x1, y1, ...
      double jo[64];
      teb_terms::Obstacles(c_.sqrt_obstacle * std::sqrt(*scale_), c_.clearance, k, *count_,
                           points_->data(), b, r + 7, jac ? jo : nullptr);
      ScatterPosition(jo, k, 7, 0, jb);
      if (c_.sqrt_inflation > 0.0) {
        teb_terms::Obstacles(c_.sqrt_inflation, c_.inflation_clearance, k, *count_, points_->data(),
                             b, r + 7 + k, jac ? jo : nullptr);
        ScatterPosition(jo, k, 7 + k, 0, jb);
      }
    }
    const int s = 7 + c_.ObstacleRows();
    if (v_start_) {
      teb_terms::StartAcceleration(c_.sqrt_acceleration, c_.acceleration_limit, v_start_->data(), a,
                                   b, a[2], r + s, jac ? j1 : nullptr, jac ? j2 : nullptr,
                                   jac ? jt1 : nullptr);
      ScatterPosition(j1, 2, s, 0, ja);
      ScatterInterval(jt1, 2, s, ja);
      ScatterPosition(j2, 2, s, 0, jb);
    }
    return true;
  }

 private:
  TermConstants c_;
  const Eigen::Vector2d* points_;  ///< capacity entries
  const int* count_;
  const Eigen::Vector2d* v_start_;  ///< only for pose 1
  const double* scale_;             ///< the band's obstacle_weight_scale
};
static_assert(sizeof(Eigen::Vector2d) == 2 * sizeof(double));

/// The last segment n−1 → n on blocks n−1, n (5 residuals) and, at the global goal, the stop
/// there (2).
class EndCost final : public ceres::CostFunction {
 public:
  EndCost(const TermConstants& c, bool final_goal) : c_(c), final_goal_(final_goal) {
    set_num_residuals(final_goal ? 7 : 5);
    for (int b = 0; b < 2; ++b) mutable_parameter_block_sizes()->push_back(kBlock);
  }
  bool Evaluate(const double* const* x, double* r, double** j) const override {
    const double* a = x[0];
    const double* b = x[1];
    double* ja = j ? j[0] : nullptr;
    double* jb = j ? j[1] : nullptr;
    const int rows = num_residuals();
    for (double* block : {ja, jb}) {
      if (block) std::fill(block, block + rows * kBlock, 0.0);
    }
    const bool jac = j != nullptr;
    double j1[10], j2[10], jt[5];
    teb_terms::Segment(c_.segment, a, b, a[2], r, jac ? j1 : nullptr, jac ? j2 : nullptr,
                       jac ? jt : nullptr);
    ScatterPosition(j1, 5, 0, 0, ja);
    ScatterInterval(jt, 5, 0, ja);
    ScatterPosition(j2, 5, 0, 0, jb);
    if (final_goal_) {
      teb_terms::GoalAcceleration(c_.sqrt_acceleration, c_.acceleration_limit, a, b, a[2], r + 5,
                                  jac ? j1 : nullptr, jac ? j2 : nullptr, jac ? jt : nullptr);
      ScatterPosition(j1, 2, 5, 0, ja);
      ScatterInterval(jt, 2, 5, ja);
      ScatterPosition(j2, 2, 5, 0, jb);
    }
    return true;
  }

 private:
  TermConstants c_;
  bool final_goal_;
};

}  // namespace

TebBand::TebBand(const TebConfig& config) {
  const auto n = static_cast<std::size_t>(config.max_samples);
  poses.reserve(n);
  time_diffs.reserve(n);
  yaws.reserve(n);
  obstacles.assign(n * static_cast<std::size_t>(config.obstacles_per_pose),
                   Eigen::Vector2d::Zero());
  obstacle_count.assign(n, 0);
}

double TebBand::Duration() const {
  double t = 0.0;
  for (const double dt : time_diffs) t += dt;
  return t;
}

namespace {

/// Σ of the squared residuals of one obstacle term over the band's free poses.
double SquaredObstacleResiduals(const TebBand& b, double sqrt_weight, double clearance, int k) {
  double sum = 0.0;
  double r[32];
  for (int i = 1; i < b.segments() && k > 0; ++i) {
    teb_terms::Obstacles(sqrt_weight, clearance, k, b.obstacle_count[i],
                         b.obstacles[static_cast<std::size_t>(i) * k].data(), b.poses[i].data(), r,
                         nullptr);
    for (int j = 0; j < k; ++j) sum += r[j] * r[j];
  }
  return sum;
}

}  // namespace

double TebBand::ObstacleCost(const teb_terms::Constants& c) const {
  double sum = SquaredObstacleResiduals(*this, c.sqrt_obstacle * std::sqrt(obstacle_weight_scale),
                                        c.clearance, c.capacity);
  if (c.sqrt_inflation > 0.0) {
    sum += SquaredObstacleResiduals(*this, c.sqrt_inflation, c.inflation_clearance, c.capacity);
  }
  return sum;
}

class CeresBackend final : public TebSolver::Backend {
 public:
  CeresBackend(const TebConfig& config, TebBand* band) : config_(config), band_(band) {
    const int n = config.max_samples;
    const int k = config.obstacles_per_pose;
    const TermConstants c = teb_terms::ConstantsOf(config);
    for (int i = 0; i < n; ++i) {
      pose_.emplace_back(new PoseCost(c, band->obstacles.data() + static_cast<std::size_t>(i) * k,
                                      band->obstacle_count.data() + i,
                                      i == 1 ? &band->v_start : nullptr,
                                      &band->obstacle_weight_scale));
    }
    end_[0].reset(new EndCost(c, false));
    end_[1].reset(new EndCost(c, true));
    start_manifold_ = std::make_unique<ceres::SubsetManifold>(kBlock, std::vector<int>{0, 1});
    state_.assign(static_cast<std::size_t>(n) * kBlock, 0.0);
    constants_ = c;

    options_ = teb_ceres::SolverOptions(config.no_inner_iterations);
  }

  TebSolveOutcome Solve() noexcept override {
    TebSolveOutcome outcome;
    TebBand& b = *band_;
    if (b.segments() < 1) return outcome;
    try {
      Build();
      Pack();
      ceres::Solver::Summary summary;
      ceres::Solve(options_, problem_.get(), &summary);
      outcome.status = teb_ceres::ToStatus(summary);
      outcome.iterations = std::max(0, static_cast<int>(summary.iterations.size()) - 1);
      const bool finite =
          std::all_of(state_.begin(), state_.end(), [](double v) { return std::isfinite(v); });
      if (finite && summary.IsSolutionUsable()) {
        Unpack();
      } else {
        outcome.status = SolveStatus::kFailed;  // the band is left as it was
      }
      Costs(2.0 * summary.final_cost);
    } catch (...) {
      outcome.status = SolveStatus::kFailed;
    }
    return outcome;
  }

 private:
  /// (Re)builds the Problem when the band's shape changed; otherwise keeps it: the blocks
  /// point into state_, whose address never changes.
  void Build() {
    TebBand& b = *band_;
    const int n = b.segments();
    if (problem_ && built_segments_ == n && built_final_goal_ == b.final_goal) return;
    problem_ = teb_ceres::NewProblem();
    auto block = [&](int i) { return state_.data() + static_cast<std::ptrdiff_t>(i) * kBlock; };
    for (int i = 0; i <= n; ++i) problem_->AddParameterBlock(block(i), kBlock);
    problem_->SetManifold(block(0), start_manifold_.get());
    // A lower bound makes Ceres add a projected line search to each step (a quarter of the
    // instructions); an unbounded interval (clamped, or multiplicative ΔT·exp(δ)) measured
    // faster but converged worse in 5 iterations: our hospital 13/11/1 against 18/5/2.
    for (int i = 0; i < n; ++i) {
      problem_->SetParameterLowerBound(block(i), 2, TebBand::kMinTimeDiff);
    }
    problem_->SetParameterBlockConstant(block(n));
    for (int i = 1; i < n; ++i) {
      problem_->AddResidualBlock(pose_[i].get(), nullptr, block(i - 1), block(i), block(i + 1));
    }
    problem_->AddResidualBlock(end_[b.final_goal ? 1 : 0].get(), nullptr, block(n - 1), block(n));
    built_segments_ = n;
    built_final_goal_ = b.final_goal;
  }

  void Pack() {
    const TebBand& b = *band_;
    const int n = b.segments();
    for (int i = 0; i <= n; ++i) {
      double* s = state_.data() + static_cast<std::ptrdiff_t>(i) * kBlock;
      s[0] = b.poses[i].x();
      s[1] = b.poses[i].y();
      s[2] = i < n ? b.time_diffs[i] : 0.0;
    }
  }

  void Unpack() {
    TebBand& b = *band_;
    const int n = b.segments();
    for (int i = 0; i <= n; ++i) {
      const double* s = state_.data() + static_cast<std::ptrdiff_t>(i) * kBlock;
      if (i > 0 && i < n) b.poses[i] = {s[0], s[1]};
      if (i < n) b.time_diffs[i] = s[2];
    }
  }

  void Costs(double total) {
    band_->cost = total;
    band_->obstacle_cost = band_->ObstacleCost(constants_);
  }

  TebConfig config_;
  TebBand* band_;
  std::vector<std::unique_ptr<ceres::CostFunction>> pose_;
  std::unique_ptr<ceres::CostFunction> end_[2];      ///< without and with the stop at the goal
  std::unique_ptr<ceres::Manifold> start_manifold_;  ///< p_0 fixed, ΔT_0 free
  std::unique_ptr<ceres::Problem> problem_;
  std::vector<double> state_;  ///< kBlock entries per pose
  TermConstants constants_{};
  ceres::Solver::Options options_;
  int built_segments_{-1};
  bool built_final_goal_{false};
};

std::unique_ptr<TebSolver::Backend> MakeCeresTebBackend(const TebConfig& config, TebBand* band) {
  return std::make_unique<CeresBackend>(config, band);
}

}  // namespace dgap::baselines
