// SPDX-License-Identifier: MIT
#include "dgap/baselines/mpc_local_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/baseline_scenes.hpp"
#include "support/violation_messages.hpp"
#include "support/config_checks.hpp"

namespace dgap::baselines {
namespace {

constexpr double kPlanPeriod = 0.2;     // [s], the episode runner's 5 Hz
constexpr double kControlPeriod = 0.1;  // [s], 10 Hz

struct LoopOutcome {
  bool reached{false};
  double min_clearance{std::numeric_limits<double>::infinity()};  ///< to the scene's points
  int solves{0};
  int failures{0};
  double max_speed_axis{0.0};
};

// Closed loop with a robot that follows each command exactly: plan at 5 Hz, command at 10 Hz.
LoopOutcome RunLoop(MpcLocalPlanner& planner, const std::vector<Eigen::Vector2d>& path,
                    const std::vector<Eigen::Vector2d>& points, Eigen::Vector2d p, double t_max) {
  LoopOutcome out;
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  const MpcLocalResult* result = nullptr;
  double t_plan = 0.0;
  for (double t = 0.0; t < t_max; t += kControlPeriod) {
    if (std::fmod(t + 1e-9, kPlanPeriod) < 1e-6 || result == nullptr) {
      MpcLocalInputs in{.p = p, .v = v, .path = path, .obstacles = points, .time = t};
      result = &planner.Solve(in);
      t_plan = t;
      ++out.solves;
      if (!HasSolution(result->status)) {
        ++out.failures;
        ADD_FAILURE() << "t=" << t << " p=" << p.transpose() << " " << ToString(result->status);
      }
    }
    v = result->VelocityAt(t - t_plan, planner.config().dt_ref);
    EXPECT_TRUE(v.allFinite());
    out.max_speed_axis = std::max(out.max_speed_axis, v.cwiseAbs().maxCoeff());
    p += kControlPeriod * v;
    if (!points.empty())
      out.min_clearance = std::min(out.min_clearance, test::NearestDistance(p, points));
    if ((p - path.back()).norm() < 0.2) {
      out.reached = true;
      break;
    }
  }
  return out;
}

TEST(MpcLocalPlannerTest, ReachesTheGoalInAnEmptyWorld) {
  MpcLocalPlanner planner(MpcLocalConfig{});
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {6.0, 3.0}, {10.0, 3.0}};
  const LoopOutcome out = RunLoop(planner, path, {}, {0.0, 0.0}, 40.0);
  EXPECT_TRUE(out.reached);
  EXPECT_EQ(out.failures, 0);
  EXPECT_LE(out.max_speed_axis, planner.config().max_vel_x + 1e-9);
}

TEST(MpcLocalPlannerTest, PassesABlockInACorridorKeepingTheMinimumDistance) {
  const MpcLocalConfig config;
  MpcLocalPlanner planner(config);
  const test::CorridorScene scene;
  const LoopOutcome out = RunLoop(planner, scene.path, scene.points, scene.start, 60.0);
  EXPECT_TRUE(out.reached);
  EXPECT_EQ(out.failures, 0);
  // Half-planes hold at the predicted stages; between them the robot may cut a few cm.
  EXPECT_GT(out.min_clearance, config.robot_radius + config.min_obstacle_dist - 0.05);
}

TEST(MpcLocalPlannerTest, WarmStartsFromThePreviousSolution) {
  MpcLocalPlanner planner(MpcLocalConfig{});
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {10.0, 0.0}};
  MpcLocalInputs in{.p = {0.0, 0.0}, .v = {0.0, 0.0}, .path = path, .obstacles = {}, .time = 0.0};
  const int cold = planner.Solve(in).iterations;
  in.time = 0.2;
  const MpcLocalResult& warm = planner.Solve(in);
  EXPECT_TRUE(warm.warm_started);
  EXPECT_EQ(warm.status, SolveStatus::kSolved);
  EXPECT_LE(warm.iterations, cold);
}

TEST(MpcLocalPlannerTest, IterationBudgetExhaustedIsAStatusAndBrakes) {
  MpcLocalConfig config;
  config.max_iter = 0;
  config.active_set_changes = 0;  // Ipopt only
  MpcLocalPlanner planner(config);
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {10.0, 0.0}};
  MpcLocalInputs in{.p = {0.0, 0.0}, .v = {0.8, 0.0}, .path = path, .obstacles = {}, .time = 0.0};
  const MpcLocalResult& r = planner.Solve(in);
  EXPECT_EQ(r.status, SolveStatus::kMaxIter);
  ASSERT_FALSE(r.velocities.empty());
  EXPECT_LT(r.velocities.front().norm(), 0.8);  // braking, not accelerating
  EXPECT_GE(r.velocities.front().x(), 0.0);
  EXPECT_NEAR(r.velocities.back().norm(), 0.0, 1e-12);
}

TEST(MpcLocalPlannerTest, ImpossibleStartIsAStatusNotAnException) {
  MpcLocalConfig config;
  config.acc_lim_x = 2.0;         // at the default 5 m/s² one stage stops the robot from 1 m/s
  config.active_set_changes = 0;  // Ipopt's verdict
  MpcLocalPlanner planner(config);
  // Driving at full speed at a wall just outside the minimum distance: at acc_lim_x the
  // robot cannot stop before the first stage violates it.
  const double d_min = config.robot_radius + config.min_obstacle_dist;
  std::vector<Eigen::Vector2d> points;
  for (double y = -2.0; y <= 2.0; y += 0.05) points.emplace_back(d_min + 0.01, y);
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {-10.0, 0.0}};
  MpcLocalInputs in{
      .p = {0.0, 0.0}, .v = {1.0, 0.0}, .path = path, .obstacles = points, .time = 0.0};
  const MpcLocalResult& r = planner.Solve(in);
  EXPECT_EQ(r.status, SolveStatus::kInfeasible) << ToString(r.status);
  for (const Eigen::Vector2d& v : r.velocities) EXPECT_TRUE(v.allFinite());
  // The fallback brakes along the current velocity.
  EXPECT_LT(r.VelocityAt(0.0, config.dt_ref).x(), 1.0);
  EXPECT_GE(r.VelocityAt(0.0, config.dt_ref).x(), 0.0);
}

// The corridor scene half way along, robot moving, block and walls in view.
MpcLocalInputs CorridorInputs(const test::CorridorScene& scene, double time) {
  return {.p = {8.0, 2.2},
          .v = {0.6, 0.2},
          .path = scene.path,
          .obstacles = scene.points,
          .time = time};
}

double MaxPositionGap(const MpcLocalResult& a, const MpcLocalResult& b) {
  double gap = 0.0;
  for (std::size_t k = 0; k < a.positions.size(); ++k) {
    gap = std::max(gap, (a.positions[k] - b.positions[k]).norm());
  }
  return gap;
}

TEST(MpcLocalPlannerTest, ActiveSetSolvesTheQpIpoptSolves) {
  const test::CorridorScene scene;
  MpcLocalConfig exact_config;
  MpcLocalConfig ipopt_config;
  ipopt_config.active_set_changes = 0;
  ipopt_config.tol = 1e-9;
  MpcLocalPlanner exact(exact_config);
  MpcLocalPlanner ipopt(ipopt_config);
  const MpcLocalResult& a = exact.Solve(CorridorInputs(scene, 0.0));
  const MpcLocalResult& b = ipopt.Solve(CorridorInputs(scene, 0.0));
  ASSERT_EQ(a.status, SolveStatus::kSolved);
  ASSERT_EQ(b.status, SolveStatus::kSolved);
  EXPECT_EQ(a.ipopt_solves, 0);
  EXPECT_GT(a.active_set_changes, 0);  // some half-planes and bounds are active
  EXPECT_EQ(b.ipopt_solves, 1);
  EXPECT_GT(a.obstacle_constraints, 0);
  EXPECT_LT(MaxPositionGap(a, b), 1e-5);
  EXPECT_NEAR(a.objective, b.objective, 1e-6 * std::max(1.0, std::abs(b.objective)));
}

// Warm start against cold start on the same QP: no obstacles, so that the linearisation
// points do not enter, and speed and acceleration bounds active (the robot accelerates from
// a standstill, the goal far away). The warm solve starts from the previous working set
// (active set) or the shifted previous primal-dual point (Ipopt); both end where a fresh
// planner's cold solve ends.
void ExpectWarmEqualsCold(const MpcLocalConfig& config, double tolerance) {
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {8.0, 6.0}, {20.0, 6.0}};
  MpcLocalInputs in{.p = {0.0, 0.0}, .v = {0.0, 0.0}, .path = path, .obstacles = {}, .time = 0.0};
  MpcLocalPlanner warm(config);
  ASSERT_EQ(warm.Solve(in).status, SolveStatus::kSolved);
  in.p = {0.05, 0.03};
  in.v = {0.4, 0.3};
  in.time = kPlanPeriod;
  const MpcLocalResult& w = warm.Solve(in);
  MpcLocalPlanner cold(config);
  const MpcLocalResult& c = cold.Solve(in);
  ASSERT_EQ(w.status, SolveStatus::kSolved);
  ASSERT_EQ(c.status, SolveStatus::kSolved);
  EXPECT_TRUE(w.warm_started);
  EXPECT_FALSE(c.warm_started);
  EXPECT_LT(MaxPositionGap(w, c), tolerance);
  EXPECT_NEAR(w.objective, c.objective, tolerance);
}

TEST(MpcLocalPlannerTest, WarmStartConvergesToTheColdStartSolution) {
  ExpectWarmEqualsCold(MpcLocalConfig{}, 1e-9);  // active set: exact
  MpcLocalConfig ipopt;
  ipopt.active_set_changes = 0;
  ipopt.tol = 1e-8;
  ExpectWarmEqualsCold(ipopt, 1e-4);
}

// A wall across the path closer than the robot can stop at acc_lim_x: the active-set solver
// proves the QP infeasible without Ipopt, and the command brakes.
TEST(MpcLocalPlannerTest, BlockedAheadIsProvedInfeasibleAndBrakes) {
  MpcLocalConfig config;
  config.acc_lim_x = 2.0;  // at the default 5 m/s² one stage stops the robot from 1 m/s
  MpcLocalPlanner planner(config);
  const double d_min = config.robot_radius + config.min_obstacle_dist;
  std::vector<Eigen::Vector2d> points;
  for (double y = -2.0; y <= 2.0; y += 0.05) points.emplace_back(d_min + 0.05, y);
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {10.0, 0.0}};
  MpcLocalInputs in{
      .p = {0.0, 0.0}, .v = {1.0, 0.0}, .path = path, .obstacles = points, .time = 0.0};
  const MpcLocalResult& r = planner.Solve(in);
  EXPECT_EQ(r.status, SolveStatus::kInfeasible) << ToString(r.status);
  EXPECT_EQ(r.ipopt_solves, 0);
  EXPECT_LT(r.VelocityAt(0.0, config.dt_ref).x(), 1.0);
  EXPECT_GE(r.VelocityAt(0.0, config.dt_ref).x(), 0.0);
  EXPECT_NEAR(r.velocities.back().norm(), 0.0, 1e-12);
}

TEST(MpcLocalPlannerTest, NonFiniteInputIsRejectedWithoutSolving) {
  MpcLocalPlanner planner(MpcLocalConfig{});
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {10.0, 0.0}};
  MpcLocalInputs in{
      .p = {std::nan(""), 0.0}, .v = {0.0, 0.0}, .path = path, .obstacles = {}, .time = 0.0};
  const MpcLocalResult& r = planner.Solve(in);
  EXPECT_EQ(r.status, SolveStatus::kInvalidInput);
  EXPECT_EQ(r.iterations, 0);
  for (const Eigen::Vector2d& p : r.positions) EXPECT_TRUE(p.allFinite());
}

TEST(MpcLocalPlannerTest, ValidateNamesEveryViolation) {
  MpcLocalConfig config;
  config.grid_size_ref = 0;
  config.dt_ref = -1.0;
  config.weight_velocity = 0.0;
  config.active_set_changes = -1;
  const std::vector<std::string> errors = dgap::test::Messages(Validate(config));
  EXPECT_EQ(errors.size(), 4u);
  EXPECT_NE(errors.front().find("grid_size_ref"), std::string::npos);
  EXPECT_THROW(MpcLocalPlanner{config}, std::invalid_argument);
  EXPECT_TRUE(Validate(MpcLocalConfig{}).empty());
}

TEST(MpcLocalConfigTest, EveryVisitedKeyIsValidatedAndEachBadKeyIsOneViolation) {
  dgap::test::ExpectEveryFieldValidated(MpcLocalConfig{}, [](const MpcLocalConfig& c) { return Validate(c); });
}

}  // namespace
}  // namespace dgap::baselines
