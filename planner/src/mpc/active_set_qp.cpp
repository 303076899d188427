// SPDX-License-Identifier: MIT
#include "dgap/mpc/active_set_qp.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dgap::mpc {
namespace {

// A constraint counts as violated beyond this (units of its row: m, m/s or m/s²).
constexpr double kPrimalTol = 1e-9;
// A working-set multiplier below −kDualTol means the constraint wants to leave the set.
constexpr double kDualTol = 1e-9;
// Working sets whose Schur complement has a pivot ratio below this are treated as
// degenerate (linearly dependent constraints) and left to Ipopt.
constexpr double kMinPivotRatio = 1e-10;
// SeedFrom: what counts as active in an interior-point solution.
constexpr double kSeedMultiplier = 1e-4;
constexpr double kSeedSlack = 1e-3;

bool Finite(double bound) { return bound > -0.5 * kQpInfinity && bound < 0.5 * kQpInfinity; }

/// The partial step of a Goldfarb–Idnani iteration: as the working-set multipliers move along
/// μ − t·r, the first to reach zero (the j with r_j > 0 of least μ_j / r_j) and its t; −1 and
/// t = ∞ when none does.
struct PartialStep {
  int leaving{-1};
  double t{std::numeric_limits<double>::infinity()};
};
PartialStep FirstMultiplierToZero(const Eigen::VectorXd& mu,
                                  const Eigen::Ref<const Eigen::VectorXd>& r) {
  PartialStep step;
  for (int j = 0; j < r.size(); ++j) {
    if (r[j] > 0.0 && mu[j] / r[j] < step.t) {
      step.t = mu[j] / r[j];
      step.leaving = j;
    }
  }
  return step;
}

}  // namespace

ActiveSetQp::ActiveSetQp(const MpcQp* qp, int max_changes)
    : ActiveSetQp(qp->Condensable(), max_changes) {
  assert(qp->StateIndex(1) == nu_ && first_row_ == qp->DynamicsRow(qp->horizon()));
}

ActiveSetQp::ActiveSetQp(const CondensableQp& qp, int max_changes, WorkingSetFactor factor)
    : qp_(qp),
      max_changes_(max_changes),
      factor_(factor),
      nv_(qp.num_variables()),
      nu_(qp.num_inputs),
      nx_(qp.num_states),
      first_row_(qp.num_states) {
  // Dynamics rows M_u u + M x = b with M the (invertible, block-bidiagonal) state block.
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(nx_, nx_);
  m_u_ = Eigen::MatrixXd::Zero(nx_, nu_);
  const auto rows = qp.jac_rows;
  const auto cols = qp.jac_cols;
  const auto values = qp.jac_values;
  for (std::size_t e = 0; e < values.size(); ++e) {
    if (rows[e] >= first_row_) continue;
    if (cols[e] < nu_) {
      m_u_(rows[e], cols[e]) += values[e];
    } else {
      m(rows[e], cols[e] - nu_) += values[e];
    }
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(m);
  m_inv_ = lu.inverse();
  t_ = -m_inv_ * m_u_;

  h_diag_ = Eigen::Map<const Eigen::VectorXd>(qp.hess_diag.data(), nv_);
  // Condensed Hessian H = diag(h_u) + Tᵀ diag(h_x) T, positive definite for R > 0.
  Eigen::MatrixXd h = t_.transpose() * h_diag_.tail(nx_).asDiagonal() * t_;
  h.diagonal() += h_diag_.head(nu_);
  const Eigen::LLT<Eigen::MatrixXd> llt(h);
  if (llt.info() != Eigen::Success) {
    throw std::invalid_argument("ActiveSetQp: condensed MPC Hessian is not positive definite");
  }
  h_factor_ = llt.matrixL();

  const int num_ids = 2 * nv_ + 2 * (qp.num_constraints - first_row_);
  c_ = Eigen::VectorXd::Zero(nv_);
  z_ = Eigen::VectorXd::Zero(nv_);
  b_ = Eigen::VectorXd::Zero(nx_);
  x_free_ = Eigen::VectorXd::Zero(nx_);
  r_x_ = Eigen::VectorXd::Zero(nx_);
  g_ = Eigen::VectorXd::Zero(nu_);
  u_unc_ = Eigen::VectorXd::Zero(nu_);
  u_ = Eigen::VectorXd::Zero(nu_);
  mu_ = Eigen::VectorXd::Zero(nu_);
  tmp_ = Eigen::VectorXd::Zero(nu_);
  q_ = Eigen::VectorXd::Zero(nu_);
  r_ = Eigen::VectorXd::Zero(nu_);
  a_.setZero(num_ids, nu_);
  d_ = Eigen::VectorXd::Zero(num_ids);
  exists_.assign(num_ids, 0);
  v_ = Eigen::MatrixXd::Zero(nu_, nu_);
  s_ = Eigen::MatrixXd::Zero(nu_, nu_);
  g_rows_ = Eigen::VectorXd::Zero(qp.num_constraints);
  working_.reserve(nu_);
  in_working_.assign(num_ids, 0);
  if (factor_ == WorkingSetFactor::kGivensUpdate) {
    j_inv_lt_ = Eigen::MatrixXd::Identity(nu_, nu_);
    h_factor_.triangularView<Eigen::Lower>().solveInPlace(j_inv_lt_);
    j_inv_lt_.transposeInPlace();
    j_ = j_inv_lt_;
    r_tri_ = Eigen::MatrixXd::Zero(nu_, nu_);
    dq_ = Eigen::VectorXd::Zero(nu_);
    col_begin_.assign(num_ids, 0);
    col_end_.assign(num_ids, 0);
    guess_.reserve(nu_);
  }
}

bool ActiveSetQp::Relinearise() {
  // As the constructor, into the buffers it sized.
  m_u_.setZero();
  m_scratch_.setZero(nx_, nx_);
  const auto rows = qp_.jac_rows;
  const auto cols = qp_.jac_cols;
  const auto values = qp_.jac_values;
  for (std::size_t e = 0; e < values.size(); ++e) {
    if (rows[e] >= first_row_) continue;
    if (cols[e] < nu_) {
      m_u_(rows[e], cols[e]) += values[e];
    } else {
      m_scratch_(rows[e], cols[e] - nu_) += values[e];
    }
  }
  m_inv_ = m_scratch_.partialPivLu().inverse();
  t_.noalias() = -m_inv_ * m_u_;
  h_diag_ = Eigen::Map<const Eigen::VectorXd>(qp_.hess_diag.data(), nv_);
  Eigen::MatrixXd h = t_.transpose() * h_diag_.tail(nx_).asDiagonal() * t_;
  h.diagonal() += h_diag_.head(nu_);
  const Eigen::LLT<Eigen::MatrixXd> llt(h);
  if (llt.info() != Eigen::Success) return false;
  h_factor_ = llt.matrixL();
  if (factor_ == WorkingSetFactor::kGivensUpdate) {
    j_inv_lt_.setIdentity();
    h_factor_.triangularView<Eigen::Lower>().solveInPlace(j_inv_lt_);
    j_inv_lt_.transposeInPlace();
    j_ = j_inv_lt_;
  }
  factored_ = false;
  return true;
}

void ActiveSetQp::ClearWorkingSet() {
  for (int id : working_) in_working_[id] = 0;
  working_.clear();
  factored_ = false;
}

bool ActiveSetQp::AddToWorkingSet(int id) {
  if (working_set_size() >= nu_ || in_working_[id] != 0) return false;
  working_.push_back(id);
  factored_ = false;
  in_working_[id] = 1;
  return true;
}

void ActiveSetQp::RemoveFromWorkingSet(int position) {
  in_working_[working_[position]] = 0;
  working_.erase(working_.begin() + position);
  factored_ = false;
}

void ActiveSetQp::SeedFrom(const QpPoint& point) {
  ClearWorkingSet();
  const auto z_lower = qp_.z_lower;
  const auto z_upper = qp_.z_upper;
  for (int i = 0; i < nv_; ++i) {
    if (Finite(z_lower[i]) && point.z_lower[i] >= kSeedMultiplier &&
        point.z[i] - z_lower[i] <= kSeedSlack) {
      AddToWorkingSet(2 * i);
    } else if (Finite(z_upper[i]) && point.z_upper[i] >= kSeedMultiplier &&
               z_upper[i] - point.z[i] <= kSeedSlack) {
      AddToWorkingSet(2 * i + 1);
    }
  }
  qp_.Constraints(point.z.data(), g_rows_.data());
  const auto g_lower = qp_.g_lower;
  const auto g_upper = qp_.g_upper;
  for (int r = first_row_; r < qp_.num_constraints; ++r) {
    const int id = 2 * nv_ + 2 * (r - first_row_);
    if (Finite(g_lower[r]) && -point.lambda[r] >= kSeedMultiplier &&
        g_rows_[r] - g_lower[r] <= kSeedSlack) {
      AddToWorkingSet(id);
    } else if (Finite(g_upper[r]) && point.lambda[r] >= kSeedMultiplier &&
               g_upper[r] - g_rows_[r] <= kSeedSlack) {
      AddToWorkingSet(id + 1);
    }
  }
}

bool ActiveSetQp::Condense() {
  // Free response x_free = M⁻¹ b and the condensed gradient g = c_u + Tᵀ(h_x ∘ x_free + c_x).
  c_ = Eigen::Map<const Eigen::VectorXd>(qp_.linear.data(), nv_);
  const auto g_lower = qp_.g_lower;
  const auto g_upper = qp_.g_upper;
  for (int r = 0; r < first_row_; ++r) b_[r] = g_lower[r];
  x_free_.noalias() = m_inv_ * b_;
  r_x_ = h_diag_.tail(nx_).cwiseProduct(x_free_) + c_.tail(nx_);
  g_ = c_.head(nu_);
  g_.noalias() += t_.transpose() * r_x_;
  u_unc_ = -g_;
  h_factor_.triangularView<Eigen::Lower>().solveInPlace(u_unc_);
  h_factor_.transpose().triangularView<Eigen::Upper>().solveInPlace(u_unc_);

  // Variable bounds: u_i directly, x_i = x_free_i + T_i u.
  std::fill(exists_.begin(), exists_.end(), 0);
  const auto z_lower = qp_.z_lower;
  const auto z_upper = qp_.z_upper;
  for (int i = 0; i < nv_; ++i) {
    const bool lower = Finite(z_lower[i]);
    const bool upper = Finite(z_upper[i]);
    if (!lower && !upper) continue;
    const int id = 2 * i;
    double offset = 0.0;
    if (i < nu_) {
      a_.row(id).setZero();
      a_(id, i) = 1.0;
    } else {
      a_.row(id) = t_.row(i - nu_);
      offset = x_free_[i - nu_];
    }
    if (lower) {
      exists_[id] = 1;
      d_[id] = z_lower[i] - offset;
    }
    if (upper) {
      exists_[id + 1] = 1;
      a_.row(id + 1) = -a_.row(id);
      d_[id + 1] = offset - z_upper[i];
    }
  }

  // Inequality rows J_r z: accumulate the condensed row in the lower-side slot, its constant
  // part (from x_free) in d of the upper-side slot for the moment.
  const int nc = qp_.num_constraints;
  for (int r = first_row_; r < nc; ++r) {
    const int id = 2 * nv_ + 2 * (r - first_row_);
    a_.row(id).setZero();
    d_[id + 1] = 0.0;
  }
  const auto rows = qp_.jac_rows;
  const auto cols = qp_.jac_cols;
  const auto values = qp_.jac_values;
  for (std::size_t e = 0; e < values.size(); ++e) {
    if (rows[e] < first_row_ || values[e] == 0.0) continue;
    const int id = 2 * nv_ + 2 * (rows[e] - first_row_);
    if (cols[e] < nu_) {
      a_(id, cols[e]) += values[e];
    } else {
      a_.row(id) += values[e] * t_.row(cols[e] - nu_);
      d_[id + 1] += values[e] * x_free_[cols[e] - nu_];
    }
  }
  for (int r = first_row_; r < nc; ++r) {
    const int id = 2 * nv_ + 2 * (r - first_row_);
    const double offset = d_[id + 1];
    const bool lower = Finite(g_lower[r]);
    const bool upper = Finite(g_upper[r]);
    if (a_.row(id).isZero(0.0)) {
      // A row without coefficients (an unused cone or barrier slot) is a fixed number.
      if ((lower && offset < g_lower[r] - kPrimalTol) ||
          (upper && offset > g_upper[r] + kPrimalTol)) {
        return false;
      }
      continue;
    }
    if (lower) {
      exists_[id] = 1;
      d_[id] = g_lower[r] - offset;
    }
    if (upper) {
      exists_[id + 1] = 1;
      a_.row(id + 1) = -a_.row(id);
      d_[id + 1] = offset - g_upper[r];
    }
  }
  if (factor_ == WorkingSetFactor::kGivensUpdate) {
    for (int id = 0; id < NumIds(); ++id) {
      if (exists_[id] == 0) continue;
      int begin = 0;
      int end = nu_;
      while (begin < end && a_(id, begin) == 0.0) ++begin;
      while (end > begin && a_(id, end - 1) == 0.0) --end;
      col_begin_[id] = begin;
      col_end_[id] = end;
    }
  }
  return true;
}

bool ActiveSetQp::FactorWorkingSet() {
  // V = L⁻¹ A_Wᵀ and the Cholesky factor of S = A_W H⁻¹ A_Wᵀ = VᵀV, in place in s_.
  const int w = static_cast<int>(working_.size());
  factored_ = w == 0;
  if (w == 0) return true;
  auto v = v_.leftCols(w);
  for (int j = 0; j < w; ++j) v.col(j) = a_.row(working_[j]).transpose();
  h_factor_.triangularView<Eigen::Lower>().solveInPlace(v);
  auto s = s_.topLeftCorner(w, w);
  s.noalias() = v.transpose() * v;
  const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(s);
  if (llt.info() != Eigen::Success) return false;
  const auto pivots = s.diagonal().cwiseAbs2();
  factored_ = pivots.minCoeff() >= kMinPivotRatio * pivots.maxCoeff();
  return factored_;
}

void ActiveSetQp::SolveSchur(Eigen::Ref<Eigen::VectorXd> rhs) const {
  const int w = static_cast<int>(working_.size());
  const auto l = s_.topLeftCorner(w, w).triangularView<Eigen::Lower>();
  l.solveInPlace(rhs);
  l.transpose().solveInPlace(rhs);
}

bool ActiveSetQp::SolveWorkingSet() {
  // Minimiser with W held as equalities: S μ = d_W − A_W u_unc, u = u_unc + L⁻ᵀ V μ.
  const int w = static_cast<int>(working_.size());
  u_ = u_unc_;
  if (w == 0) return true;
  if (!FactorWorkingSet()) return false;
  auto mu = mu_.head(w);
  for (int j = 0; j < w; ++j) mu[j] = d_[working_[j]] - a_.row(working_[j]).dot(u_unc_);
  SolveSchur(mu);
  tmp_.noalias() = v_.leftCols(w) * mu;
  h_factor_.transpose().triangularView<Eigen::Upper>().solveInPlace(tmp_);
  u_ += tmp_;
  return u_.allFinite() && mu.allFinite();
}

int ActiveSetQp::MostNegativeMultiplier() const {
  int worst = -1;
  double most_negative = -kDualTol;
  for (int j = 0; j < working_set_size(); ++j) {
    if (mu_[j] < most_negative) {
      most_negative = mu_[j];
      worst = j;
    }
  }
  return worst;
}

int ActiveSetQp::MostViolated() const {
  int violated = -1;
  double largest = kPrimalTol;
  for (int id = 0; id < NumIds(); ++id) {
    if (exists_[id] == 0 || in_working_[id] != 0) continue;
    const double violation = d_[id] - a_.row(id).dot(u_);
    if (violation > largest) {
      largest = violation;
      violated = id;
    }
  }
  return violated;
}

bool ActiveSetQp::Solve(QpPoint* solution) {
  return factor_ == WorkingSetFactor::kGivensUpdate ? SolveGivens(solution)
                                                    : SolveRefactoring(solution);
}

bool ActiveSetQp::SolveRefactoring(QpPoint* solution) {
  changes_ = 0;
  proved_infeasible_ = false;
  if (!Condense()) return false;
  for (int j = static_cast<int>(working_.size()) - 1; j >= 0; --j) {
    if (exists_[working_[j]] == 0) RemoveFromWorkingSet(j);
  }
  // A dual-feasible start: the minimiser on the guessed working set, released one constraint
  // (the most negative multiplier) at a time until every multiplier is ≥ 0. A degenerate
  // guess starts cold from the unconstrained minimiser.
  while (true) {
    if (!SolveWorkingSet()) {
      ClearWorkingSet();
      u_ = u_unc_;
      break;
    }
    const int worst = MostNegativeMultiplier();
    if (worst < 0) break;
    if (changes_ == max_changes_) return false;
    ++changes_;
    RemoveFromWorkingSet(worst);
  }
  // Goldfarb–Idnani dual active-set iteration: add the most violated constraint p with a
  // multiplier growing from 0, moving (u, μ) so that stationarity and dual feasibility keep
  // holding; a working-set multiplier that reaches 0 first leaves the set (partial step).
  // The objective rises strictly, so no working set repeats: finite and exact.
  for (int p = MostViolated(); p >= 0; p = MostViolated()) {
    double mu_p = 0.0;
    while (true) {
      if (changes_ == max_changes_) return false;
      ++changes_;
      const int w = working_set_size();
      if (!factored_ && !FactorWorkingSet()) return false;
      // q = L⁻¹ a_p, dual direction r = S⁻¹ Vᵀ q, primal direction z = L⁻ᵀ(q − V r).
      q_ = a_.row(p).transpose();
      h_factor_.triangularView<Eigen::Lower>().solveInPlace(q_);
      auto r = r_.head(w);
      r.noalias() = v_.leftCols(w).transpose() * q_;
      SolveSchur(r);
      tmp_ = q_;
      tmp_.noalias() -= v_.leftCols(w) * r;
      const double curvature = tmp_.squaredNorm();  // a_p·z
      h_factor_.transpose().triangularView<Eigen::Upper>().solveInPlace(tmp_);
      const auto [leaving, t_partial] = FirstMultiplierToZero(mu_, r);
      const bool dependent = curvature <= kMinPivotRatio * q_.squaredNorm();
      if (dependent && leaving < 0) {
        proved_infeasible_ = true;
        return false;
      }
      const double t_full = dependent ? std::numeric_limits<double>::infinity()
                                      : (d_[p] - a_.row(p).dot(u_)) / curvature;
      const double t = std::min(t_partial, t_full);
      if (!dependent) u_ += t * tmp_;
      mu_.head(w) -= t * r;
      mu_p += t;
      if (t_full <= t_partial) {
        if (!AddToWorkingSet(p)) return false;
        mu_[w] = mu_p;
        break;
      }
      // Drop the leaving constraint, keeping μ aligned with the working set.
      for (int j = leaving; j + 1 < w; ++j) mu_[j] = mu_[j + 1];
      RemoveFromWorkingSet(leaving);
    }
  }
  if (!u_.allFinite()) return false;
  WriteSolution(solution);
  return true;
}

double ActiveSetQp::RowDot(int id, const Eigen::VectorXd& x) const {
  const int begin = col_begin_[id];
  const int length = col_end_[id] - begin;
  return a_.row(id).segment(begin, length).dot(x.segment(begin, length).transpose());
}

int ActiveSetQp::MostViolatedInSpan() const {
  int violated = -1;
  double largest = kPrimalTol;
  for (int id = 0; id < NumIds(); ++id) {
    if (exists_[id] == 0 || in_working_[id] != 0) continue;
    const double violation = d_[id] - RowDot(id, u_);
    if (violation > largest) {
      largest = violation;
      violated = id;
    }
  }
  return violated;
}

void ActiveSetQp::ProjectRow(int id) {
  const int begin = col_begin_[id];
  const int length = col_end_[id] - begin;
  dq_.noalias() =
      j_.middleRows(begin, length).transpose() * a_.row(id).segment(begin, length).transpose();
}

bool ActiveSetQp::AppendToFactor(int id) {
  const int w = working_set_size();
  if (w >= nu_ || in_working_[id] != 0) return false;
  const double curvature = dq_.tail(nu_ - w).squaredNorm();
  if (curvature <= kMinPivotRatio * dq_.squaredNorm()) return false;
  // Rotate dq_[w..nu) into dq_[w], bottom up; J's columns turn with it, so dq_ = Jᵀa_id
  // keeps holding and the columns of J past w + 1 stay orthogonal (in H) to the new row.
  for (int i = nu_ - 1; i > w; --i) {
    const double a = dq_[i - 1];
    const double b = dq_[i];
    if (b == 0.0) continue;
    const double rho = std::hypot(a, b);
    const double c = a / rho;
    const double s = b / rho;
    dq_[i - 1] = rho;
    dq_[i] = 0.0;
    auto ja = j_.col(i - 1);
    auto jb = j_.col(i);
    for (int row = 0; row < nu_; ++row) {
      const double x = ja[row];
      const double y = jb[row];
      ja[row] = c * x + s * y;
      jb[row] = c * y - s * x;
    }
  }
  r_tri_.col(w).head(w + 1) = dq_.head(w + 1);
  return AddToWorkingSet(id);
}

void ActiveSetQp::DropFromFactor(int position) {
  const int w = working_set_size();
  // Shift R's later columns left: an upper Hessenberg block from `position` on, whose
  // subdiagonal Givens rotations (on R's rows and J's columns) make triangular again.
  for (int c = position; c + 1 < w; ++c) {
    r_tri_.col(c).head(c + 2) = r_tri_.col(c + 1).head(c + 2);
    mu_[c] = mu_[c + 1];
  }
  for (int c = position; c + 1 < w; ++c) {
    const double a = r_tri_(c, c);
    const double b = r_tri_(c + 1, c);
    if (b == 0.0) continue;
    const double rho = std::hypot(a, b);
    const double cs = a / rho;
    const double sn = b / rho;
    r_tri_(c, c) = rho;
    r_tri_(c + 1, c) = 0.0;
    for (int col = c + 1; col + 1 < w; ++col) {
      const double x = r_tri_(c, col);
      const double y = r_tri_(c + 1, col);
      r_tri_(c, col) = cs * x + sn * y;
      r_tri_(c + 1, col) = cs * y - sn * x;
    }
    auto ja = j_.col(c);
    auto jb = j_.col(c + 1);
    for (int row = 0; row < nu_; ++row) {
      const double x = ja[row];
      const double y = jb[row];
      ja[row] = cs * x + sn * y;
      jb[row] = cs * y - sn * x;
    }
  }
  RemoveFromWorkingSet(position);
}

void ActiveSetQp::SolveGuessedWorkingSet() {
  // With A_W J = [Rᵀ 0]: Rᵀ y = d_W − A_W u_unc, u = u_unc + J_1 y, R μ = y.
  const int w = working_set_size();
  u_ = u_unc_;
  if (w == 0) return;
  auto y = mu_.head(w);
  for (int j = 0; j < w; ++j) y[j] = d_[working_[j]] - RowDot(working_[j], u_unc_);
  const auto r = r_tri_.topLeftCorner(w, w).triangularView<Eigen::Upper>();
  r.transpose().solveInPlace(y);
  u_.noalias() += j_.leftCols(w) * y;
  r.solveInPlace(y);
}

bool ActiveSetQp::SolveGivens(QpPoint* solution) {
  changes_ = 0;
  proved_infeasible_ = false;
  if (!Condense()) return false;
  // The factor of the guessed working set (the previous solve's, minus constraints that no
  // longer exist or now depend on the others), built one constraint at a time.
  guess_.clear();
  for (int id : working_) {
    if (exists_[id] != 0) guess_.push_back(id);
  }
  ClearWorkingSet();
  j_ = j_inv_lt_;
  for (int id : guess_) {
    ProjectRow(id);
    AppendToFactor(id);
  }
  // Dual-feasible start as in SolveRefactoring: release the most negative multiplier until
  // none is left.
  while (true) {
    SolveGuessedWorkingSet();
    if (!u_.allFinite() || !mu_.head(working_set_size()).allFinite()) {
      ClearWorkingSet();
      j_ = j_inv_lt_;
      u_ = u_unc_;
      break;
    }
    const int worst = MostNegativeMultiplier();
    if (worst < 0) break;
    if (changes_ == max_changes_) return false;
    ++changes_;
    DropFromFactor(worst);
  }
  // Goldfarb–Idnani iteration as in SolveRefactoring, with dq = Jᵀa_p: the primal direction
  // z = J_2 dq_2, the dual direction r = R⁻¹ dq_1, the curvature a_p·z = ‖dq_2‖².
  for (int p = MostViolatedInSpan(); p >= 0; p = MostViolatedInSpan()) {
    double mu_p = 0.0;
    while (true) {
      if (changes_ == max_changes_) return false;
      ++changes_;
      const int w = working_set_size();
      ProjectRow(p);
      const auto dq_free = dq_.tail(nu_ - w);
      tmp_.noalias() = j_.rightCols(nu_ - w) * dq_free;
      const double curvature = dq_free.squaredNorm();
      auto r = r_.head(w);
      r = dq_.head(w);
      r_tri_.topLeftCorner(w, w).triangularView<Eigen::Upper>().solveInPlace(r);
      const auto [leaving, t_partial] = FirstMultiplierToZero(mu_, r);
      const bool dependent = curvature <= kMinPivotRatio * dq_.squaredNorm();
      if (dependent && leaving < 0) {
        proved_infeasible_ = true;
        return false;
      }
      const double t_full =
          dependent ? std::numeric_limits<double>::infinity() : (d_[p] - RowDot(p, u_)) / curvature;
      const double t = std::min(t_partial, t_full);
      if (!dependent) u_ += t * tmp_;
      mu_.head(w) -= t * r;
      mu_p += t;
      if (t_full <= t_partial) {
        if (!AppendToFactor(p)) return false;
        mu_[w] = mu_p;
        break;
      }
      DropFromFactor(leaving);
    }
  }
  if (!u_.allFinite()) return false;
  WriteSolution(solution);
  return true;
}

void ActiveSetQp::WriteSolution(QpPoint* solution) {
  z_.head(nu_) = u_;
  z_.tail(nx_) = x_free_;
  z_.tail(nx_).noalias() += t_ * u_;
  solution->z = z_;
  solution->z_lower.setZero();
  solution->z_upper.setZero();
  solution->lambda.setZero();
  for (int j = 0; j < static_cast<int>(working_.size()); ++j) {
    const int id = working_[j];
    const int side = id % 2;
    if (IdIsVariable(id)) {
      (side == 0 ? solution->z_lower : solution->z_upper)[id / 2] = mu_[j];
    } else {
      solution->lambda[first_row_ + (id - 2 * nv_) / 2] = side == 0 ? -mu_[j] : mu_[j];
    }
  }
  // Dynamics multipliers from stationarity in the states:
  // ∇_x f + Mᵀ λ_dyn + J_ineq,xᵀ λ_ineq − z_L,x + z_U,x = 0.
  r_x_ = h_diag_.tail(nx_).cwiseProduct(z_.tail(nx_)) + c_.tail(nx_);
  r_x_ += solution->z_upper.tail(nx_) - solution->z_lower.tail(nx_);
  const auto rows = qp_.jac_rows;
  const auto cols = qp_.jac_cols;
  const auto values = qp_.jac_values;
  for (std::size_t e = 0; e < values.size(); ++e) {
    if (rows[e] >= first_row_ && cols[e] >= nu_) {
      r_x_[cols[e] - nu_] += values[e] * solution->lambda[rows[e]];
    }
  }
  solution->lambda.head(first_row_).noalias() = -m_inv_.transpose() * r_x_;
  solution->objective = qp_.Objective(z_.data());
}

}  // namespace dgap::mpc
