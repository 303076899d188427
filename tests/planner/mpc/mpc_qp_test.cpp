// SPDX-License-Identifier: MIT
#include "dgap/mpc/mpc_qp.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace dgap::mpc {
namespace {

/// The inflated radius of the default planner config (0.225 m · inf_ratio 1) [m].
constexpr double kRInfl = 0.225;

// A random decision vector (deterministic seed).
Eigen::VectorXd RandomZ(int size, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  Eigen::VectorXd z(size);
  for (int i = 0; i < size; ++i) z[i] = u(*rng);
  return z;
}

struct Fixture {
  MpcConfig config;
  MpcQp qp{config, kRInfl};
  State x0{0.3, -0.1, 0.5, 0.2};
  std::vector<Eigen::Vector2d> p_des;
  std::vector<Eigen::Vector2d> obstacles{{1.0, 0.2}, {1.1, 0.25}, {-0.7, 0.4}, {0.1, -1.5}};
  GapCone gap{.p_left = {3.0, 1.0}, .p_right = {3.0, -1.0}};

  Fixture() {
    for (int k = 1; k <= config.horizon_steps; ++k) p_des.emplace_back(0.3 + 0.2 * k, -0.1);
    qp.Update(x0, p_des, &gap, obstacles);
  }
};

TEST(MpcQpTest, StructureIsFixedAndFreeOfDuplicates) {
  Fixture f;
  const std::vector<int> rows(f.qp.jac_rows().begin(), f.qp.jac_rows().end());
  const std::vector<int> cols(f.qp.jac_cols().begin(), f.qp.jac_cols().end());
  std::set<std::pair<int, int>> seen;
  for (std::size_t e = 0; e < rows.size(); ++e) {
    EXPECT_TRUE(seen.insert({rows[e], cols[e]}).second) << "duplicate entry " << e;
    EXPECT_LT(rows[e], f.qp.num_constraints());
    EXPECT_LT(cols[e], f.qp.num_variables());
  }
  // Another update with no gap and no obstacles keeps the same pattern.
  f.qp.Update(f.x0, f.p_des, nullptr, {});
  EXPECT_TRUE(std::equal(rows.begin(), rows.end(), f.qp.jac_rows().begin()));
  EXPECT_TRUE(std::equal(cols.begin(), cols.end(), f.qp.jac_cols().begin()));
  EXPECT_EQ(f.qp.cone_steps(), 0);
  EXPECT_EQ(f.qp.active_barriers(), 0);
  // Every inactive inequality is the trivially true 0 ≥ −1.
  Eigen::VectorXd g(f.qp.num_constraints());
  f.qp.Condensable().Constraints(Eigen::VectorXd::Ones(f.qp.num_variables()).eval().data(),
                                 g.data());
  for (int row = 4 * f.config.horizon_steps; row < f.qp.num_constraints(); ++row) {
    EXPECT_EQ(g[row], 0.0);
    EXPECT_LT(f.qp.g_lower()[row], 0.0);
  }
}

TEST(MpcQpTest, ConstraintRowsMatchTheirDefinitionsOnRandomPoints) {
  Fixture f;
  const MpcConfig& c = f.config;
  const int n = c.horizon_steps;
  const DoubleIntegrator model(c.dt);
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd z = RandomZ(f.qp.num_variables(), &rng);
    Eigen::VectorXd g(f.qp.num_constraints());
    f.qp.Condensable().Constraints(z.data(), g.data());
    auto x = [&](int k) -> State {
      return k == 0 ? f.x0 : State(z.segment<4>(f.qp.StateIndex(k)));
    };
    auto u = [&](int k) -> Input { return z.segment<2>(f.qp.InputIndex(k)); };
    for (int k = 0; k < n; ++k) {
      // Row value minus its (equality) bound is the dynamics residual.
      const State residual = x(k + 1) - model.Step(x(k), u(k));
      for (int i = 0; i < 4; ++i) {
        const int row = f.qp.DynamicsRow(k) + i;
        EXPECT_NEAR(g[row] - f.qp.g_lower()[row], residual[i], 1e-12);
        EXPECT_EQ(f.qp.g_lower()[row], f.qp.g_upper()[row]);
      }
    }
    for (int j = 0; j < f.qp.num_barrier_slots(); ++j) {
      if (!f.qp.barrier_active(j)) continue;
      const Eigen::Vector2d o = f.qp.barrier_point(j);
      const Eigen::Vector2d nrm = f.qp.barrier_normal(j);
      auto h = [&](int k) { return nrm.dot(x(k).head<2>() - o) - kRInfl * c.inflation_margin; };
      for (int k = 0; k < n; ++k) {
        const int row = f.qp.BarrierRow(j, k);
        EXPECT_NEAR(g[row] - f.qp.g_lower()[row], h(k + 1) - (1 - c.barrier_gamma) * h(k), 1e-12);
      }
    }
  }
}

TEST(MpcQpTest, BarrierPointsAreTheNearestPerBearingSector) {
  Fixture f;
  // (1.0, 0.2) shadows (1.1, 0.25) in the same sector; the two others are alone in theirs.
  EXPECT_EQ(f.qp.active_barriers(), 3);
  int found = 0;
  for (int j = 0; j < f.qp.num_barrier_slots(); ++j) {
    if (!f.qp.barrier_active(j)) continue;
    const Eigen::Vector2d o = f.qp.barrier_point(j);
    EXPECT_NE(o, Eigen::Vector2d(1.1, 0.25));
    const Eigen::Vector2d n = f.qp.barrier_normal(j);
    const Eigen::Vector2d radial = (f.x0.head<2>() - o).normalized();
    EXPECT_NEAR(n.norm(), 1.0, 1e-12);
    EXPECT_GT(n.dot(f.x0.head<2>() - o), kRInfl * f.config.inflation_margin)
        << "p_0 strictly inside";
    if (o == Eigen::Vector2d(1.0, 0.2)) {
      // The desired path passes 0.3 m below this point: the radial tangent cuts it off by
      // more than a metre; the turned one keeps it (nearly: sampled tangents) outside.
      auto worst = [&](const Eigen::Vector2d& normal) {
        double m = 1e9;
        for (const Eigen::Vector2d& d : f.p_des) m = std::min(m, normal.dot(d - o));
        return m - kRInfl * f.config.inflation_margin;
      };
      EXPECT_LT(worst(radial), -1.0);
      EXPECT_GT(worst(n), -0.02);
    } else {
      EXPECT_NEAR((n - radial).norm(), 0.0, 1e-12) << "radial when the path allows it";
    }
    ++found;
  }
  EXPECT_EQ(found, 3);
}

TEST(MpcQpTest, ObjectiveAndGradientMatchTheTrackingCost) {
  Fixture f;
  const MpcConfig& c = f.config;
  std::mt19937_64 rng(11);
  const Eigen::VectorXd z = RandomZ(f.qp.num_variables(), &rng);
  double expected = 0.0;
  for (int k = 1; k <= c.horizon_steps; ++k) {
    const double w = k == c.horizon_steps ? c.qf_position : c.q_position;
    expected += w * (z.segment<2>(f.qp.StateIndex(k)) - f.p_des[k - 1]).squaredNorm();
    expected += c.r_acceleration * z.segment<2>(f.qp.InputIndex(k - 1)).squaredNorm();
  }
  EXPECT_NEAR(f.qp.Condensable().Objective(z.data()), expected, 1e-9);
  // Gradient against central differences (exact for a quadratic up to rounding).
  Eigen::VectorXd grad(z.size());
  f.qp.Condensable().Gradient(z.data(), grad.data());
  for (int i = 0; i < z.size(); ++i) {
    Eigen::VectorXd zp = z, zm = z;
    zp[i] += 1e-5;
    zm[i] -= 1e-5;
    EXPECT_NEAR(
        grad[i],
        (f.qp.Condensable().Objective(zp.data()) - f.qp.Condensable().Objective(zm.data())) / 2e-5,
        1e-6);
  }
}

}  // namespace
}  // namespace dgap::mpc
