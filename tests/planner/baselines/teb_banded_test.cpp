// SPDX-License-Identifier: MIT
// The banded LDLᵀ against a dense Cholesky, and the banded Levenberg-Marquardt backend against
// the Ceres backend on the same bands: same optimum, the bound ΔT ≥ kMinTimeDiff kept, p_0 and
// the last pose fixed.
#include "../../../planner/src/baselines/teb_banded.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <random>
#include <vector>

#include "../../../planner/src/baselines/teb_band.hpp"
#include "support/violation_messages.hpp"

namespace dgap::baselines {
namespace {

// A random symmetric positive definite matrix of half-bandwidth w: BᵀB + I for a random B
// whose rows reach w/2 columns on either side, stored in both forms.
void RandomBandSpd(int n, int w, std::mt19937* rng, BandedSpdMatrix* banded,
                   Eigen::MatrixXd* dense) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, n);
  for (int r = 0; r < n; ++r) {
    for (int c = std::max(0, r - w / 2); c <= std::min(n - 1, r + w / 2); ++c) b(r, c) = u(*rng);
  }
  *dense = b.transpose() * b + Eigen::MatrixXd::Identity(n, n);
  banded->Reset(n);
  for (int c = 0; c < n; ++c) {
    for (int r = c; r <= std::min(n - 1, c + w); ++r) banded->At(r, c) = (*dense)(r, c);
  }
}

TEST(BandedSpdMatrixTest, SolvesLikeADenseCholeskyOnRandomBandMatrices) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  BandedSpdMatrix banded(200, 8);
  for (const int n : {1, 2, 5, 9, 30, 180}) {
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::MatrixXd dense;
      RandomBandSpd(n, 8, &rng, &banded, &dense);
      // The band holds the matrix exactly (nothing outside it).
      for (int r = 0; r < n; ++r) {
        for (int c = 0; c < n; ++c) ASSERT_EQ(banded.Get(r, c), dense(r, c)) << r << "," << c;
      }
      Eigen::VectorXd rhs(n), product(n);
      for (int i = 0; i < n; ++i) rhs[i] = u(rng);
      banded.Multiply(rhs.data(), product.data());
      EXPECT_LT((product - dense * rhs).cwiseAbs().maxCoeff(), 1e-12);
      const Eigen::VectorXd expected = dense.llt().solve(rhs);
      ASSERT_TRUE(banded.Factor());
      Eigen::VectorXd x = rhs;
      banded.Solve(x.data());
      EXPECT_LT((x - expected).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + expected.norm())) << n;
      // L·D·Lᵀ reproduces the matrix.
      Eigen::MatrixXd l = Eigen::MatrixXd::Identity(n, n);
      Eigen::VectorXd d(n);
      for (int c = 0; c < n; ++c) {
        d[c] = banded.At(c, c);
        for (int r = c + 1; r <= std::min(n - 1, c + 8); ++r) l(r, c) = banded.At(r, c);
      }
      EXPECT_LT((l * d.asDiagonal() * l.transpose() - dense).cwiseAbs().maxCoeff(), 1e-10);
    }
  }
}

TEST(BandedSpdMatrixTest, RejectsAnIndefiniteMatrixAndFixesVariables) {
  BandedSpdMatrix m(4, 2);
  m.Reset(3);
  m.At(0, 0) = 1.0;
  m.At(1, 0) = 2.0;  // [[1 2], [2 1]] is indefinite
  m.At(1, 1) = 1.0;
  m.At(2, 2) = 1.0;
  EXPECT_FALSE(m.Factor());
  m.Reset(3);
  m.At(0, 0) = 1.0;
  m.At(1, 0) = 2.0;
  m.At(1, 1) = 1.0;
  m.At(2, 1) = 0.5;
  m.At(2, 2) = 3.0;
  m.FixVariable(1);  // row and column 1 become the identity's
  EXPECT_EQ(m.Get(0, 1), 0.0);
  EXPECT_EQ(m.Get(2, 1), 0.0);
  EXPECT_EQ(m.Get(1, 1), 1.0);
  ASSERT_TRUE(m.Factor());
  double b[3] = {2.0, 0.0, 6.0};
  m.Solve(b);
  EXPECT_DOUBLE_EQ(b[0], 2.0);
  EXPECT_DOUBLE_EQ(b[1], 0.0);
  EXPECT_DOUBLE_EQ(b[2], 2.0);
}

// A band from (0, 0) to (goal, 0) with `poses` poses, obstacle points associated as the
// planner does, and the start velocity v0.
struct Fixture {
  TebConfig config;
  TebBand band;

  Fixture(const TebConfig& c, int poses, double goal, const std::vector<Eigen::Vector2d>& points,
          double v0, bool final_goal)
      : config(c), band(c) {
    for (int i = 0; i < poses; ++i) {
      band.poses.emplace_back(goal * i / (poses - 1), 0.02 * std::sin(1.3 * i));
    }
    for (int i = 0; i + 1 < poses; ++i) band.time_diffs.push_back(0.3);
    band.v_start = {v0, 0.0};
    band.final_goal = final_goal;
    std::vector<Eigen::Vector2d> scratch;
    scratch.reserve(2048);
    band.Associate(points, config, &scratch);
  }
};

TebSolveOutcome SolveWith(const char* solver, Fixture* f) {
  TebConfig c = f->config;
  c.solver = solver;
  TebSolver s(c, &f->band);
  return s.Solve();
}

struct Case {
  int poses;
  double goal;
  std::vector<Eigen::Vector2d> points;
  double v0;
  bool final_goal;
};

std::vector<Case> Cases() {
  return {
      {12, 3.0, {}, 0.0, true},
      {17, 4.0, {{2.0, -0.35}}, 0.5, false},
      {25, 6.0, {{2.0, -0.3}, {2.2, 0.4}, {4.0, 0.1}, {4.3, -0.2}}, 1.0, true},
      {40, 9.0, {{1.0, 0.5}, {3.0, -0.2}, {3.2, -0.4}, {6.0, 0.3}, {8.0, 0.0}}, 0.3, false},
      {60, 5.0, {{1.0, 0.2}, {2.5, -0.3}}, 0.0, true},  // dense: intervals pushed down
  };
}

TEST(TebBandedSolverTest, ReachesTheCeresOptimumWhenBothConverge) {
  // Run to convergence, the banded solver ends at least as low as Ceres, and Ceres started from
  // the banded solution finds nothing lower: the same (local) optimum or a better one.
  TebConfig config;
  config.no_inner_iterations = 200;
  for (const Case& c : Cases()) {
    Fixture banded(config, c.poses, c.goal, c.points, c.v0, c.final_goal);
    Fixture ceres(config, c.poses, c.goal, c.points, c.v0, c.final_goal);
    const TebSolveOutcome a = SolveWith("banded", &banded);
    const TebSolveOutcome b = SolveWith("ceres", &ceres);
    EXPECT_EQ(a.status, SolveStatus::kSolved) << c.poses;
    ASSERT_TRUE(TebBandUsable(b.status)) << c.poses;
    EXPECT_LE(banded.band.cost, ceres.band.cost + 1e-4 * (1.0 + ceres.band.cost)) << c.poses;
    const double optimum = banded.band.cost;
    ASSERT_TRUE(TebBandUsable(SolveWith("ceres", &banded).status));
    EXPECT_NEAR(banded.band.cost, optimum, 1e-5 * (1.0 + optimum)) << c.poses;
  }
}

TEST(TebBandedSolverTest, MatchesCeresWithinTheOriginalsIterationBudget) {
  // Four outer × five inner iterations, as the planner runs them: the banded band ends as low
  // as the Ceres one (within 2 %) or lower.
  const TebConfig config;
  for (const Case& c : Cases()) {
    Fixture banded(config, c.poses, c.goal, c.points, c.v0, c.final_goal);
    Fixture ceres(config, c.poses, c.goal, c.points, c.v0, c.final_goal);
    for (int outer = 0; outer < config.no_outer_iterations; ++outer) {
      ASSERT_TRUE(TebBandUsable(SolveWith("banded", &banded).status));
      ASSERT_TRUE(TebBandUsable(SolveWith("ceres", &ceres).status));
    }
    EXPECT_LE(banded.band.cost, ceres.band.cost * 1.02 + 1e-6) << c.poses;
  }
}

TEST(TebBandedSolverTest, KeepsTheBoundAndTheFixedEnds) {
  TebConfig config;
  config.no_inner_iterations = 50;
  config.weight_shortest_path = 0.0;
  for (const Case& c : Cases()) {
    Fixture f(config, c.poses, c.goal, c.points, c.v0, c.final_goal);
    const Eigen::Vector2d start = f.band.poses.front();
    const Eigen::Vector2d end = f.band.poses.back();
    ASSERT_TRUE(TebBandUsable(SolveWith("banded", &f).status));
    EXPECT_EQ(f.band.poses.front(), start);
    EXPECT_EQ(f.band.poses.back(), end);
    for (const double dt : f.band.time_diffs) EXPECT_GE(dt, TebBand::kMinTimeDiff);
  }
  // 60 poses over 0.2 m without the acceleration terms: time optimality drives the intervals
  // to the bound (the speed limit would allow 0.0037 s).
  config.weight_acc_lim_x = 0.0;
  Fixture f(config, 60, 0.2, {}, 0.0, false);
  ASSERT_TRUE(TebBandUsable(SolveWith("banded", &f).status));
  int at_bound = 0;
  for (const double dt : f.band.time_diffs) {
    EXPECT_GE(dt, TebBand::kMinTimeDiff);
    at_bound += dt <= TebBand::kMinTimeDiff * (1.0 + 1e-9) ? 1 : 0;
  }
  EXPECT_GT(at_bound, 0);
  Fixture g(config, 60, 0.2, {}, 0.0, false);
  ASSERT_TRUE(TebBandUsable(SolveWith("ceres", &g).status));
  EXPECT_LE(f.band.cost, g.band.cost * 1.02 + 1e-9);
}

TEST(TebBandedSolverTest, AnEmptyBandIsAFailureAndTheConfigNamesTheSolver) {
  TebConfig config;
  TebBand band(config);
  band.poses.push_back({0.0, 0.0});
  TebSolver solver(config, &band);
  EXPECT_EQ(solver.Solve().status, SolveStatus::kFailed);
  config.solver = "g2o";
  const std::vector<std::string> errors = dgap::test::Messages(Validate(config));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "solver: must be banded or ceres (got g2o)");
}

// Σ over the free poses and their associated points of the two obstacle penalties, weights as
// the solver applies them (weight_obstacle × the band's adapted scale; weight_inflation).
double ObstacleCostByHand(const Fixture& f) {
  const TebConfig& c = f.config;
  const int k = c.obstacles_per_pose;
  double sum = 0.0;
  for (int i = 1; i < f.band.segments(); ++i) {
    for (int j = 0; j < f.band.obstacle_count[i]; ++j) {
      const double d =
          (f.band.poses[i] - f.band.obstacles[static_cast<std::size_t>(i) * k + j]).norm();
      const double hard =
          std::max(0.0, c.robot_radius + c.min_obstacle_dist + c.penalty_epsilon - d);
      const double soft = std::max(0.0, c.robot_radius + c.inflation_dist - d);
      sum += c.weight_obstacle * f.band.obstacle_weight_scale * hard * hard +
             c.weight_inflation * soft * soft;
    }
  }
  return sum;
}

TEST(TebBandedSolverTest, InflationAndTheAdaptedObstacleWeightEnterBothBackendsAlike) {
  // weight_inflation's margin and weight_adapt_factor's scale on weight_obstacle: in both
  // backends obstacle_cost is exactly the two penalties at the solved band, and each backend
  // started from the other's solution finds a cost no higher than the other's (the same
  // objective). Run to convergence from the same start they may settle in different local
  // optima: the heavier terms make the problem less convex.
  TebConfig config;
  config.no_inner_iterations = 200;
  config.weight_inflation = 0.1;
  config.inflation_dist = 0.6;
  for (const Case& c : Cases()) {
    if (c.points.empty()) continue;
    Fixture banded(config, c.poses, c.goal, c.points, c.v0, c.final_goal);
    Fixture ceres(config, c.poses, c.goal, c.points, c.v0, c.final_goal);
    banded.band.obstacle_weight_scale = ceres.band.obstacle_weight_scale = 4.0;
    ASSERT_TRUE(TebBandUsable(SolveWith("banded", &banded).status)) << c.poses;
    ASSERT_TRUE(TebBandUsable(SolveWith("ceres", &ceres).status)) << c.poses;
    EXPECT_NEAR(banded.band.obstacle_cost, ObstacleCostByHand(banded), 1e-9) << c.poses;
    EXPECT_NEAR(ceres.band.obstacle_cost, ObstacleCostByHand(ceres), 1e-9) << c.poses;
    // The inflation margin is wider than the hard one, so it pays wherever a pose is near.
    EXPECT_GT(banded.band.obstacle_cost, 0.0) << c.poses;
    const double banded_cost = banded.band.cost;
    const double ceres_cost = ceres.band.cost;
    ASSERT_TRUE(TebBandUsable(SolveWith("ceres", &banded).status));
    ASSERT_TRUE(TebBandUsable(SolveWith("banded", &ceres).status));
    EXPECT_LE(banded.band.cost, banded_cost * (1.0 + 1e-9) + 1e-12) << c.poses;
    EXPECT_LE(ceres.band.cost, ceres_cost * (1.0 + 1e-9) + 1e-12) << c.poses;
    EXPECT_NEAR(ceres.band.obstacle_cost, ObstacleCostByHand(ceres), 1e-9) << c.poses;
  }
}

TEST(TebBandedSolverTest, AHeavierObstacleWeightKeepsTheBandFartherFromAPointOnItsPath) {
  // The effect weight_adapt_factor relies on: the same band solved with weight_obstacle scaled
  // by 8 (factor 2, the fourth outer iteration) passes the point with more clearance.
  const TebConfig config;
  const std::vector<Eigen::Vector2d> points{{2.0, 0.05}};
  auto clearance = [&](double scale) {
    Fixture f(config, 17, 4.0, points, 0.5, false);
    f.band.obstacle_weight_scale = scale;
    for (int outer = 0; outer < config.no_outer_iterations; ++outer) {
      EXPECT_TRUE(TebBandUsable(SolveWith("banded", &f).status));
    }
    double nearest = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2d& p : f.band.poses)
      nearest = std::min(nearest, (p - points[0]).norm());
    return nearest;
  };
  EXPECT_GT(clearance(8.0), clearance(1.0));
}

TEST(TebBandedSolverTest, TheNewObstacleOptionsAreValidated) {
  TebConfig config;
  config.inflation_dist = -0.1;
  config.weight_inflation = -1.0;
  config.weight_adapt_factor = 0.5;
  const std::vector<std::string> errors = dgap::test::Messages(Validate(config));
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(errors[0], "inflation_dist: must be >= 0 (got -0.1)");
  EXPECT_EQ(errors[1], "weight_inflation: must be >= 0 (got -1)");
  EXPECT_EQ(errors[2], "weight_adapt_factor: must be in [1, 100] (got 0.5)");
}

}  // namespace
}  // namespace dgap::baselines
