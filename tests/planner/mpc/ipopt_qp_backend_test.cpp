// SPDX-License-Identifier: MIT
#include "dgap/mpc/ipopt_qp_backend.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <vector>

#include "dgap/mpc/mpc_solver.hpp"

namespace dgap::mpc {
namespace {

/// The inflated radius of the default planner config (0.225 m · inf_ratio 1) [m].
constexpr double kRInfl = 0.225;

MpcConfig TightConfig() {
  MpcConfig config;
  config.tol = 1e-9;
  config.max_iter = 300;
  config.max_cpu_time = 5.0;
  return config;
}

QpPoint PointFor(const MpcQp& qp) {
  QpPoint point;
  point.Resize(qp.num_variables(), qp.num_constraints());
  return point;
}

/// Largest violation of the QP's bounds and constraint rows at z.
double Infeasibility(const MpcQp& qp, const Eigen::VectorXd& z) {
  Eigen::VectorXd g(qp.num_constraints());
  qp.Condensable().Constraints(z.data(), g.data());
  double worst = 0.0;
  for (int i = 0; i < qp.num_variables(); ++i) {
    worst = std::max({worst, qp.z_lower()[i] - z[i], z[i] - qp.z_upper()[i]});
  }
  for (int r = 0; r < qp.num_constraints(); ++r) {
    worst = std::max({worst, qp.g_lower()[r] - g[r], g[r] - qp.g_upper()[r]});
  }
  return worst;
}

/// A robot at rest asked to follow a point moving along +x at 0.5 m/s, and Ipopt on its QP
/// with the tracking MPC's settings.
struct StraightLine {
  explicit StraightLine(const MpcConfig& c)
      : config(c), qp(c, kRInfl), backend(IpoptQpSettingsOf(c), qp.Condensable()) {
    std::vector<Eigen::Vector2d> p_des;
    for (int k = 1; k <= config.horizon_steps; ++k) p_des.emplace_back(0.5 * k * config.dt, 0.0);
    qp.Update(State::Zero(), p_des, nullptr, {});
  }
  /// A cold solve from z = 0.
  SolveOutcome SolveCold(QpPoint* solution) {
    QpPoint start = PointFor(qp);
    start.z.setZero();
    *solution = PointFor(qp);
    return backend.Solve(start, false, solution);
  }

  MpcConfig config;
  MpcQp qp;
  IpoptQpBackend backend;
};

TEST(IpoptQpBackendTest, ColdSolveConvergesToAFeasiblePointThatMovesAlongThePath) {
  StraightLine line(TightConfig());
  QpPoint solution;
  const SolveOutcome outcome = line.SolveCold(&solution);
  ASSERT_EQ(outcome.status, SolveStatus::kSolved);
  EXPECT_GT(outcome.iterations, 0);
  EXPECT_LT(Infeasibility(line.qp, solution.z), 1e-6);
  // The first input accelerates towards +x, not sideways.
  EXPECT_GT(solution.z[line.qp.InputIndex(0)], 0.1);
  EXPECT_NEAR(solution.z[line.qp.InputIndex(0) + 1], 0.0, 1e-6);
}

TEST(IpoptQpBackendTest, WarmSolveFromTheSolutionStaysThereInFewerIterations) {
  StraightLine line(TightConfig());
  QpPoint first;
  const SolveOutcome a = line.SolveCold(&first);
  QpPoint second = PointFor(line.qp);
  const SolveOutcome b = line.backend.Solve(first, true, &second);
  ASSERT_EQ(a.status, SolveStatus::kSolved);
  ASSERT_EQ(b.status, SolveStatus::kSolved);
  EXPECT_LE(b.iterations, a.iterations);
  EXPECT_LT((second.z - first.z).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_NEAR(second.objective, first.objective, 1e-6);
}

TEST(IpoptQpBackendTest, TheIterationBudgetBinds) {
  MpcConfig config = TightConfig();
  config.max_iter = 1;
  StraightLine line(config);
  QpPoint solution;
  EXPECT_EQ(line.SolveCold(&solution).status, SolveStatus::kMaxIter);
}

TEST(IpoptQpBackendTest, UnknownOptionsAreRejected) {
  StraightLine line(TightConfig());
  EXPECT_TRUE(line.backend.SetOption("max_iter", "50"));
  EXPECT_FALSE(line.backend.SetOption("no_such_ipopt_option", "1"));
}

}  // namespace
}  // namespace dgap::mpc
