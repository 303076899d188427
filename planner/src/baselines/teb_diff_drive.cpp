// SPDX-License-Identifier: MIT
// The diff_drive TEB band on Ceres: poses (x, y, θ) with the interval after each, the edges of
// teb_local_planner's graph for a differential-drive robot as residual blocks
// sqrt(weight)·penalty. Unlike the holonomic terms (teb_terms.hpp) these carry headings through
// sines, cosines and angle wraps, so their derivatives are Ceres' automatic ones (the original
// takes numeric ones for every edge but the kinematics and time edges); the obstacle term is the
// holonomic one on the position. Levenberg-Marquardt with the holonomic Ceres backend's options.
#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>

#include "dgap/angles.hpp"
#include "teb_band.hpp"
#include "teb_ceres_common.hpp"
#include "teb_terms.hpp"

namespace dgap::baselines {
namespace {

/// One parameter block per pose, (x_i, y_i, θ_i, ΔT_i), i = 0..n: x_0, y_0, θ_0 held by a subset
/// manifold, the last block constant (the local goal pose; its ΔT unused).
constexpr int kBlock = 4;

/// The limits and weights of the diff-drive edges.
struct DiffDriveConstants {
  double sqrt_time;            ///< sqrt(weight_optimaltime)
  double sqrt_vel_x;           ///< sqrt(weight_max_vel_x)
  double sqrt_vel_theta;       ///< sqrt(weight_max_vel_theta)
  double sqrt_path;            ///< sqrt(weight_shortest_path)
  double sqrt_nh;              ///< sqrt(weight_kinematics_nh)
  double sqrt_forward;         ///< sqrt(weight_kinematics_forward_drive)
  double sqrt_acc_x;           ///< sqrt(weight_acc_lim_x)
  double sqrt_acc_theta;       ///< sqrt(weight_acc_lim_theta)
  double max_vel_x;            ///< [m/s]
  double max_vel_x_backwards;  ///< [m/s]
  double max_vel_theta;        ///< [rad/s]
  double acc_lim_x;            ///< [m/s²]
  double acc_lim_theta;        ///< [rad/s²]
  double epsilon;              ///< penalty_epsilon
};

DiffDriveConstants DiffDriveConstantsOf(const TebConfig& c) {
  return {.sqrt_time = std::sqrt(c.weight_optimaltime),
          .sqrt_vel_x = std::sqrt(c.weight_max_vel_x),
          .sqrt_vel_theta = std::sqrt(c.weight_max_vel_theta),
          .sqrt_path = std::sqrt(c.weight_shortest_path),
          .sqrt_nh = std::sqrt(c.weight_kinematics_nh),
          .sqrt_forward = std::sqrt(c.weight_kinematics_forward_drive),
          .sqrt_acc_x = std::sqrt(c.weight_acc_lim_x),
          .sqrt_acc_theta = std::sqrt(c.weight_acc_lim_theta),
          .max_vel_x = c.max_vel_x,
          .max_vel_x_backwards = c.max_vel_x_backwards,
          .max_vel_theta = c.max_vel_theta,
          .acc_lim_x = c.acc_lim_x,
          .acc_lim_theta = c.acc_lim_theta,
          .epsilon = c.penalty_epsilon};
}

/// teb_local_planner's penaltyBoundToInterval(x, lo, hi, ε): 0 on [lo + ε, hi − ε], linear
/// outside.
template <class T>
T PenaltyInterval(const T& x, double lo, double hi, double epsilon) {
  if (x < T(lo + epsilon)) return T(lo + epsilon) - x;
  if (x <= T(hi - epsilon)) return T(0.0);
  return x - T(hi - epsilon);
}

/// max(0, x) (teb_local_planner's penaltyBoundFromBelow(−x, 0, 0)).
template <class T>
T Positive(const T& x) {
  return x > T(0.0) ? x : T(0.0);
}

/// θ_b − θ_a wrapped into [−π, π]: a whole number of turns subtracted, chosen on the values,
/// so the derivative is that of the plain difference.
template <class T>
T AngleDifference(const T& a, const T& b) {
  const T d = b - a;
  return d - T(kTwoPi * std::round(ceres::internal::AsScalar(d) / kTwoPi));
}

/// teb_local_planner's velocity of a segment a → b: v = σ(100·Δp·h_a)·|Δp|/ΔT with σ(x) =
/// x/(1 + |x|) (a smooth sign), ω = wrap(θ_b − θ_a)/ΔT; `along` = Δp·h_a.
template <class T>
void SegmentVelocity(const T* a, const T* b, const T& cos_a, const T& sin_a, T* v, T* w, T* along) {
  using std::abs, std::sqrt;
  const T dx = b[0] - a[0];
  const T dy = b[1] - a[1];
  const T d2 = dx * dx + dy * dy;
  // At Δp = 0 the norm has no derivative; its value 0 is all the turn in place needs.
  const T dist = d2 > T(1e-18) ? sqrt(d2) : T(0.0);
  *along = dx * cos_a + dy * sin_a;
  const T s = T(100.0) * *along;
  *v = s / (T(1.0) + abs(s)) * dist / a[3];
  *w = AngleDifference(a[2], b[2]) / a[3];
}

template <class T>
void SegmentVelocity(const T* a, const T* b, T* v, T* w) {
  using std::cos, std::sin;
  T along;
  SegmentVelocity(a, b, T(cos(a[2])), T(sin(a[2])), v, w, &along);
}

/// The segment i → i+1 on blocks i, i+1, 7 residuals: time sqrt(w_t)·ΔT; speed v outside
/// [−max_vel_x_backwards, max_vel_x] and yaw rate outside ±max_vel_theta (EdgeVelocity); the
/// shortest-path term per axis; the non-holonomic error (cos θ_i + cos θ_{i+1})·Δy −
/// (sin θ_i + sin θ_{i+1})·Δx and the backward motion max(0, −Δp·h_i)
/// (EdgeKinematicsDiffDrive; signed rather than |·|: the same cost, smooth at 0).
struct SegmentTerm {
  template <class T>
  bool operator()(const T* a, const T* b, T* r) const {
    using std::cos, std::sin;
    const DiffDriveConstants& c = constants;
    const T cos_a = cos(a[2]), sin_a = sin(a[2]);
    T v, w, along;
    SegmentVelocity(a, b, cos_a, sin_a, &v, &w, &along);
    const T dx = b[0] - a[0];
    const T dy = b[1] - a[1];
    r[0] = T(c.sqrt_time) * a[3];
    r[1] = T(c.sqrt_vel_x) * PenaltyInterval(v, -c.max_vel_x_backwards, c.max_vel_x, c.epsilon);
    r[2] = T(c.sqrt_vel_theta) * PenaltyInterval(w, -c.max_vel_theta, c.max_vel_theta, c.epsilon);
    r[3] = T(c.sqrt_path) * dx;
    r[4] = T(c.sqrt_path) * dy;
    r[5] = T(c.sqrt_nh) * ((cos_a + cos(b[2])) * dy - (sin_a + sin(b[2])) * dx);
    r[6] = T(c.sqrt_forward) * Positive(-along);
    return true;
  }
  DiffDriveConstants constants;
};

/// Linear and angular acceleration at pose i+1 between segments i and i+1 on blocks i, i+1,
/// i+2 (EdgeAcceleration): 2(v₂ − v₁)/(ΔT₁ + ΔT₂) beyond acc_lim_x, the same of ω beyond
/// acc_lim_theta.
struct AccelerationTerm {
  template <class T>
  bool operator()(const T* a, const T* b, const T* c, T* r) const {
    const DiffDriveConstants& k = constants;
    T v1, w1, v2, w2;
    SegmentVelocity(a, b, &v1, &w1);
    SegmentVelocity(b, c, &v2, &w2);
    const T scale = T(2.0) / (a[3] + b[3]);
    r[0] =
        T(k.sqrt_acc_x) * PenaltyInterval((v2 - v1) * scale, -k.acc_lim_x, k.acc_lim_x, k.epsilon);
    r[1] = T(k.sqrt_acc_theta) *
           PenaltyInterval((w2 - w1) * scale, -k.acc_lim_theta, k.acc_lim_theta, k.epsilon);
    return true;
  }
  DiffDriveConstants constants;
};

/// The acceleration of the first segment from the measured (v, ω) (EdgeAccelerationStart) or
/// of the last one to rest at the final goal (EdgeAccelerationGoal, `from` null), on the
/// segment's two blocks.
struct EndAccelerationTerm {
  template <class T>
  bool operator()(const T* a, const T* b, T* r) const {
    const DiffDriveConstants& k = constants;
    T v, w;
    SegmentVelocity(a, b, &v, &w);
    const T dv = from ? v - T((*from)[0]) : -v;
    const T dw = from ? w - T((*from)[1]) : -w;
    r[0] = T(k.sqrt_acc_x) * PenaltyInterval(dv / a[3], -k.acc_lim_x, k.acc_lim_x, k.epsilon);
    r[1] = T(k.sqrt_acc_theta) *
           PenaltyInterval(dw / a[3], -k.acc_lim_theta, k.acc_lim_theta, k.epsilon);
    return true;
  }
  DiffDriveConstants constants;
  const Eigen::Vector2d* from;  ///< the band's vw_start, or null at the goal
};

/// The obstacle (and inflation) term of one pose, on its position: teb_terms::Obstacles with
/// its hand-written Jacobian, scattered into the first two columns of the pose's block.
class ObstacleTerm final : public ceres::CostFunction {
 public:
  ObstacleTerm(const teb_terms::Constants& c, const Eigen::Vector2d* points, const int* count,
               const double* obstacle_scale)
      : c_(c), points_(points), count_(count), scale_(obstacle_scale) {
    set_num_residuals(c.ObstacleRows());
    mutable_parameter_block_sizes()->push_back(kBlock);
  }
  bool Evaluate(const double* const* x, double* r, double** j) const override {
    const int k = c_.capacity;
    double jo[64];
    double* block = j ? j[0] : nullptr;
    if (block) std::fill(block, block + num_residuals() * kBlock, 0.0);
    auto scatter = [&](int row) {
      if (!block) return;
      for (int q = 0; q < k; ++q) {
        block[(row + q) * kBlock] = jo[2 * q];
        block[(row + q) * kBlock + 1] = jo[2 * q + 1];
      }
    };
    teb_terms::Obstacles(c_.sqrt_obstacle * std::sqrt(*scale_), c_.clearance, k, *count_,
                         points_->data(), x[0], r, block ? jo : nullptr);
    scatter(0);
    if (c_.sqrt_inflation > 0.0) {
      teb_terms::Obstacles(c_.sqrt_inflation, c_.inflation_clearance, k, *count_, points_->data(),
                           x[0], r + k, block ? jo : nullptr);
      scatter(k);
    }
    return true;
  }

 private:
  teb_terms::Constants c_;
  const Eigen::Vector2d* points_;  ///< capacity entries
  const int* count_;
  const double* scale_;  ///< the band's obstacle_weight_scale
};

class DiffDriveBackend final : public TebSolver::Backend {
 public:
  DiffDriveBackend(const TebConfig& config, TebBand* band) : band_(band) {
    const int n = config.max_samples;
    const int k = config.obstacles_per_pose;
    const DiffDriveConstants c = DiffDriveConstantsOf(config);
    constants_ = teb_terms::ConstantsOf(config);
    for (int i = 0; i < n; ++i) {
      segment_.emplace_back(
          new ceres::AutoDiffCostFunction<SegmentTerm, 7, kBlock, kBlock>(new SegmentTerm{c}));
      acceleration_.emplace_back(
          new ceres::AutoDiffCostFunction<AccelerationTerm, 2, kBlock, kBlock, kBlock>(
              new AccelerationTerm{c}));
      if (k > 0) {
        obstacle_.emplace_back(
            new ObstacleTerm(constants_, band->obstacles.data() + static_cast<std::size_t>(i) * k,
                             band->obstacle_count.data() + i, &band->obstacle_weight_scale));
      }
    }
    start_.reset(new ceres::AutoDiffCostFunction<EndAccelerationTerm, 2, kBlock, kBlock>(
        new EndAccelerationTerm{c, &band->vw_start}));
    goal_.reset(new ceres::AutoDiffCostFunction<EndAccelerationTerm, 2, kBlock, kBlock>(
        new EndAccelerationTerm{c, nullptr}));
    start_manifold_ = std::make_unique<ceres::SubsetManifold>(kBlock, std::vector<int>{0, 1, 2});
    state_.assign(static_cast<std::size_t>(n) * kBlock, 0.0);

    options_ = teb_ceres::SolverOptions(config.no_inner_iterations);
  }

  TebSolveOutcome Solve() noexcept override {
    TebSolveOutcome outcome;
    TebBand& b = *band_;
    if (b.segments() < 1 || b.yaws.size() != b.poses.size()) return outcome;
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
      b.cost = 2.0 * summary.final_cost;
      b.obstacle_cost = b.ObstacleCost(constants_);
    } catch (const std::exception&) {
      outcome.status = SolveStatus::kFailed;
    }
    return outcome;
  }

 private:
  /// (Re)builds the Problem when the band's shape changed; the blocks point into state_.
  void Build() {
    TebBand& b = *band_;
    const int n = b.segments();
    if (problem_ && built_segments_ == n && built_final_goal_ == b.final_goal) return;
    problem_ = teb_ceres::NewProblem();
    auto block = [&](int i) { return state_.data() + static_cast<std::ptrdiff_t>(i) * kBlock; };
    for (int i = 0; i <= n; ++i) problem_->AddParameterBlock(block(i), kBlock);
    problem_->SetManifold(block(0), start_manifold_.get());
    for (int i = 0; i < n; ++i)
      problem_->SetParameterLowerBound(block(i), 3, TebBand::kMinTimeDiff);
    problem_->SetParameterBlockConstant(block(n));
    for (int i = 0; i < n; ++i) {
      problem_->AddResidualBlock(segment_[i].get(), nullptr, block(i), block(i + 1));
    }
    for (int i = 1; i < n; ++i) {
      problem_->AddResidualBlock(acceleration_[i].get(), nullptr, block(i - 1), block(i),
                                 block(i + 1));
      if (!obstacle_.empty()) problem_->AddResidualBlock(obstacle_[i].get(), nullptr, block(i));
    }
    problem_->AddResidualBlock(start_.get(), nullptr, block(0), block(1));
    if (b.final_goal) problem_->AddResidualBlock(goal_.get(), nullptr, block(n - 1), block(n));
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
      s[2] = b.yaws[i];
      s[3] = i < n ? std::max(b.time_diffs[i], TebBand::kMinTimeDiff) : 0.0;
    }
  }

  void Unpack() {
    TebBand& b = *band_;
    const int n = b.segments();
    for (int i = 0; i <= n; ++i) {
      const double* s = state_.data() + static_cast<std::ptrdiff_t>(i) * kBlock;
      if (i > 0 && i < n) {
        b.poses[i] = {s[0], s[1]};
        b.yaws[i] = std::atan2(std::sin(s[2]), std::cos(s[2]));
      }
      if (i < n) b.time_diffs[i] = s[3];
    }
  }

  TebBand* band_;
  teb_terms::Constants constants_{};
  std::vector<std::unique_ptr<ceres::CostFunction>> segment_, acceleration_, obstacle_;
  std::unique_ptr<ceres::CostFunction> start_, goal_;
  std::unique_ptr<ceres::Manifold> start_manifold_;  ///< x_0, y_0, θ_0 fixed, ΔT_0 free
  std::unique_ptr<ceres::Problem> problem_;
  std::vector<double> state_;  ///< kBlock entries per pose
  ceres::Solver::Options options_;
  int built_segments_{-1};
  bool built_final_goal_{false};
};

}  // namespace

std::unique_ptr<TebSolver::Backend> MakeDiffDriveTebBackend(const TebConfig& config,
                                                            TebBand* band) {
  return std::make_unique<DiffDriveBackend>(config, band);
}

}  // namespace dgap::baselines
