// SPDX-License-Identifier: MIT
#include "dgap/hungarian.hpp"

#include <cassert>
#include <limits>

namespace dgap {

HungarianSolver::HungarianSolver(int max_dim)
    : max_dim_(max_dim),
      u_(static_cast<std::size_t>(max_dim + 1)),
      v_(static_cast<std::size_t>(max_dim + 1)),
      min_slack_(static_cast<std::size_t>(max_dim + 1)),
      match_(static_cast<std::size_t>(max_dim + 1)),
      way_(static_cast<std::size_t>(max_dim + 1)),
      used_(static_cast<std::size_t>(max_dim + 1)) {}

double HungarianSolver::Solve(std::span<const double> cost, int rows, int cols,
                              std::span<int> row_to_col) {
  assert(rows <= max_dim_ && cols <= max_dim_);
  assert(static_cast<int>(row_to_col.size()) >= rows);
  for (int i = 0; i < rows; ++i) row_to_col[static_cast<std::size_t>(i)] = -1;
  if (rows == 0 || cols == 0) return 0.0;
  // The method needs n ≤ m; a tall matrix is solved transposed.
  const bool transposed = rows > cols;
  const int n = transposed ? cols : rows;
  const int m = transposed ? rows : cols;
  auto a = [&](int i, int j) {  // 1-based, in the (n × m) orientation
    const int r = transposed ? j - 1 : i - 1;
    const int c = transposed ? i - 1 : j - 1;
    return cost[static_cast<std::size_t>(r * cols + c)];
  };
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (int j = 0; j <= m; ++j) {
    v_[j] = 0.0;
    match_[j] = 0;
  }
  for (int i = 0; i <= n; ++i) u_[i] = 0.0;

  for (int i = 1; i <= n; ++i) {
    // Grow an alternating tree from row i until it reaches a free column (Dijkstra on
    // reduced costs), then flip the path.
    match_[0] = i;
    int j0 = 0;
    for (int j = 0; j <= m; ++j) {
      min_slack_[j] = kInf;
      used_[j] = 0;
    }
    do {
      used_[j0] = 1;
      const int i0 = match_[j0];
      double delta = kInf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used_[j]) continue;
        const double reduced = a(i0, j) - u_[i0] - v_[j];
        if (reduced < min_slack_[j]) {
          min_slack_[j] = reduced;
          way_[j] = j0;
        }
        if (min_slack_[j] < delta) {
          delta = min_slack_[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used_[j]) {
          u_[match_[j]] += delta;
          v_[j] -= delta;
        } else {
          min_slack_[j] -= delta;
        }
      }
      j0 = j1;
    } while (match_[j0] != 0);
    do {
      const int j1 = way_[j0];
      match_[j0] = match_[j1];
      j0 = j1;
    } while (j0 != 0);
  }

  double total = 0.0;
  for (int j = 1; j <= m; ++j) {
    if (match_[j] == 0) continue;
    const int row = transposed ? j - 1 : match_[j] - 1;
    const int col = transposed ? match_[j] - 1 : j - 1;
    row_to_col[static_cast<std::size_t>(row)] = col;
    total += cost[static_cast<std::size_t>(row * cols + col)];
  }
  return total;
}

}  // namespace dgap
