// SPDX-License-Identifier: MIT
#pragma once

// Private to the TEB planner: a symmetric positive definite band matrix with an in-place LDLᵀ
// factor, the linear algebra of the banded Levenberg-Marquardt backend (teb_banded.cpp). Every
// residual block of a band touches the variables of three consecutive poses (x, y, ΔT each),
// so JᵀJ is block-pentadiagonal: a scalar half-bandwidth of 7 holds it.

#include <vector>

namespace dgap::baselines {

class BandedSpdMatrix {
 public:
  /// Storage for order up to `capacity` and half-bandwidth `bandwidth`, allocated once.
  BandedSpdMatrix(int capacity, int bandwidth);

  /// Order n (≤ capacity), every entry zero. Never allocates.
  void Reset(int n);
  int size() const { return n_; }
  int bandwidth() const { return w_; }

  /// Entry (r, c) of the lower band: c ≤ r ≤ c + bandwidth (unchecked).
  double& At(int r, int c) { return a_[static_cast<std::size_t>(c) * (w_ + 1) + (r - c)]; }
  double At(int r, int c) const { return a_[static_cast<std::size_t>(c) * (w_ + 1) + (r - c)]; }
  /// Entry (r, c) of the symmetric matrix, zero outside the band.
  double Get(int r, int c) const;

  /// Replaces row and column j by those of the identity (a variable held fixed).
  void FixVariable(int j);
  /// y = A·x for the symmetric matrix (before Factor).
  void Multiply(const double* x, double* y) const;
  /// Copies another matrix of the same bandwidth (order and entries; no allocation).
  void CopyFrom(const BandedSpdMatrix& other);

  /// In-place LDLᵀ (L unit lower triangular in the band, D on the diagonal) in O(n·w²).
  /// False, the matrix left partly overwritten, when a pivot is not positive and finite
  /// (and, untouched, when the half-bandwidth exceeds 32).
  bool Factor();
  /// Solves A·x = b with the factor; b is overwritten by x.
  void Solve(double* b) const;

 private:
  int capacity_;
  int w_;
  int n_{0};
  std::vector<double> a_;  ///< column c's entries (c..c + w, c) at c·(w + 1)
};

}  // namespace dgap::baselines
