// SPDX-License-Identifier: MIT
#include "dgap/mpc/active_set_qp.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

#include "dgap/mpc/ipopt_qp_backend.hpp"
#include "dgap/mpc/mpc_solver.hpp"

namespace dgap::mpc {
namespace {

/// The inflated radius of the default planner config (0.225 m · inf_ratio 1) [m].
constexpr double kRInfl = 0.225;

MpcConfig TightConfig() {
  MpcConfig config;
  config.tol = 1e-10;  // Ipopt as the reference: converged far below the comparison tolerances
  config.max_iter = 300;
  config.max_cpu_time = 5.0;
  return config;
}

struct Problem {
  State x0{State::Zero()};
  std::vector<Eigen::Vector2d> p_des;
  std::optional<GapCone> gap;
  std::vector<Eigen::Vector2d> obstacles;
};

// A robot in a random cluttered scene: obstacle points on arcs around it, a desired path
// that may run through them, a gap cone half the time, speeds up to the limits.
Problem RandomProblem(std::mt19937& rng, const MpcConfig& config) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Problem p;
  p.x0 << 0.0, 0.0, config.v_max * unit(rng), config.v_max * unit(rng);
  const Eigen::Vector2d vel(1.2 * unit(rng), 1.2 * unit(rng));
  for (int k = 1; k <= config.horizon_steps; ++k) p.p_des.push_back(vel * (k * config.dt));
  const int clusters = 1 + static_cast<int>(3.0 * (unit(rng) + 1.0));
  for (int c = 0; c < clusters; ++c) {
    const double bearing = 3.14159 * unit(rng);
    const double range = 0.6 + 1.2 * (unit(rng) + 1.0);
    for (int i = -3; i <= 3; ++i) {
      const double b = bearing + 0.03 * i;
      p.obstacles.emplace_back(range * std::cos(b), range * std::sin(b));
    }
  }
  if (unit(rng) > 0.0) {
    const Eigen::Vector2d ahead =
        vel.norm() > 0.1 ? Eigen::Vector2d(vel.normalized()) : Eigen::Vector2d(1, 0);
    const Eigen::Vector2d side(-ahead.y(), ahead.x());
    p.gap = GapCone{.p_left = 2.0 * ahead + (0.4 + 0.3 * (unit(rng) + 1.0)) * side,
                    .p_right = 2.0 * ahead - (0.4 + 0.3 * (unit(rng) + 1.0)) * side};
  }
  return p;
}

QpPoint PointFor(const MpcQp& qp) {
  QpPoint point;
  point.Resize(qp.num_variables(), qp.num_constraints());
  return point;
}

void Update(MpcQp* qp, const Problem& p) {
  qp->Update(p.x0, p.p_des, p.gap ? &*p.gap : nullptr, p.obstacles);
}

// Largest violation of the KKT conditions at `s` in the sparse QP's own terms (Ipopt's
// conventions): stationarity ∇f + Jᵀλ − z_L + z_U = 0, bounds, signs, complementarity.
double KktResidual(const MpcQp& qp, const QpPoint& s) {
  const int nv = qp.num_variables();
  const int nc = qp.num_constraints();
  Eigen::VectorXd grad(nv), g(nc);
  qp.Condensable().Gradient(s.z.data(), grad.data());
  qp.Condensable().Constraints(s.z.data(), g.data());
  Eigen::VectorXd stationarity = grad - s.z_lower + s.z_upper;
  for (std::size_t e = 0; e < qp.jac_values().size(); ++e) {
    stationarity[qp.jac_cols()[e]] += qp.jac_values()[e] * s.lambda[qp.jac_rows()[e]];
  }
  double worst = stationarity.cwiseAbs().maxCoeff();
  for (int i = 0; i < nv; ++i) {
    worst = std::max(worst, qp.z_lower()[i] - s.z[i]);
    worst = std::max(worst, s.z[i] - qp.z_upper()[i]);
    worst = std::max({worst, -s.z_lower[i], -s.z_upper[i]});
    if (qp.z_lower()[i] > -kQpInfinity / 2) {
      worst = std::max(worst, std::abs(s.z_lower[i] * (s.z[i] - qp.z_lower()[i])));
    }
    if (qp.z_upper()[i] < kQpInfinity / 2) {
      worst = std::max(worst, std::abs(s.z_upper[i] * (qp.z_upper()[i] - s.z[i])));
    }
  }
  for (int r = 0; r < nc; ++r) {
    worst = std::max(worst, qp.g_lower()[r] - g[r]);
    worst = std::max(worst, g[r] - qp.g_upper()[r]);
    if (qp.g_lower()[r] == qp.g_upper()[r]) continue;  // equality: λ free
    // Only lower bounds are finite on the inequality rows: λ ≤ 0, λ·(g − g_L) = 0.
    worst = std::max(worst, s.lambda[r]);
    worst = std::max(worst, std::abs(s.lambda[r] * (g[r] - qp.g_lower()[r])));
  }
  return worst;
}

TEST(ActiveSetQpTest, UnconstrainedMinimiserNeedsNoWorkingSet) {
  const MpcConfig config = TightConfig();
  MpcQp qp(config, kRInfl);
  ActiveSetQp shortcut(&qp, 50);
  Problem p;
  p.x0 << 0.0, 0.0, 0.3, 0.1;
  for (int k = 1; k <= config.horizon_steps; ++k) {
    p.p_des.push_back(Eigen::Vector2d(0.4, 0.2) * (k * config.dt));
  }
  Update(&qp, p);
  QpPoint s = PointFor(qp);
  ASSERT_TRUE(shortcut.Solve(&s));
  EXPECT_EQ(shortcut.changes(), 0);
  EXPECT_EQ(shortcut.working_set_size(), 0);
  EXPECT_LT(KktResidual(qp, s), 1e-9);
  EXPECT_EQ(s.z_lower.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(s.z_upper.cwiseAbs().maxCoeff(), 0.0);
}

// On random cluttered problems, every point the shortcut accepts is a KKT point of the
// sparse QP and equals Ipopt's solution (at tol 1e-10), primal and dual; and it accepts most
// problems even from an empty working set.
TEST(ActiveSetQpTest, AcceptedPointsAreIpoptsSolution) {
  const MpcConfig config = TightConfig();
  MpcQp qp(config, kRInfl);
  ActiveSetQp shortcut(&qp, 100);
  IpoptQpBackend ipopt(IpoptQpSettingsOf(config), qp.Condensable());
  std::mt19937 rng(20261215);
  QpPoint start = PointFor(qp), reference = PointFor(qp), s = PointFor(qp);
  int accepted = 0, active_constraints = 0, compared = 0, proved = 0;
  constexpr int kProblems = 200;
  for (int t = 0; t < kProblems; ++t) {
    const Problem p = RandomProblem(rng, config);
    Update(&qp, p);
    const SolveOutcome outcome = ipopt.Solve(start, false, &reference);
    shortcut.ClearWorkingSet();
    const bool ok = shortcut.Solve(&s);
    if (!ok) {
      if (shortcut.proved_infeasible()) {
        ++proved;
        EXPECT_NE(outcome.status, SolveStatus::kSolved) << "problem " << t;
      }
      continue;
    }
    ++accepted;
    EXPECT_LT(KktResidual(qp, s), 1e-8) << "problem " << t;
    active_constraints += shortcut.working_set_size();
    if (outcome.status != SolveStatus::kSolved) {
      ADD_FAILURE() << "problem " << t << ": the shortcut found a KKT point, Ipopt did not";
      continue;
    }
    ++compared;
    EXPECT_NEAR((s.z - reference.z).cwiseAbs().maxCoeff(), 0.0, 2e-6) << "problem " << t;
    EXPECT_NEAR(s.objective, reference.objective, 1e-6 * (1.0 + std::abs(s.objective)));
    EXPECT_NEAR((s.lambda - reference.lambda).cwiseAbs().maxCoeff(), 0.0, 1e-4) << "problem " << t;
    EXPECT_NEAR((s.z_lower - reference.z_lower).cwiseAbs().maxCoeff(), 0.0, 1e-4);
    EXPECT_NEAR((s.z_upper - reference.z_upper).cwiseAbs().maxCoeff(), 0.0, 1e-4);
  }
  RecordProperty("accepted", accepted);
  RecordProperty("proved_infeasible", proved);
  EXPECT_GE(accepted, kProblems * 85 / 100);
  EXPECT_GT(active_constraints, accepted) << "the scenes must exercise constraints";
  EXPECT_GT(compared, 0);
}

TEST(ActiveSetQpTest, WorkingSetSeededFromIpoptSettlesWithoutChanges) {
  const MpcConfig config = TightConfig();
  MpcQp qp(config, kRInfl);
  ActiveSetQp shortcut(&qp, 50);
  IpoptQpBackend ipopt(IpoptQpSettingsOf(config), qp.Condensable());
  std::mt19937 rng(7);
  QpPoint start = PointFor(qp), reference = PointFor(qp), s = PointFor(qp);
  int seeded = 0;
  for (int t = 0; t < 50; ++t) {
    const Problem p = RandomProblem(rng, config);
    Update(&qp, p);
    if (ipopt.Solve(start, false, &reference).status != SolveStatus::kSolved) continue;
    shortcut.SeedFrom(reference);
    if (shortcut.working_set_size() == 0) continue;
    ++seeded;
    ASSERT_TRUE(shortcut.Solve(&s)) << "problem " << t;
    EXPECT_EQ(shortcut.changes(), 0) << "problem " << t;
    EXPECT_NEAR((s.z - reference.z).cwiseAbs().maxCoeff(), 0.0, 2e-6) << "problem " << t;
  }
  EXPECT_GT(seeded, 10);
}

// The Givens-updated factor ends at the refactoring solver's minimiser on the same random
// problems, cold and warm from the previous problem's working set (a receding horizon's
// situation: the guessed set is wrong in places and must be repaired).
TEST(ActiveSetQpTest, GivensUpdatesReachTheRefactoringSolversMinimiser) {
  const MpcConfig config = TightConfig();
  MpcQp qp(config, kRInfl);
  ActiveSetQp refactoring(qp.Condensable(), 200, WorkingSetFactor::kRefactor);
  ActiveSetQp givens_cold(qp.Condensable(), 200, WorkingSetFactor::kGivensUpdate);
  ActiveSetQp givens_warm(qp.Condensable(), 200, WorkingSetFactor::kGivensUpdate);
  std::mt19937 rng(20261217);
  QpPoint a = PointFor(qp), b = PointFor(qp), c = PointFor(qp);
  int compared = 0, warm_changes = 0, cold_changes = 0, infeasible = 0;
  for (int t = 0; t < 200; ++t) {
    const Problem p = RandomProblem(rng, config);
    Update(&qp, p);
    refactoring.ClearWorkingSet();
    givens_cold.ClearWorkingSet();
    const bool ok = refactoring.Solve(&a);
    const bool cold = givens_cold.Solve(&b);
    const bool warm = givens_warm.Solve(&c);
    if (!ok) {
      if (refactoring.proved_infeasible()) {
        ++infeasible;
        EXPECT_FALSE(cold) << "problem " << t;
        EXPECT_TRUE(givens_cold.proved_infeasible()) << "problem " << t;
      }
      givens_warm.ClearWorkingSet();
      continue;
    }
    ASSERT_TRUE(cold) << "problem " << t;
    ASSERT_TRUE(warm) << "problem " << t;
    ++compared;
    cold_changes += givens_cold.changes();
    warm_changes += givens_warm.changes();
    EXPECT_LT(KktResidual(qp, b), 1e-8) << "problem " << t;
    EXPECT_LT(KktResidual(qp, c), 1e-8) << "problem " << t;
    EXPECT_NEAR((a.z - b.z).cwiseAbs().maxCoeff(), 0.0, 1e-9) << "problem " << t;
    EXPECT_NEAR((a.z - c.z).cwiseAbs().maxCoeff(), 0.0, 1e-9) << "problem " << t;
    EXPECT_NEAR((a.lambda - c.lambda).cwiseAbs().maxCoeff(), 0.0, 1e-7) << "problem " << t;
    EXPECT_NEAR((a.z_lower - c.z_lower).cwiseAbs().maxCoeff(), 0.0, 1e-7) << "problem " << t;
    EXPECT_EQ(givens_cold.working_set_size(), refactoring.working_set_size()) << "problem " << t;
  }
  EXPECT_GT(compared, 150);
  EXPECT_GT(cold_changes, compared) << "the scenes must exercise constraints";
  EXPECT_GT(warm_changes, 0) << "the warm guesses must need repairs";
  RecordProperty("infeasible", infeasible);
}

// Re-solving the same problem from its own final working set needs no change, and the
// factor rebuilt from that guess gives the same point.
TEST(ActiveSetQpTest, GivensWarmStartOnTheSameProblemNeedsNoChange) {
  const MpcConfig config = TightConfig();
  MpcQp qp(config, kRInfl);
  ActiveSetQp givens(qp.Condensable(), 200, WorkingSetFactor::kGivensUpdate);
  std::mt19937 rng(5);
  QpPoint first = PointFor(qp), second = PointFor(qp);
  int repeated = 0;
  for (int t = 0; t < 40; ++t) {
    Update(&qp, RandomProblem(rng, config));
    givens.ClearWorkingSet();
    if (!givens.Solve(&first) || givens.working_set_size() == 0) continue;
    ++repeated;
    ASSERT_TRUE(givens.Solve(&second)) << "problem " << t;
    EXPECT_EQ(givens.changes(), 0) << "problem " << t;
    EXPECT_NEAR((first.z - second.z).cwiseAbs().maxCoeff(), 0.0, 1e-10) << "problem " << t;
  }
  EXPECT_GT(repeated, 10);
}

// Both barriers inside r_infl on opposite sides: no feasible point, so no KKT point.
TEST(ActiveSetQpTest, InfeasibleProblemIsProvedInfeasibleAsIpoptFinds) {
  const MpcConfig config = TightConfig();
  MpcQp qp(config, kRInfl);
  ActiveSetQp shortcut(&qp, 50);
  IpoptQpBackend ipopt(IpoptQpSettingsOf(config), qp.Condensable());
  Problem p;
  p.x0 << 0.0, 0.0, 0.5, 0.0;
  for (int k = 1; k <= config.horizon_steps; ++k) p.p_des.emplace_back(0.5 * k * config.dt, 0.0);
  p.obstacles = {{0.1, 0.0}, {-0.1, 0.0}};
  Update(&qp, p);
  QpPoint s = PointFor(qp);
  s.z.setConstant(42.0);
  EXPECT_FALSE(shortcut.Solve(&s));
  EXPECT_TRUE(shortcut.proved_infeasible());
  EXPECT_EQ(s.z[0], 42.0) << "a rejected solve leaves the point untouched";
  QpPoint start = PointFor(qp), reference = PointFor(qp);
  EXPECT_EQ(ipopt.Solve(start, false, &reference).status, SolveStatus::kInfeasible);
}

TEST(ActiveSetQpTest, ZeroBudgetAcceptsOnlyTheGuessedWorkingSet) {
  const MpcConfig config = TightConfig();
  MpcQp qp(config, kRInfl);
  ActiveSetQp shortcut(&qp, 0);
  Problem p;  // from rest toward a point 3 m/s away: the acceleration bounds must bind
  for (int k = 1; k <= config.horizon_steps; ++k) p.p_des.emplace_back(3.0 * k * config.dt, 0.0);
  Update(&qp, p);
  QpPoint s = PointFor(qp);
  EXPECT_FALSE(shortcut.Solve(&s));
  EXPECT_EQ(shortcut.changes(), 0);
  EXPECT_FALSE(shortcut.proved_infeasible()) << "out of budget, not infeasible";
}

// The solver with the shortcut and the solver without it drive the same receding-horizon
// episode past a pedestrian pair to the same commands; most solves skip Ipopt.
TEST(ActiveSetQpTest, SolverWithShortcutTracksLikeIpoptAlone) {
  MpcConfig with = TightConfig();
  MpcConfig without = with;
  without.active_set_changes = 0;
  MpcSolver fast(with, kRInfl), reference(without, kRInfl);
  std::vector<Eigen::Vector2d> obstacles;
  for (double x = -1.0; x <= 8.0; x += 0.05) {
    obstacles.emplace_back(x, 1.0);
    obstacles.emplace_back(x, -1.0);
  }
  for (int i = 0; i < 16; ++i) {
    const double a = 2.0 * 3.14159265 * i / 16;
    obstacles.emplace_back(3.0 + 0.25 * std::cos(a), 0.55 + 0.25 * std::sin(a));
  }
  const GapCone gap{.p_left = {3.0, 0.3}, .p_right = {3.0, -1.0}};
  State x(0.0, 0.3, 0.0, 0.0);
  Eigen::Vector2d v_prev = Eigen::Vector2d::Zero();
  int shortcut_solves = 0;
  constexpr int kSteps = 60;
  std::vector<Eigen::Vector2d> p_des(with.horizon_steps), relative(obstacles.size());
  for (int step = 0; step < kSteps; ++step) {
    for (int k = 1; k <= with.horizon_steps; ++k) {
      p_des[k - 1] = Eigen::Vector2d(std::min(x.x() + 0.8 * k * with.dt, 7.0), 0.0);
    }
    MpcInputs in;
    in.x0 = x;
    in.p_des = p_des;
    in.obstacles = obstacles;
    if (x.x() < 3.0) in.gap = gap;
    in.v_prev_cmd = v_prev;
    const MpcResult& a = fast.Solve(in);
    const MpcResult& b = reference.Solve(in);
    ASSERT_TRUE(HasSolution(a.status)) << "step " << step;
    ASSERT_TRUE(HasSolution(b.status)) << "step " << step;
    EXPECT_NEAR((a.v_cmd - b.v_cmd).norm(), 0.0, 1e-5) << "step " << step;
    if (a.active_set) {
      ++shortcut_solves;
      EXPECT_EQ(a.iterations, 0);
    }
    // The robot executes the command exactly (a perfect velocity controller).
    x.head<2>() += 0.5 * (x.tail<2>() + a.v_cmd) * 0.1;
    x.tail<2>() = a.v_cmd;
    v_prev = a.v_cmd;
  }
  EXPECT_GE(shortcut_solves, kSteps * 8 / 10);
}

}  // namespace
}  // namespace dgap::mpc
