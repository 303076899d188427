// SPDX-License-Identifier: MIT
#pragma once

// An exact shortcut in front of Ipopt for the MPC QP. The problem is condensed onto the
// inputs u (the states eliminated through the dynamics rows, x = x_free + T u) and solved by
// the Goldfarb–Idnani dual active-set method, started from a guessed working set — the
// constraints active at the previous solve, released until their multipliers are ≥ 0. It
// ends at a KKT point of the strictly convex QP (stationarity with the working set held as
// equalities, every other constraint satisfied, every multiplier non-negative), which is the
// QP's unique minimiser: the answer Ipopt converges to, exactly instead of to `tol`. When it
// would exceed its budget of working-set changes, meets a degenerate working set, or finds
// the QP infeasible, the caller hands the same QP to Ipopt.
//
// Along a receding horizon the active set rarely changes from one control step to the next,
// so most solves cost a few dense 2N×2N triangular solves instead of interior-point iterations
// with a sparse factorisation each.
//
// Everything is derived from MpcQp's sparse data (dynamics rows, Hessian diagonal, bounds,
// Jacobian triplets), so the shortcut cannot drift from the formulation Ipopt solves.

#include <Eigen/Core>
#include <vector>

#include "dgap/mpc/condensable_qp.hpp"
#include "dgap/mpc/mpc_qp.hpp"

namespace dgap::mpc {

/// How the factor of the working set follows a change of the working set. Both end at the
/// same minimiser; they differ in rounding, so a planner's trajectories depend on the choice.
enum class WorkingSetFactor {
  /// V = L⁻¹A_Wᵀ and the Cholesky factor of S = VᵀV rebuilt after every change: O(n²w + w³)
  /// each. The tracking MPC's path (its committed trajectories were made with it).
  kRefactor,
  /// Goldfarb–Idnani's J = L⁻ᵀQ and R with Qᵀ L⁻¹A_Wᵀ = [R; 0], updated by Givens rotations
  /// when a constraint enters or leaves: O(n²) each. Built once per solve from the guessed
  /// working set (a guessed constraint dependent on the others is left out of it).
  kGivensUpdate,
};

class ActiveSetQp final {
 public:
  /// Precomputes the condensed Hessian factor and the state sensitivities from the constant
  /// parts of `qp` (Hessian diagonal, dynamics coefficients). `qp` must outlive this object.
  /// `max_changes` bounds the working-set changes per solve.
  ActiveSetQp(const MpcQp* qp, int max_changes);
  /// The same for any QP of that shape (see CondensableQp), e.g. the MPC local planner's.
  ActiveSetQp(const CondensableQp& qp, int max_changes,
              WorkingSetFactor factor = WorkingSetFactor::kRefactor);

  /// Solves the QP in its current state (after MpcQp::Update). On success writes the exact
  /// primal-dual point in Ipopt's conventions (∇f + Jᵀλ − z_L + z_U = 0, z_L, z_U ≥ 0, λ ≤ 0
  /// on a row at its lower bound) and the objective into *solution, keeps the final working
  /// set for the next solve and returns true. Returns false, leaving *solution untouched,
  /// when the KKT conditions were not met within the budget or the QP is infeasible (see
  /// proved_infeasible). Does not allocate.
  bool Solve(QpPoint* solution);

  /// Sets the working set for the next Solve to the constraints active at `point`: a
  /// multiplier of at least 1e-4 on a constraint within 1e-3 of its bound (an interior-point
  /// solution has small positive multipliers on every constraint).
  void SeedFrom(const QpPoint& point);
  /// Empties the working set (the next Solve starts from the unconstrained minimiser).
  void ClearWorkingSet();

  /// Recomputes the constant parts (state sensitivities, condensed Hessian factor) from the
  /// QP's current dynamics coefficients and Hessian diagonal, for a QP whose dynamics change
  /// between solves (a model linearised anew each time); the shapes must be unchanged. The
  /// working set is kept as the next Solve's guess. False, the solver unusable until a
  /// successful call, when the condensed Hessian is not positive definite. Allocates the
  /// factorisations' temporaries (O(nx³) work): the unicycle MPC's price for changing dynamics.
  bool Relinearise();

  /// Working-set changes made by the last Solve [-].
  int changes() const { return changes_; }
  /// The last Solve returned false because it proved the QP infeasible: the most violated
  /// constraint is a combination of the working set's with no multiplier able to give way
  /// (the dual is unbounded), so no solver can satisfy it.
  bool proved_infeasible() const { return proved_infeasible_; }
  /// Size of the current working set [-].
  int working_set_size() const { return static_cast<int>(working_.size()); }

 private:
  // One-sided constraints a·u ≥ d, identified across solves by a stable id: the lower (side
  // 0) or upper (side 1) bound of variable i → 2i + side; of inequality row r → 2·nv +
  // 2(r − first_inequality_row) + side.
  int NumIds() const { return static_cast<int>(exists_.size()); }
  bool IdIsVariable(int id) const { return id < 2 * nv_; }

  /// Builds the condensed problem; false if an unused row is violated by its constant.
  bool Condense();
  /// V = L⁻¹A_Wᵀ and the Cholesky factor of S = A_W H⁻¹ A_Wᵀ; false if W is degenerate.
  bool FactorWorkingSet();
  /// rhs ← S⁻¹ rhs with the factor of the last FactorWorkingSet.
  void SolveSchur(Eigen::Ref<Eigen::VectorXd> rhs) const;
  /// u and μ of the minimiser with W held as equalities; false if W is degenerate.
  bool SolveWorkingSet();
  /// The id of the most violated constraint outside W, −1 if none.
  int MostViolated() const;
  /// The working-set position of the most negative multiplier below −kDualTol, −1 if none.
  int MostNegativeMultiplier() const;
  bool AddToWorkingSet(int id);
  void RemoveFromWorkingSet(int position);
  void WriteSolution(QpPoint* solution);
  /// The refactoring iteration (kRefactor); Solve's body.
  bool SolveRefactoring(QpPoint* solution);

  // kGivensUpdate. Rows a are dotted over their nonzero column span only.
  bool SolveGivens(QpPoint* solution);
  /// a·x over the nonzero columns of row `id`.
  double RowDot(int id, const Eigen::VectorXd& x) const;
  int MostViolatedInSpan() const;
  /// dq_ ← Jᵀ a_id.
  void ProjectRow(int id);
  /// Appends `id` with dq_ = Jᵀ a_id to the working set, rotating dq_'s tail into its first
  /// entry (J's trailing columns rotated with it); false, W unchanged, if a_id depends on
  /// A_W (or W is full).
  bool AppendToFactor(int id);
  /// Removes working-set entry `position` from W, R and μ, restoring R's triangle.
  void DropFromFactor(int position);
  /// The minimiser with W held as equalities, from the factor: μ and u.
  void SolveGuessedWorkingSet();

  CondensableQp qp_;
  int max_changes_;
  WorkingSetFactor factor_;
  int nv_;         ///< variables of the sparse QP (MpcQp: 6N)
  int nu_;         ///< inputs (MpcQp: 2N)
  int nx_;         ///< states (MpcQp: 4N)
  int first_row_;  ///< first inequality row (the dynamics rows come first)

  // Constant data.
  Eigen::MatrixXd t_;          ///< x = x_free + T u  (nx × nu)
  Eigen::MatrixXd m_inv_;      ///< inverse of the dynamics rows' state block (nx × nx)
  Eigen::MatrixXd m_scratch_;  ///< that state block, for Relinearise (nx × nx)
  Eigen::MatrixXd m_u_;        ///< dynamics rows' input block (nx × nu)
  Eigen::MatrixXd h_factor_;   ///< lower Cholesky factor L of the condensed Hessian (nu × nu)
  Eigen::VectorXd h_diag_;     ///< Hessian diagonal of the sparse QP (nv)

  // Per-solve data (sized once).
  Eigen::VectorXd c_;              ///< linear cost of the sparse QP (nv)
  Eigen::VectorXd b_, x_free_;     ///< dynamics right-hand side; free response (nx)
  Eigen::VectorXd g_, u_unc_, u_;  ///< condensed gradient; unconstrained / current minimiser
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> a_;  ///< rows a
  Eigen::VectorXd d_;         ///< right-hand sides d
  std::vector<char> exists_;  ///< id carries a constraint in this solve
  Eigen::MatrixXd v_, s_;     ///< L⁻¹ A_Wᵀ (nu × nu); Schur complement A_W H⁻¹ A_Wᵀ
  Eigen::VectorXd mu_, tmp_;  ///< working-set multipliers; scratch (nu)
  Eigen::VectorXd q_, r_;     ///< L⁻¹ a_p; dual step direction (nu)
  Eigen::VectorXd r_x_, z_;   ///< state stationarity residual (nx); full-space point (nv)
  Eigen::VectorXd g_rows_;    ///< constraint values J z (SeedFrom)
  // kGivensUpdate only.
  Eigen::MatrixXd j_inv_lt_;   ///< L⁻ᵀ, J at an empty working set (nu × nu)
  Eigen::MatrixXd j_, r_tri_;  ///< J = L⁻ᵀQ; R, upper triangular in its top-left w × w
  Eigen::VectorXd dq_;         ///< Jᵀ a_p (nu)
  std::vector<int> col_begin_, col_end_;  ///< nonzero column span [begin, end) of each row
  std::vector<int> guess_;                ///< the working set carried into a solve

  std::vector<int> working_;      ///< ids held as equalities, at most nu
  std::vector<char> in_working_;  ///< per id
  bool factored_{false};          ///< v_ and s_ hold the factor of the current working set
  int changes_{0};
  bool proved_infeasible_{false};
};

}  // namespace dgap::mpc
