// SPDX-License-Identifier: MIT
#include "dgap/hungarian.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>

namespace dgap {
namespace {

// Minimum over every injective map of the smaller side into the larger.
double BruteForce(const std::vector<double>& cost, int rows, int cols) {
  const int big = std::max(rows, cols);
  const int small = std::min(rows, cols);
  std::vector<int> perm(static_cast<std::size_t>(big));
  std::iota(perm.begin(), perm.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    double total = 0.0;
    for (int k = 0; k < small; ++k) {
      const int r = rows <= cols ? k : perm[static_cast<std::size_t>(k)];
      const int c = rows <= cols ? perm[static_cast<std::size_t>(k)] : k;
      total += cost[static_cast<std::size_t>(r * cols + c)];
    }
    best = std::min(best, total);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

TEST(HungarianTest, MatchesBruteForceOnRandomRectangularProblems) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  HungarianSolver solver(6);
  for (int trial = 0; trial < 400; ++trial) {
    const int rows = 1 + static_cast<int>(rng() % 6);
    const int cols = 1 + static_cast<int>(rng() % 6);
    std::vector<double> cost(static_cast<std::size_t>(rows * cols));
    for (double& c : cost) c = (trial % 3 == 0) ? std::floor(u(rng)) : u(rng);  // with ties
    std::vector<int> match(static_cast<std::size_t>(rows));
    const double total = solver.Solve(cost, rows, cols, match);
    EXPECT_NEAR(total, BruteForce(cost, rows, cols), 1e-9) << rows << "x" << cols;
    // A valid assignment: min(rows, cols) rows matched to distinct columns.
    std::vector<int> used(static_cast<std::size_t>(cols), 0);
    int matched = 0;
    for (int m : match) {
      if (m < 0) continue;
      ASSERT_LT(m, cols);
      EXPECT_EQ(used[static_cast<std::size_t>(m)]++, 0);
      ++matched;
    }
    EXPECT_EQ(matched, std::min(rows, cols));
  }
}

TEST(HungarianTest, EmptyProblemAssignsNothing) {
  HungarianSolver solver(4);
  std::vector<int> match(3, 5);
  EXPECT_EQ(solver.Solve({}, 3, 0, match), 0.0);
  for (int m : match) EXPECT_EQ(m, -1);
}

}  // namespace
}  // namespace dgap
