// SPDX-License-Identifier: MIT
// The TEB band on a banded Levenberg-Marquardt solver (teb.solver: banded): the same variables
// and residuals as the Ceres backend (teb_ceres.cpp, terms from teb_terms.hpp), but JᵀJ is
// assembled straight into a band matrix (every residual block touches poses i−1, i, i+1) and
// factored by a banded LDLᵀ in O(n·w²): no sparse symbolic analysis, no per-call allocation.
// The iteration follows Ceres' trust-region LM (radius update on the gain ratio, the same
// tolerances and Jacobi-scaled damping). The bound ΔT ≥ kMinTimeDiff is kept by an active set:
// an interval at its bound whose gradient points outward is held for the step, the others are
// solved for, and the step is projected onto the box.
#include "teb_banded.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "teb_band.hpp"
#include "teb_terms.hpp"

namespace dgap::baselines {

BandedSpdMatrix::BandedSpdMatrix(int capacity, int bandwidth)
    : capacity_(capacity),
      w_(bandwidth),
      a_(static_cast<std::size_t>(capacity) * (bandwidth + 1), 0.0) {}

void BandedSpdMatrix::Reset(int n) {
  n_ = std::min(n, capacity_);
  // All-zero bytes are +0.0: the same entries as a fill, in one memset.
  std::memset(a_.data(), 0, sizeof(double) * static_cast<std::size_t>(n_) * (w_ + 1));
}

double BandedSpdMatrix::Get(int r, int c) const {
  if (r < c) std::swap(r, c);
  return r - c <= w_ ? At(r, c) : 0.0;
}

void BandedSpdMatrix::FixVariable(int j) {
  for (int c = std::max(0, j - w_); c < j; ++c) At(j, c) = 0.0;
  for (int r = j + 1; r <= std::min(n_ - 1, j + w_); ++r) At(r, j) = 0.0;
  At(j, j) = 1.0;
}

namespace {

/// y = A·x on the band storage (entry (r, c) at a[c·w + r]) for half-bandwidth W > 0 known at
/// compile time, or w otherwise: column by column, y_c += a_cc·x_c then, r ascending,
/// y_r += a_rc·x_c and y_c += a_rc·x_r (each entry of y receives its terms in this order).
template <int W>
void MultiplyBand(const double* a, int n, int runtime_w, const double* x, double* y) {
  const int w = W > 0 ? W : runtime_w;
  std::memset(y, 0, sizeof(double) * static_cast<std::size_t>(n));
  for (int c = 0; c < n; ++c) {
    const double* column = a + static_cast<std::size_t>(c) * w;  // column[r] = entry (r, c)
    y[c] += column[c] * x[c];
    if (W > 0 && c + W < n) {  // interior column: W entries below the diagonal
      for (int q = 1; q <= W; ++q) {
        const double v = column[c + q];
        y[c + q] += v * x[c];
        y[c] += v * x[c + q];
      }
      continue;
    }
    const int last = std::min(n - 1, c + w);
    for (int r = c + 1; r <= last; ++r) {
      const double v = column[r];
      y[r] += v * x[c];
      y[c] += v * x[r];
    }
  }
}

/// Forward and back substitution with the LDLᵀ factor (storage as MultiplyBand's), in the
/// order of BandedSpdMatrix::Solve: L·z = b (k ascending), z /= D, Lᵀ·x = z (k ascending).
template <int W>
void SolveBand(const double* a, int n, int runtime_w, double* b) {
  const int w = W > 0 ? W : runtime_w;
  for (int i = 0; i < n; ++i) {
    double s = b[i];
    if (W > 0 && i >= W) {  // interior row: W entries left of the diagonal
      const double* l = a + static_cast<std::size_t>(i - W) * W + i;  // entry (i, i − W)
      for (int t = 0; t < W; ++t, l += W) s -= *l * b[i - W + t];
    } else {
      const int k0 = std::max(0, i - w);
      const double* l = a + static_cast<std::size_t>(k0) * w + i;  // entry (i, k0)
      for (int k = k0; k < i; ++k, l += w) s -= *l * b[k];
    }
    b[i] = s;
  }
  for (int i = 0; i < n; ++i) b[i] /= a[static_cast<std::size_t>(i) * (w + 1)];
  for (int i = n - 1; i >= 0; --i) {
    double s = b[i];
    const double* column = a + static_cast<std::size_t>(i) * w;  // column[k] = entry (k, i)
    if (W > 0 && i + W < n) {
      for (int q = 1; q <= W; ++q) s -= column[i + q] * b[i + q];
    } else {
      const int last = std::min(n - 1, i + w);
      for (int k = i + 1; k <= last; ++k) s -= column[k] * b[k];
    }
    b[i] = s;
  }
}

}  // namespace

void BandedSpdMatrix::Multiply(const double* x, double* y) const {
  // The TEB band's half-bandwidth (teb_banded.cpp's kBandwidth) has its own instance.
  if (w_ == 7) return MultiplyBand<7>(a_.data(), n_, w_, x, y);
  MultiplyBand<0>(a_.data(), n_, w_, x, y);
}

void BandedSpdMatrix::CopyFrom(const BandedSpdMatrix& other) {
  n_ = std::min(other.n_, capacity_);
  const auto count = static_cast<std::ptrdiff_t>(n_) * (w_ + 1);
  std::copy(other.a_.begin(), other.a_.begin() + count, a_.begin());
}

namespace {

/// The in-place band LDLᵀ of BandedSpdMatrix::Factor on its storage (entry (i, k) at
/// a[k·w + i]), for half-bandwidth w = W when W > 0 (compile-time: the interior columns' loops
/// unroll) or w otherwise. Column by column: d_j = a_jj − Σ_k l_jk² d_k,
/// l_ij = (a_ij − Σ_k l_ik l_jk d_k) / d_j, k ascending over the band (k ≥ i − w), which is all
/// the fill an LDLᵀ of a band matrix has; row j's l_jk and d_k gathered once per column.
template <int W>
bool FactorBand(double* a, int n, int runtime_w) {
  constexpr int kMaxBandwidth = 32;
  const int w = W > 0 ? W : runtime_w;
  if (w > kMaxBandwidth) return false;
  double ljk[kMaxBandwidth];
  double dk[kMaxBandwidth];
  for (int j = 0; j < n; ++j) {
    const int k0 = std::max(0, j - w);
    const int count = j - k0;
    double* diagonal = a + static_cast<std::size_t>(j) * (w + 1);
    double d = *diagonal;
    for (int t = 0; t < count; ++t) {
      const int k = k0 + t;
      ljk[t] = a[static_cast<std::size_t>(k) * w + j];
      dk[t] = a[static_cast<std::size_t>(k) * (w + 1)];
      d -= ljk[t] * ljk[t] * dk[t];
    }
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    *diagonal = d;
    double* column = a + static_cast<std::size_t>(j) * w;  // column[i] = entry (i, j)
    if (W > 0 && count == W && j + W < n) {
      // Interior column: row i = j + q meets k = k0 + q .. j − 1.
      for (int q = 1; q <= W; ++q) {
        double s = column[j + q];
        const double* l = a + static_cast<std::size_t>(k0 + q) * W + j + q;
        for (int t = q; t < W; ++t, l += W) s -= *l * ljk[t] * dk[t];
        column[j + q] = s / d;
      }
      continue;
    }
    const int last = std::min(n - 1, j + w);
    for (int i = j + 1; i <= last; ++i) {
      const int t0 = std::max(k0, i - w) - k0;
      double s = column[i];
      const double* l = a + static_cast<std::size_t>(k0 + t0) * w + i;
      for (int t = t0; t < count; ++t, l += w) s -= *l * ljk[t] * dk[t];
      column[i] = s / d;
    }
  }
  return true;
}

}  // namespace

bool BandedSpdMatrix::Factor() {
  // The TEB band's half-bandwidth (teb_banded.cpp's kBandwidth) has its own instance.
  if (w_ == 7) return FactorBand<7>(a_.data(), n_, w_);
  return FactorBand<0>(a_.data(), n_, w_);
}

void BandedSpdMatrix::Solve(double* b) const {
  if (w_ == 7) return SolveBand<7>(a_.data(), n_, w_, b);
  SolveBand<0>(a_.data(), n_, w_, b);
}

namespace {

/// Variables per pose (x, y, ΔT after it); the last pose's ΔT is unused.
constexpr int kBlock = 3;
/// Scalar half-bandwidth of JᵀJ: a residual block on poses i−1..i+1 couples variable
/// 3(i−1) with 3(i+1) + 1 at most (pose i+1's interval is not in it).
constexpr int kBandwidth = 7;

// Ceres' defaults for its trust-region Levenberg-Marquardt, which this backend follows.
constexpr double kInitialRadius = 1e4;
constexpr double kMaxRadius = 1e16;
constexpr double kMinRadius = 1e-32;
constexpr double kMinDiagonal = 1e-6;
constexpr double kMaxDiagonal = 1e32;
constexpr double kMinRelativeDecrease = 1e-3;
constexpr double kFunctionTolerance = 1e-6;
constexpr double kGradientTolerance = 1e-10;
constexpr double kParameterTolerance = 1e-8;
constexpr int kMaxConsecutiveInvalidSteps = 5;
constexpr double kSufficientDecrease = 1e-4;
constexpr double kMaxContraction = 1e-3;
constexpr double kMinContraction = 0.6;
constexpr int kMaxLineSearchIterations = 20;
constexpr double kMinLineSearchStep = 1e-9;

/// Most residuals of one term (the obstacle points of a pose: obstacles_per_pose ≤ 32).
constexpr int kMaxRows = 32;

class BandedBackend final : public TebSolver::Backend {
 public:
  BandedBackend(const TebConfig& config, TebBand* band)
      : band_(band),
        c_(teb_terms::ConstantsOf(config)),
        k_(config.obstacles_per_pose),
        max_iterations_(config.no_inner_iterations),
        hessian_(kBlock * config.max_samples, kBandwidth),
        factor_(kBlock * config.max_samples, kBandwidth) {
    const auto size = static_cast<std::size_t>(kBlock * config.max_samples);
    for (auto* v : {&x_, &candidate_, &gradient_, &scale_, &step_, &work_}) v->assign(size, 0.0);
    held_.assign(size, 0);
  }

  TebSolveOutcome Solve() noexcept override {
    TebSolveOutcome outcome;
    TebBand& b = *band_;
    n_ = b.segments();
    if (n_ < 1) return outcome;
    m_ = kBlock * n_;  // variables of poses 0..n−1; pose n is constant
    sqrt_obstacle_ = c_.sqrt_obstacle * std::sqrt(b.obstacle_weight_scale);
    Pack();
    double cost = Evaluate<true, true>(x_.data(), gradient_.data());
    if (!std::isfinite(cost)) {
      outcome.status = SolveStatus::kFailed;
      return outcome;
    }
    for (int j = 0; j < m_; ++j) {  // Ceres' Jacobi scaling, fixed at the start point
      scale_[j] = 1.0 / (1.0 + std::sqrt(std::max(hessian_.At(j, j), 0.0)));
    }
    double radius = kInitialRadius;
    double decrease_factor = 2.0;
    int invalid = 0;
    outcome.status = SolveStatus::kMaxIter;
    bool done = ProjectedGradientNorm() <= kGradientTolerance;
    if (done) outcome.status = SolveStatus::kSolved;
    auto reject = [&] {
      radius /= decrease_factor;
      decrease_factor *= 2.0;
    };
    while (!done && outcome.iterations < max_iterations_) {
      ++outcome.iterations;
      double model_change = 0.0;
      const bool valid = Step(radius, &model_change);
      if (!valid) {
        if (++invalid >= kMaxConsecutiveInvalidSteps) {
          outcome.status = SolveStatus::kFailed;
          break;
        }
        reject();
        if (radius < kMinRadius) break;
        continue;
      }
      invalid = 0;
      const double candidate_cost = LineSearch(cost);
      // Parameter tolerance on the projected step, as Ceres tests it before acceptance.
      double x_norm = 0.0, step_norm = 0.0;
      for (int j = 0; j < m_; ++j) {
        x_norm += x_[j] * x_[j];
        const double d = candidate_[j] - x_[j];
        step_norm += d * d;
      }
      if (std::sqrt(step_norm) <= kParameterTolerance * (std::sqrt(x_norm) + kParameterTolerance)) {
        outcome.status = SolveStatus::kSolved;
        break;
      }
      const double change = std::isfinite(candidate_cost)
                                ? cost - candidate_cost
                                : -std::numeric_limits<double>::infinity();
      if (std::fabs(change) <= kFunctionTolerance * cost) {
        outcome.status = SolveStatus::kSolved;
        break;
      }
      const double rho = change / model_change;
      if (rho > kMinRelativeDecrease) {
        std::copy(candidate_.begin(), candidate_.begin() + m_, x_.begin());
        cost = Evaluate<true, true>(x_.data(), gradient_.data());
        radius =
            std::min(kMaxRadius, radius / std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3)));
        decrease_factor = 2.0;
        if (ProjectedGradientNorm() <= kGradientTolerance) {
          outcome.status = SolveStatus::kSolved;
          break;
        }
      } else {
        reject();
      }
      if (radius < kMinRadius) {
        outcome.status = SolveStatus::kSolved;  // Ceres: converged, the radius collapsed
        break;
      }
    }
    if (outcome.status == SolveStatus::kFailed) return outcome;  // the band is left as it was
    Unpack();
    Costs(2.0 * cost);
    return outcome;
  }

 private:
  /// Adds one Jacobian row to Jᵀr and, when assembling, to JᵀJ: residual r, entries val over
  /// the variables idx (−1: the fixed p_0 or the constant pose n, skipped). idx ascends over
  /// its non-negative entries, so every pair lands in the lower band. Each entry of Jᵀr and
  /// JᵀJ receives its terms row by row, in the order the rows are added.
  template <bool kHessian, int N>
  void AddRow(double r, const int (&idx)[N], const double (&val)[N]) {
    for (int a = 0; a < N; ++a) {
      if (idx[a] < 0) continue;
      into_gradient_[idx[a]] += val[a] * r;
      if (!kHessian) continue;
      for (int c = 0; c <= a; ++c) {
        if (idx[c] >= 0) hessian_.At(idx[a], idx[c]) += val[a] * val[c];
      }
    }
  }

  /// ½ Σ r² at x (kBlock entries per pose, poses 0..n); with `gradient` also Jᵀr into it (m_
  /// entries) and, with `hessian`, JᵀJ into hessian_. Each term's Jacobian is read at its
  /// known non-zero entries (teb_terms.hpp's layouts); a max(0, ·) penalty row whose residual
  /// is zero has a zero Jacobian too and is skipped.
  /// Instantiated per use (kGradient: Jᵀr into gradient; kHessian: JᵀJ too), so that the
  /// cost-only evaluations of the line search carry no Jacobian work at all.
  template <bool kGradient, bool kHessian>
  double Evaluate(const double* x, double* gradient) {
    constexpr bool jacobian = kGradient;
    constexpr bool kAssemble = kGradient && kHessian;
    into_gradient_ = gradient;
    if (jacobian) std::memset(gradient, 0, sizeof(double) * static_cast<std::size_t>(m_));
    if (kAssemble) hessian_.Reset(m_);
    const TebBand& b = *band_;
    // A variable's index in the system, −1 for the fixed p_0 and the constant pose n.
    auto var = [&](int pose, int entry) {
      if (pose >= n_ || (pose == 0 && entry < 2)) return -1;
      return kBlock * pose + entry;
    };
    double sum = 0.0;
    double r[kMaxRows];
    double j1[10], j2[10], j3[4], jt1[5], jt2[2], jo[2 * kMaxRows];
    auto add = [&](int rows) {
      for (int i = 0; i < rows; ++i) sum += r[i] * r[i];
    };
    for (int i = 1; i <= n_; ++i) {
      const double* pa = x + kBlock * (i - 1);
      const double* pb = x + kBlock * i;
      // Variables: position axes and interval of pose i−1 (a, ta), of pose i (b, tb), and
      // the position axes of pose i+1 (c).
      const int a[2] = {var(i - 1, 0), var(i - 1, 1)};
      const int bv[2] = {var(i, 0), var(i, 1)};
      const int c[2] = {var(i + 1, 0), var(i + 1, 1)};
      const int ta = var(i - 1, 2);
      const int tb = var(i, 2);
      // Two-pose penalty rows (start and goal acceleration): per axis on a, ta, b; 2×2
      // diagonal position Jacobians, one interval column.
      auto add_two_poses = [&] {
        for (int e = 0; e < 2; ++e) {
          if (r[e] != 0.0)
            AddRow<kAssemble, 3>(r[e], {a[e], ta, bv[e]}, {j1[3 * e], jt1[e], j2[3 * e]});
        }
      };
      // The segment i−1 → i: time (ΔT only), per-axis velocity, per-axis shortest path (its
      // Jacobian constant, so added even at a zero residual).
      teb_terms::Segment(c_.segment, pa, pb, pa[2], r, jacobian ? j1 : nullptr,
                         jacobian ? j2 : nullptr, jacobian ? jt1 : nullptr);
      add(5);
      if (jacobian) {
        AddRow<kAssemble, 1>(r[0], {ta}, {jt1[0]});
        for (int e = 0; e < 2; ++e) {
          if (r[1 + e] != 0.0) {
            AddRow<kAssemble, 3>(r[1 + e], {a[e], ta, bv[e]},
                                 {j1[2 + 3 * e], jt1[1 + e], j2[2 + 3 * e]});
          }
        }
        for (int e = 0; e < 2; ++e) {
          if (j1[6 + 3 * e] != 0.0)
            AddRow<kAssemble, 2>(r[3 + e], {a[e], bv[e]}, {j1[6 + 3 * e], j2[6 + 3 * e]});
        }
      }
      if (i == n_) {  // the end: the stop at the global goal
        if (b.final_goal) {
          teb_terms::GoalAcceleration(c_.sqrt_acceleration, c_.acceleration_limit, pa, pb, pa[2], r,
                                      jacobian ? j1 : nullptr, jacobian ? j2 : nullptr,
                                      jacobian ? jt1 : nullptr);
          add(2);
          if (jacobian) add_two_poses();
        }
        break;
      }
      const double* pc = x + kBlock * (i + 1);
      teb_terms::Acceleration(c_.sqrt_acceleration, c_.acceleration_limit, pa, pb, pc, pa[2], pb[2],
                              r, jacobian ? j1 : nullptr, jacobian ? j2 : nullptr,
                              jacobian ? j3 : nullptr, jacobian ? jt1 : nullptr,
                              jacobian ? jt2 : nullptr);
      add(2);
      if (jacobian) {
        for (int e = 0; e < 2; ++e) {
          if (r[e] == 0.0) continue;
          AddRow<kAssemble, 5>(r[e], {a[e], ta, bv[e], tb, c[e]},
                               {j1[3 * e], jt1[e], j2[3 * e], jt2[e], j3[3 * e]});
        }
      }
      if (k_ > 0 && b.obstacle_count[i] > 0) {  // no point associated: k zero residuals
        // Only the `count` associated points: the residuals after them are zero, and adding
        // 0² to the sum or nothing to Jᵀr leaves both exactly as they are.
        const int count = std::min(b.obstacle_count[i], k_);
        const double* points = b.obstacles[static_cast<std::size_t>(i) * k_].data();
        auto add_points = [&] {
          add(count);
          if (!jacobian) return;
          for (int j = 0; j < count; ++j) {
            if (r[j] != 0.0) AddRow<kAssemble, 2>(r[j], {bv[0], bv[1]}, {jo[2 * j], jo[2 * j + 1]});
          }
        };
        teb_terms::Obstacles(sqrt_obstacle_, c_.clearance, count, count, points, pb, r,
                             jacobian ? jo : nullptr);
        add_points();
        if (c_.sqrt_inflation > 0.0) {  // the weaker margin, the same points
          teb_terms::Obstacles(c_.sqrt_inflation, c_.inflation_clearance, count, count, points, pb,
                               r, jacobian ? jo : nullptr);
          add_points();
        }
      }
      if (i == 1) {
        teb_terms::StartAcceleration(c_.sqrt_acceleration, c_.acceleration_limit, b.v_start.data(),
                                     pa, pb, pa[2], r, jacobian ? j1 : nullptr,
                                     jacobian ? j2 : nullptr, jacobian ? jt1 : nullptr);
        add(2);
        if (jacobian) add_two_poses();
      }
    }
    if (kAssemble) {
      // p_0 is fixed: its rows are the identity's (nothing was added to them).
      hessian_.At(0, 0) = 1.0;
      hessian_.At(1, 1) = 1.0;
    }
    return 0.5 * sum;
  }

  /// Whether variable j is an interval (ΔT_i).
  static bool IsInterval(int j) { return j % kBlock == 2; }
  static bool IsFixed(int j) { return j < 2; }

  /// ‖x − P(x − g)‖∞ over the free variables, P the projection onto ΔT ≥ kMinTimeDiff.
  double ProjectedGradientNorm() const {
    double norm = 0.0;
    for (int j = 2; j < m_; ++j) {
      double moved = x_[j] - gradient_[j];
      if (IsInterval(j)) moved = std::max(moved, TebBand::kMinTimeDiff);
      norm = std::max(norm, std::fabs(x_[j] - moved));
    }
    return norm;
  }

  /// The LM step at `radius` into candidate_ (projected onto the box), and its model cost
  /// change −(gᵀδ + ½δᵀJᵀJδ) of the projected δ. False if the step is invalid.
  bool Step(double radius, double* model_change) {
    factor_.CopyFrom(hessian_);
    for (int j = 0; j < m_; ++j) {
      held_[j] =
          IsFixed(j) || (IsInterval(j) && x_[j] <= TebBand::kMinTimeDiff && gradient_[j] > 0.0);
    }
    for (int j = 0; j < m_; ++j) {
      if (held_[j]) {
        factor_.FixVariable(j);
        step_[j] = 0.0;
        continue;
      }
      // Ceres' LM diagonal on the Jacobi-scaled problem, diag(JᵀJ) clamped, over the radius.
      const double s2 = scale_[j] * scale_[j];
      const double d = std::clamp(hessian_.At(j, j) * s2, kMinDiagonal, kMaxDiagonal) / s2;
      factor_.At(j, j) += d / radius;
      step_[j] = -gradient_[j];
    }
    if (!factor_.Factor()) return false;
    factor_.Solve(step_.data());
    for (int j = 0; j < m_; ++j) {
      if (!std::isfinite(step_[j])) return false;
    }
    hessian_.Multiply(step_.data(), work_.data());
    double change = 0.0;
    for (int j = 0; j < m_; ++j) change -= step_[j] * (gradient_[j] + 0.5 * work_[j]);
    *model_change = change;
    return change > 0.0;
  }

  /// candidate_ = P(x + α·step) for the projection P onto the box, α from 1 backtracked until
  /// Armijo's sufficient decrease holds, as Ceres' projected line search on bounded problems:
  /// each trial α the minimiser of the cubic through φ(0), φ'(0), φ(α), φ'(α) (φ(t) the cost
  /// at P(x + t·step)) within [kMaxContraction·α, kMinContraction·α]. Keeps α = 1 if the search
  /// fails. Returns the candidate's cost.
  double LineSearch(double cost) {
    double slope = 0.0;  // φ'(0) = gᵀ·step
    double step_max = 0.0;
    for (int j = 0; j < m_; ++j) {
      slope += gradient_[j] * step_[j];
      step_max = std::max(step_max, std::fabs(step_[j]));
    }
    std::copy(x_.begin() + m_, x_.begin() + m_ + kBlock, candidate_.begin() + m_);  // pose n
    double alpha = 1.0;
    double full_cost = 0.0;
    for (int iteration = 0;; ++iteration) {
      for (int j = 0; j < m_; ++j) {
        double c = x_[j] + alpha * step_[j];
        if (IsInterval(j)) c = std::max(c, TebBand::kMinTimeDiff);
        candidate_[j] = c;
      }
      double phi = Evaluate<false, false>(candidate_.data(), nullptr);
      if (iteration == 0) full_cost = phi;
      const bool finite = std::isfinite(phi);
      if (finite && phi <= cost + kSufficientDecrease * alpha * slope) return phi;
      if (iteration + 1 >= kMaxLineSearchIterations) break;
      const double lo = kMaxContraction * alpha;
      const double hi = kMinContraction * alpha;
      double next = std::clamp(0.5 * alpha, lo, hi);
      if (finite) {
        phi = Evaluate<true, false>(candidate_.data(), work_.data());  // the gradient there too
        double d = 0.0;                                                // φ'(α)
        for (int j = 0; j < m_; ++j) d += work_[j] * step_[j];
        next = CubicMinimiser(cost, slope, alpha, phi, d, lo, hi);
      }
      if (!(next * step_max >= kMinLineSearchStep)) break;
      alpha = next;
    }
    for (int j = 0; j < m_; ++j) {  // failed: the full projected step
      double c = x_[j] + step_[j];
      if (IsInterval(j)) c = std::max(c, TebBand::kMinTimeDiff);
      candidate_[j] = c;
    }
    return full_cost;
  }

  /// The minimiser over [lo, hi] of the cubic p with p(0) = f0, p'(0) = g0, p(a) = fa,
  /// p'(a) = ga: the better of the bounds and the stationary points inside.
  static double CubicMinimiser(double f0, double g0, double a, double fa, double ga, double lo,
                               double hi) {
    const double e = fa - f0 - g0 * a;
    const double c3 = ((ga - g0) * a - 2.0 * e) / (a * a * a);
    const double c2 = (3.0 * e - (ga - g0) * a) / (a * a);
    auto p = [&](double t) { return ((c3 * t + c2) * t + g0) * t; };
    double best = lo;
    double best_value = p(lo);
    auto consider = [&](double t) {
      if (!(t >= lo && t <= hi)) return;
      const double v = p(t);
      if (v < best_value) {
        best = t;
        best_value = v;
      }
    };
    consider(hi);
    // p'(t) = 3c3·t² + 2c2·t + g0.
    if (c3 != 0.0) {
      const double disc = c2 * c2 - 3.0 * c3 * g0;
      if (disc >= 0.0) {
        const double root = std::sqrt(disc);
        consider((-c2 + root) / (3.0 * c3));
        consider((-c2 - root) / (3.0 * c3));
      }
    } else if (c2 != 0.0) {
      consider(-g0 / (2.0 * c2));
    }
    return best;
  }

  void Pack() {
    const TebBand& b = *band_;
    for (int i = 0; i <= n_; ++i) {
      double* s = x_.data() + kBlock * i;
      s[0] = b.poses[i].x();
      s[1] = b.poses[i].y();
      s[2] = i < n_ ? std::max(b.time_diffs[i], TebBand::kMinTimeDiff) : 0.0;
    }
  }

  void Unpack() {
    TebBand& b = *band_;
    for (int i = 0; i <= n_; ++i) {
      const double* s = x_.data() + kBlock * i;
      if (i > 0 && i < n_) b.poses[i] = {s[0], s[1]};
      if (i < n_) b.time_diffs[i] = s[2];
    }
  }

  void Costs(double total) {
    band_->cost = total;
    band_->obstacle_cost = band_->ObstacleCost(c_);
  }

  TebBand* band_;
  teb_terms::Constants c_;  ///< the terms' weights and limits
  int k_;
  int max_iterations_;
  double sqrt_obstacle_{0.0};  ///< of this solve: c_.sqrt_obstacle·sqrt(obstacle_weight_scale)
  int n_{0};                   ///< segments of the band being solved
  int m_{0};                   ///< system variables: kBlock·n_
  BandedSpdMatrix hessian_;    ///< JᵀJ at x_ (p_0's rows the identity's)
  BandedSpdMatrix factor_;     ///< its damped copy, factored
  std::vector<double> x_, candidate_, gradient_, scale_, step_, work_;
  std::vector<char> held_;          ///< variables held for the current step
  double* into_gradient_{nullptr};  ///< where AddRow adds Jᵀr
};

}  // namespace

std::unique_ptr<TebSolver::Backend> MakeBandedTebBackend(const TebConfig& config, TebBand* band) {
  return std::make_unique<BandedBackend>(config, band);
}

}  // namespace dgap::baselines
