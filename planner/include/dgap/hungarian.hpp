// SPDX-License-Identifier: MIT
#pragma once

// Rectangular linear assignment (Hungarian method, Kuhn 1955) by shortest augmenting paths
// with dual potentials, O(n²·m). Workspace is sized once; Solve does not allocate while the
// problem fits the capacity given at construction.

#include <span>
#include <vector>

namespace dgap {

class HungarianSolver final {
 public:
  /// Workspace for problems with up to `max_dim` rows and columns.
  explicit HungarianSolver(int max_dim);

  /// Minimises the total cost of assigning rows to distinct columns of the row-major
  /// `rows × cols` matrix `cost`; min(rows, cols) pairs are made. row_to_col[i] is the column
  /// of row i or −1. Preconditions: finite costs, rows, cols ≤ max_dim, row_to_col.size() ≥ rows.
  /// @return the total cost of the assignment.
  double Solve(std::span<const double> cost, int rows, int cols, std::span<int> row_to_col);

 private:
  int max_dim_;
  std::vector<double> u_, v_, min_slack_;  // row and column potentials; slack per column
  std::vector<int> match_, way_;           // column → row (1-based, 0 = free); path back-links
  std::vector<char> used_;
};

}  // namespace dgap
