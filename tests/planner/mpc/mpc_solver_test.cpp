// SPDX-License-Identifier: MIT
#include "dgap/mpc/mpc_solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <ctime>
#include <limits>
#include <stdexcept>
#include <vector>

namespace dgap::mpc {
namespace {

/// The inflated radius of the default planner config (0.225 m · inf_ratio 1) [m].
constexpr double kRInfl = 0.225;

constexpr double kConstraintTol = 1e-6;

MpcConfig TestConfig() {
  MpcConfig config;
  config.tol = 1e-9;  // tight, so the comparisons below test the formulation, not Ipopt's tol
  config.max_cpu_time = 1.0;
  config.max_iter = 200;
  return config;
}

// For the tests of Ipopt's own behaviour (iterations, warm start, budgets): no shortcut.
MpcConfig IpoptOnlyConfig() {
  MpcConfig config = TestConfig();
  config.active_set_changes = 0;
  return config;
}

// Desired positions p_1..p_N on a straight line from `start` at constant velocity.
std::vector<Eigen::Vector2d> StraightPath(const Eigen::Vector2d& start, const Eigen::Vector2d& vel,
                                          const MpcConfig& config) {
  std::vector<Eigen::Vector2d> path;
  for (int k = 1; k <= config.horizon_steps; ++k) path.push_back(start + vel * (k * config.dt));
  return path;
}

// Closed-form minimiser of the unconstrained problem: stacked inputs U, X = Φ x0 + Γ U.
Eigen::VectorXd DenseLqInputs(const MpcConfig& c, const State& x0,
                              const std::vector<Eigen::Vector2d>& p_des) {
  const int n = c.horizon_steps;
  const DoubleIntegrator model(c.dt);
  Eigen::MatrixXd phi = Eigen::MatrixXd::Zero(2 * n, 4);  // positions p_1..p_N from x0
  Eigen::MatrixXd gamma = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  Eigen::Matrix4d a_pow = Eigen::Matrix4d::Identity();
  for (int k = 1; k <= n; ++k) {
    a_pow = model.A * a_pow;  // A^k
    phi.block(2 * (k - 1), 0, 2, 4) = a_pow.topRows<2>();
    Eigen::Matrix4d a_j = Eigen::Matrix4d::Identity();  // A^(k−1−j) for j = k−1 .. 0
    for (int j = k - 1; j >= 0; --j) {
      gamma.block(2 * (k - 1), 2 * j, 2, 2) = (a_j * model.B).topRows<2>();
      a_j = model.A * a_j;
    }
  }
  Eigen::VectorXd w(2 * n), d(2 * n);
  for (int k = 1; k <= n; ++k) {
    w.segment<2>(2 * (k - 1)).setConstant(k == n ? c.qf_position : c.q_position);
    d.segment<2>(2 * (k - 1)) = p_des[k - 1];
  }
  const Eigen::MatrixXd h = gamma.transpose() * w.asDiagonal() * gamma +
                            c.r_acceleration * Eigen::MatrixXd::Identity(2 * n, 2 * n);
  const Eigen::VectorXd rhs = gamma.transpose() * w.asDiagonal() * (d - phi * x0);
  return h.ldlt().solve(rhs);
}

TEST(MpcSolverTest, UnconstrainedSolutionMatchesClosedFormLq) {
  const MpcConfig config = TestConfig();
  MpcSolver solver(config, kRInfl);
  const State x0(0.1, -0.2, 0.3, 0.1);
  const auto p_des = StraightPath({0.1, -0.2}, {0.4, 0.2}, config);
  MpcInputs in;
  in.x0 = x0;
  in.p_des = p_des;
  const MpcResult& r = solver.Solve(in);
  ASSERT_EQ(r.status, MpcStatus::kSolved);

  const Eigen::VectorXd u_ref = DenseLqInputs(config, x0, p_des);
  const DoubleIntegrator model(config.dt);
  State x = x0;
  for (int k = 0; k < config.horizon_steps; ++k) {
    const Input u = u_ref.segment<2>(2 * k);
    // The reference must not touch any bound, or this would not be the unconstrained case.
    ASSERT_LT(u.cwiseAbs().maxCoeff(), config.a_max - 0.1);
    EXPECT_NEAR((r.inputs[k] - u).norm(), 0.0, 1e-4) << "k = " << k;
    x = model.Step(x, u);
    ASSERT_LT(x.tail<2>().cwiseAbs().maxCoeff(), config.v_max - 0.1);
    EXPECT_NEAR((r.states[k + 1] - x).norm(), 0.0, 1e-4) << "k = " << k + 1;
  }
  const Eigen::Vector2d v_cmd_expected = x0.tail<2>() + u_ref.head<2>() * in.dt_control;
  EXPECT_NEAR((r.v_cmd - v_cmd_expected).norm(), 0.0, 1e-4);
}

TEST(MpcSolverTest, ReturnedTrajectorySatisfiesDynamics) {
  const MpcConfig config = TestConfig();
  MpcSolver solver(config, kRInfl);
  const auto p_des = StraightPath({0, 0}, {2.0, 1.0}, config);
  MpcInputs in;
  in.x0 = State(0, 0, 0.5, -0.5);
  in.p_des = p_des;
  const MpcResult& r = solver.Solve(in);
  ASSERT_TRUE(HasSolution(r.status));
  const DoubleIntegrator model(config.dt);
  for (int k = 0; k < config.horizon_steps; ++k) {
    EXPECT_NEAR((model.Step(r.states[k], r.inputs[k]) - r.states[k + 1]).norm(), 0.0, 1e-7);
  }
}

TEST(MpcSolverTest, DesiredSpeedBeyondLimitIsClipped) {
  const MpcConfig config = TestConfig();
  MpcSolver solver(config, kRInfl);
  const auto p_des = StraightPath({0, 0}, {3.0, -2.5}, config);  // 3 m/s, far beyond v_max
  MpcInputs in;
  in.p_des = p_des;
  const MpcResult& r = solver.Solve(in);
  ASSERT_EQ(r.status, MpcStatus::kSolved);
  double max_speed = 0.0, max_accel = 0.0;
  for (int k = 1; k <= config.horizon_steps; ++k) {
    const double v = r.states[k].tail<2>().cwiseAbs().maxCoeff();
    EXPECT_LE(v, config.v_max + kConstraintTol) << "k = " << k;
    max_speed = std::max(max_speed, v);
  }
  for (const Input& u : r.inputs) {
    EXPECT_LE(u.cwiseAbs().maxCoeff(), config.a_max + kConstraintTol);
    max_accel = std::max(max_accel, u.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(max_speed, config.v_max - 1e-4);  // the speed limit was active
  EXPECT_GT(max_accel, config.a_max - 1e-4);  // so was the acceleration limit (from rest)
  EXPECT_LE(r.v_cmd.cwiseAbs().maxCoeff(), config.v_max + kConstraintTol);
}

TEST(MpcSolverTest, BarrierKeepsTrajectoryOutsideObstacleOnDesiredPath) {
  const MpcConfig config = TestConfig();
  MpcSolver solver(config, kRInfl);
  const auto p_des = StraightPath({0, 0}, {0.8, 0.0}, config);  // straight through o
  const std::vector<Eigen::Vector2d> obstacles = {{1.5, 0.0}, {1.5, 0.05}, {1.5, -0.05}};
  MpcInputs in;
  in.x0 = State(0, 0, 0.5, 0);
  in.p_des = p_des;
  in.obstacles = obstacles;
  const MpcResult& r = solver.Solve(in);
  ASSERT_EQ(r.status, MpcStatus::kSolved);
  ASSERT_GE(r.barrier_points, 1);

  const double gamma = config.barrier_gamma;
  bool active = false;
  for (int j = 0; j < solver.qp().num_barrier_slots(); ++j) {
    if (!solver.qp().barrier_active(j)) continue;
    const Eigen::Vector2d o = solver.qp().barrier_point(j);
    const Eigen::Vector2d n = solver.qp().barrier_normal(j);
    EXPECT_NEAR(n.norm(), 1.0, 1e-12);
    auto h = [&](int k) {
      return n.dot(r.states[k].head<2>() - o) - kRInfl * config.inflation_margin;
    };
    for (int k = 0; k < config.horizon_steps; ++k) {
      EXPECT_GE(h(k + 1), (1.0 - gamma) * h(k) - kConstraintTol) << "j = " << j << " k = " << k;
      EXPECT_GE(h(k + 1), -kConstraintTol);  // h_0 > 0, so h stays ≥ 0
      if (h(k + 1) - (1.0 - gamma) * h(k) < 1e-5) active = true;
    }
  }
  EXPECT_TRUE(active) << "the desired path crosses the obstacle, so a barrier must bind";
  // And the robot never reaches the obstacle's inflated disc.
  for (const State& x : r.states) {
    EXPECT_GT((x.head<2>() - obstacles[0]).norm(),
              kRInfl * config.inflation_margin - kConstraintTol);
  }
}

TEST(MpcSolverTest, GapConeHoldsUntilThePredictedCrossing) {
  const MpcConfig config = TestConfig();
  MpcSolver solver(config, kRInfl);
  // Gap to the front-left; the desired path runs straight ahead, i.e. outside the cone.
  const GapCone gap{.p_left = {2.0, 1.5}, .p_right = {2.0, 0.5}};
  const auto p_des = StraightPath({0, 0}, {1.0, 0.0}, config);
  MpcInputs in;
  in.x0 = State(0, 0, 0.5, 0);
  in.p_des = p_des;
  in.gap = gap;
  const MpcResult& r = solver.Solve(in);
  ASSERT_EQ(r.status, MpcStatus::kSolved);
  // p_des_4 = (2, 0) is the first desired position on or past the gap line x = 2.
  ASSERT_EQ(r.cone_steps, 3);
  const double beta_r = std::atan2(0.5, 2.0), beta_l = std::atan2(1.5, 2.0);
  const Eigen::Vector2d n_r(-std::sin(beta_r), std::cos(beta_r));
  const Eigen::Vector2d n_l(std::sin(beta_l), -std::cos(beta_l));
  bool active = false;
  for (int k = 1; k <= r.cone_steps; ++k) {
    const Eigen::Vector2d v = r.states[k].tail<2>();
    EXPECT_GE(n_r.dot(v), -kConstraintTol) << "k = " << k;
    EXPECT_GE(n_l.dot(v), -kConstraintTol) << "k = " << k;
    if (n_r.dot(v) < 1e-5) active = true;
  }
  EXPECT_TRUE(active) << "straight ahead is right of the cone, so the right ray must bind";
}

TEST(MpcSolverTest, GapConeIsDroppedOnceTheRobotIsPastTheGap) {
  const MpcConfig config = TestConfig();
  MpcSolver solver(config, kRInfl);
  const GapCone gap{.p_left = {-0.5, 1.0}, .p_right = {-0.5, -1.0}};  // behind the robot
  const auto p_des = StraightPath({0, 0}, {1.0, 0.0}, config);
  MpcInputs in;
  in.p_des = p_des;
  in.gap = gap;
  const MpcResult& r = solver.Solve(in);
  ASSERT_EQ(r.status, MpcStatus::kSolved);
  EXPECT_EQ(r.cone_steps, 0);
}

TEST(MpcSolverTest, OdomFrameGivesTheTranslatedRobotFrameSolution) {
  const MpcConfig config = TestConfig();
  const Eigen::Vector2d offset(5.0, -3.0);
  const auto p_des_r = StraightPath({0, 0}, {0.8, 0.3}, config);
  const std::vector<Eigen::Vector2d> obstacles_r = {{1.2, 0.6}, {-0.8, 0.4}, {0.5, -0.9}};
  const GapCone gap_r{.p_left = {2.5, 2.0}, .p_right = {2.5, -0.5}};
  std::vector<Eigen::Vector2d> p_des_o, obstacles_o;
  for (const auto& p : p_des_r) p_des_o.push_back(p + offset);
  for (const auto& p : obstacles_r) obstacles_o.push_back(p + offset);

  MpcSolver solver(config, kRInfl);
  MpcInputs in;
  in.x0 = State(0, 0, 0.4, 0.1);
  in.p_des = p_des_r;
  in.obstacles = obstacles_r;
  in.gap = gap_r;
  const MpcResult robot = solver.Solve(in);
  solver.Reset();
  in.x0.head<2>() += offset;
  in.p_des = p_des_o;
  in.obstacles = obstacles_o;
  in.gap = GapCone{gap_r.p_left + offset, gap_r.p_right + offset};
  const MpcResult& odom = solver.Solve(in);
  ASSERT_EQ(robot.status, MpcStatus::kSolved);
  ASSERT_EQ(odom.status, MpcStatus::kSolved);
  EXPECT_EQ(robot.cone_steps, odom.cone_steps);
  EXPECT_EQ(robot.barrier_points, odom.barrier_points);
  for (int k = 0; k <= config.horizon_steps; ++k) {
    EXPECT_NEAR((odom.states[k].head<2>() - offset - robot.states[k].head<2>()).norm(), 0, 1e-5);
  }
  EXPECT_NEAR((odom.v_cmd - robot.v_cmd).norm(), 0.0, 1e-5);
}

// A receding-horizon step: the robot executes v_cmd for dt_control.
State Advance(const State& x0, const MpcResult& r, double dt_control) {
  const DoubleIntegrator step(dt_control);
  return step.Step(x0, r.inputs[0]);
}

TEST(MpcSolverTest, WarmStartGivesTheSameAnswerInFewerIterations) {
  MpcConfig config = IpoptOnlyConfig();
  config.tol = 1e-6;
  const std::vector<Eigen::Vector2d> obstacles = {
      {2.0, 0.6}, {2.0, -0.7}, {0.5, 1.0}, {0.6, -1.1}, {-1.0, 0.0}};
  const GapCone gap{.p_left = {2.0, 0.6}, .p_right = {2.0, -0.7}};
  MpcSolver warm(config, kRInfl);
  MpcSolver cold(config, kRInfl);
  MpcInputs in;
  in.x0 = State(0, 0, 0.6, 0.1);
  in.obstacles = obstacles;
  in.gap = gap;
  in.dt_control = 0.1;
  int warm_iterations = 0, cold_iterations = 0;
  for (int step = 0; step < 10; ++step) {
    const Eigen::Vector2d p0 = in.x0.head<2>();
    const auto p_des = StraightPath(p0, {0.9, 0.0}, config);
    in.p_des = p_des;
    const MpcResult& w = warm.Solve(in);
    cold.Reset();
    const MpcResult& c = cold.Solve(in);
    ASSERT_EQ(w.status, MpcStatus::kSolved) << "step " << step;
    ASSERT_EQ(c.status, MpcStatus::kSolved) << "step " << step;
    EXPECT_EQ(w.warm_started, step > 0);
    EXPECT_FALSE(c.warm_started);
    for (int k = 0; k < config.horizon_steps; ++k) {
      EXPECT_NEAR((w.inputs[k] - c.inputs[k]).norm(), 0.0, 1e-3) << "step " << step;
    }
    EXPECT_NEAR((w.v_cmd - c.v_cmd).norm(), 0.0, 1e-4);
    if (step > 0) {
      warm_iterations += w.iterations;
      cold_iterations += c.iterations;
    }
    in.v_prev_cmd = w.v_cmd;
    in.x0 = Advance(in.x0, w, in.dt_control);
  }
  EXPECT_LT(warm_iterations, cold_iterations);
}

// The backend re-solves with ReOptimizeTNLP: a problem solved after another one, with
// different barrier and cone normals in the Jacobian, must come out exactly as from a solver
// that never saw the first one (a stale Jacobian would give a different trajectory).
TEST(MpcSolverTest, ReSolveMatchesAFreshSolverBitForBit) {
  const MpcConfig config = IpoptOnlyConfig();
  const std::vector<Eigen::Vector2d> obstacles_first = {{1.5, 0.5}, {1.4, -0.8}, {-0.6, 0.9}};
  const std::vector<Eigen::Vector2d> obstacles_second = {
      {1.0, 0.9}, {2.0, -0.4}, {0.3, -0.9}, {-1.0, -0.2}};
  MpcInputs first;
  first.x0 = State(0, 0, 0.4, -0.2);
  first.obstacles = obstacles_first;
  first.gap = GapCone{.p_left = {1.5, 0.5}, .p_right = {1.4, -0.8}};
  const auto p_first = StraightPath({0, 0}, {0.8, 0.1}, config);
  first.p_des = p_first;
  MpcInputs second;
  second.x0 = State(0.1, 0.2, 0.6, 0.2);
  second.obstacles = obstacles_second;
  second.gap = GapCone{.p_left = {1.8, 0.8}, .p_right = {2.0, -0.4}};
  const auto p_second = StraightPath({0.1, 0.2}, {0.9, -0.2}, config);
  second.p_des = p_second;

  MpcSolver reused(config, kRInfl);
  ASSERT_EQ(reused.Solve(first).status, MpcStatus::kSolved);
  reused.Reset();
  const MpcResult& r = reused.Solve(second);
  MpcSolver fresh(config, kRInfl);
  const MpcResult& f = fresh.Solve(second);
  ASSERT_EQ(r.status, MpcStatus::kSolved);
  ASSERT_EQ(f.status, MpcStatus::kSolved);
  EXPECT_GT(r.cone_steps, 0);
  EXPECT_EQ(r.iterations, f.iterations);
  for (int k = 0; k < config.horizon_steps; ++k) {
    EXPECT_EQ(r.inputs[k], f.inputs[k]) << "k = " << k;
  }
  EXPECT_EQ(r.v_cmd, f.v_cmd);
}

// max_cpu_time is a budget per solve, even though Ipopt 3.11 keeps one clock across
// ReOptimizeTNLP calls: solves that together take far longer than it all succeed.
TEST(MpcSolverTest, CpuTimeBudgetAppliesToEachSolve) {
  MpcConfig config = IpoptOnlyConfig();
  config.max_cpu_time = 0.2;
  MpcSolver solver(config, kRInfl);
  const std::vector<Eigen::Vector2d> obstacles = {{2.0, 0.6}, {2.0, -0.7}};
  MpcInputs in;
  in.x0 = State(0, 0, 0.5, 0);
  in.obstacles = obstacles;
  const auto p_des = StraightPath({0, 0}, {0.8, 0.0}, config);
  in.p_des = p_des;
  const std::clock_t begin = std::clock();
  int solves = 0;
  while (std::clock() - begin < 3 * config.max_cpu_time * CLOCKS_PER_SEC && solves < 10000) {
    solver.Reset();  // cold: the costlier solve
    ASSERT_EQ(solver.Solve(in).status, MpcStatus::kSolved) << "solve " << solves;
    ++solves;
  }
  EXPECT_GT(solves, 1);
}

TEST(MpcSolverTest, SqueezedBetweenTwoObstaclesYieldsBrakingFallback) {
  const MpcConfig config = TestConfig();
  MpcSolver solver(config, kRInfl);
  // Both obstacles are inside r_infl on opposite sides: h1 + h2 = −0.34 for every position,
  // but h_{k+1} ≥ (1 − γ) h_k summed over both needs −0.34 ≥ −0.238. Truly infeasible.
  const std::vector<Eigen::Vector2d> obstacles = {{0.1, 0.0}, {-0.1, 0.0}};
  const auto p_des = StraightPath({0, 0}, {0.5, 0.0}, config);
  MpcInputs in;
  in.x0 = State(0, 0, 0.5, 0);
  in.p_des = p_des;
  in.obstacles = obstacles;
  in.v_prev_cmd = {0.5, 0.0};
  in.dt_control = 0.1;
  const MpcResult* r = nullptr;
  EXPECT_NO_THROW(r = &solver.Solve(in));
  ASSERT_NE(r, nullptr);
  EXPECT_FALSE(HasSolution(r->status)) << ToString(r->status);
  // Braking along the previous command by a_max·Δt = 0.2 m/s.
  EXPECT_NEAR((r->v_cmd - Eigen::Vector2d(0.3, 0.0)).norm(), 0.0, 1e-12);
  for (const State& x : r->states) EXPECT_TRUE(x.allFinite());

  // The next feasible solve starts cold and succeeds.
  in.obstacles = {};
  const MpcResult& next = solver.Solve(in);
  EXPECT_EQ(next.status, MpcStatus::kSolved);
  EXPECT_FALSE(next.warm_started);
}

TEST(MpcSolverTest, FastApproachToAWallIsInfeasibleAndBrakes) {
  const MpcConfig config = TestConfig();
  MpcSolver solver(config, kRInfl);
  // 1 m/s toward a wall 0.45 m ahead: even full braking moves 0.25 m in the first step,
  // while h_1 ≥ (1 − γ) h_0 allows only 0.054 m, and the wall is too long to swerve past.
  std::vector<Eigen::Vector2d> obstacles;
  for (int i = -20; i <= 20; ++i) obstacles.emplace_back(0.45, 0.05 * i);
  const auto p_des = StraightPath({0, 0}, {1.0, 0.0}, config);
  MpcInputs in;
  in.x0 = State(0, 0, 1.0, 0);
  in.p_des = p_des;
  in.obstacles = obstacles;
  in.v_prev_cmd = {1.0, 0.0};
  const MpcResult& r = solver.Solve(in);
  EXPECT_FALSE(HasSolution(r.status)) << ToString(r.status);
  EXPECT_NEAR(r.v_cmd.x(), 1.0 - config.a_max * in.dt_control, 1e-12);
  EXPECT_EQ(r.v_cmd.y(), 0.0);
}

TEST(MpcSolverTest, SwervesPastALonePointThatAFixedTangentWouldMakeAWall) {
  // The same 1 m/s approach toward a single point: tangents may turn away from the radial
  // direction, so the robot swerves past it instead of having to stop within 0.18 m.
  const MpcConfig config = TestConfig();
  MpcSolver solver(config, kRInfl);
  const std::vector<Eigen::Vector2d> obstacles = {{0.45, 0.0}};
  const auto p_des = StraightPath({0, 0}, {1.0, 0.0}, config);
  MpcInputs in;
  in.x0 = State(0, 0, 1.0, 0);
  in.p_des = p_des;
  in.obstacles = obstacles;
  const MpcResult& r = solver.Solve(in);
  ASSERT_EQ(r.status, MpcStatus::kSolved);
  EXPECT_GT(r.states.back().x(), 2.0) << "past the point, not stopped in front of it";
  for (const State& x : r.states) {
    EXPECT_GT((x.head<2>() - obstacles[0]).norm(),
              kRInfl * config.inflation_margin - kConstraintTol);
  }
}

TEST(MpcSolverTest, RoundsDoorPostsIntoTheDoorway) {
  // A wall x = 0.5 with a 1.0 m door |y| < 0.5; the robot stands off the door's axis and the
  // desired path turns through the door. Each post corner is the nearest point of its
  // sector, and its radial tangent at p_0 would cut across the doorway.
  const MpcConfig config = TestConfig();
  std::vector<Eigen::Vector2d> obstacles;
  for (int i = 0; i <= 30; ++i) {
    obstacles.emplace_back(0.5, 0.5 + 0.05 * i);
    obstacles.emplace_back(0.5, -0.5 - 0.05 * i);
  }
  const Eigen::Vector2d p0(-0.3, -0.1);
  std::vector<Eigen::Vector2d> p_des;
  for (int k = 1; k <= config.horizon_steps; ++k) {
    const double t = k * config.dt;  // to the door axis in 1 s, then through at 0.6 m/s
    p_des.push_back(t <= 1.0 ? Eigen::Vector2d(p0 + (Eigen::Vector2d(0.2, 0.0) - p0) * t)
                             : Eigen::Vector2d(0.2 + 0.6 * (t - 1.0), 0.0));
  }
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(0.5, -0.5)}) {
    const Eigen::Vector2d radial = (p0 - corner).normalized();
    EXPECT_LT(radial.dot(p_des.back() - corner), kRInfl * config.inflation_margin)
        << "the radial tangent blocks";
  }
  MpcSolver solver(config, kRInfl);
  MpcInputs in;
  in.x0 = State(p0.x(), p0.y(), 0.0, 0.0);
  in.p_des = p_des;
  in.obstacles = obstacles;
  const MpcResult& r = solver.Solve(in);
  ASSERT_EQ(r.status, MpcStatus::kSolved) << ToString(r.status);
  EXPECT_GT(r.states.back().x(), 1.5) << "through the door";
  for (int k = 0; k <= config.horizon_steps; ++k) {
    for (const Eigen::Vector2d& o : obstacles) {
      EXPECT_GT((r.states[k].head<2>() - o).norm(),
                kRInfl * config.inflation_margin - kConstraintTol)
          << k;
    }
  }
}

TEST(MpcSolverTest, NonFiniteInputsYieldInvalidInputAndFiniteFallback) {
  const MpcConfig config = TestConfig();
  MpcSolver solver(config, kRInfl);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto p_des = StraightPath({0, 0}, {0.5, 0.0}, config);
  MpcInputs good;
  good.p_des = p_des;
  good.v_prev_cmd = {0.0, 0.6};

  MpcInputs bad_state = good;
  bad_state.x0[2] = nan;
  std::vector<Eigen::Vector2d> bad_path = p_des;
  bad_path[3].y() = std::numeric_limits<double>::infinity();
  MpcInputs bad_p_des = good;
  bad_p_des.p_des = bad_path;
  MpcInputs bad_gap = good;
  bad_gap.gap = GapCone{.p_left = {nan, 1.0}, .p_right = {1.0, -1.0}};
  MpcInputs bad_dt = good;
  bad_dt.dt_control = 0.0;
  MpcInputs no_path = good;
  no_path.p_des = {};
  MpcInputs bad_prev = good;
  bad_prev.v_prev_cmd = {nan, 0.0};

  for (const MpcInputs* in : {&bad_state, &bad_p_des, &bad_gap, &bad_dt, &no_path, &bad_prev}) {
    const MpcResult& r = solver.Solve(*in);
    EXPECT_EQ(r.status, MpcStatus::kInvalidInput);
    EXPECT_TRUE(r.v_cmd.allFinite());
    EXPECT_EQ(r.iterations, 0);
    for (const State& x : r.states) EXPECT_TRUE(x.allFinite());
    for (const Input& u : r.inputs) EXPECT_TRUE(u.allFinite());
  }
  EXPECT_EQ(solver.Solve(bad_prev).v_cmd, Eigen::Vector2d::Zero());
  EXPECT_NEAR(solver.Solve(bad_state).v_cmd.y(), 0.6 - config.a_max * good.dt_control, 1e-12);

  // Non-finite scan points are "no return", not an error.
  const std::vector<Eigen::Vector2d> scan = {{nan, 0.0},
                                             {1.0, std::numeric_limits<double>::infinity()}};
  good.obstacles = scan;
  const MpcResult& r = solver.Solve(good);
  EXPECT_EQ(r.status, MpcStatus::kSolved);
  EXPECT_EQ(r.barrier_points, 0);
}

TEST(MpcSolverTest, ShortDesiredPathHoldsItsLastPoint) {
  const MpcConfig config = TestConfig();
  MpcSolver solver(config, kRInfl);
  const std::vector<Eigen::Vector2d> one = {{0.5, 0.2}};
  std::vector<Eigen::Vector2d> full(config.horizon_steps, one[0]);
  MpcInputs in;
  in.p_des = one;
  const MpcResult a = solver.Solve(in);
  solver.Reset();
  in.p_des = full;
  const MpcResult& b = solver.Solve(in);
  ASSERT_EQ(a.status, MpcStatus::kSolved);
  ASSERT_EQ(b.status, MpcStatus::kSolved);
  EXPECT_NEAR((a.v_cmd - b.v_cmd).norm(), 0.0, 1e-9);
}

TEST(MpcSolverTest, RejectsAnInvalidConfig) {
  MpcConfig config;
  config.horizon_steps = 0;
  EXPECT_THROW((MpcSolver{config, kRInfl}), std::invalid_argument);
  EXPECT_THROW((MpcSolver{MpcConfig{}, -1.0}), std::invalid_argument);
  EXPECT_THROW((MpcSolver{MpcConfig{}, std::nan("")}), std::invalid_argument);
}

}  // namespace
}  // namespace dgap::mpc
