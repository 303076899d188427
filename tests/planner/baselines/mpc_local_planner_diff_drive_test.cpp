// SPDX-License-Identifier: MIT
// The MPC local planner's unicycle model (robot_model diff_drive): it reaches goals with the
// robot's (v, ω) limits and acceleration limits holding at every stage.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "dgap/angles.hpp"
#include "dgap/baselines/mpc_local_planner.hpp"
#include "support/baseline_scenes.hpp"
#include "support/config_checks.hpp"

namespace dgap::baselines {
namespace {

constexpr double kControlPeriod = 0.1;  // [s], commands at 10 Hz, solves at 5 Hz

/// The TurtleBot2 preset's limits (forward only), as DefaultMpcLocalConfig sets them.
MpcLocalConfig TurtleBotConfig() {
  MpcLocalConfig c;
  c.robot_model = "diff_drive";
  c.robot_radius = 0.15;
  c.max_vel_x = 0.4;
  c.reference_speed = 0.4;
  c.max_vel_x_backwards = 0.0;
  c.acc_lim_x = 1.0;
  c.max_vel_theta = 0.8;
  c.acc_lim_theta = 2.0;
  return c;
}

struct UnicycleLoop {
  bool reached{false};
  int failures{0};
  double min_v{0.0};      ///< smallest planned v [m/s]
  double max_v{0.0};      ///< largest planned v [m/s]
  double max_abs_w{0.0};  ///< largest planned |ω| [rad/s]
  double max_dv{
      0.0};  ///< largest |v_k − v_{k−1}| between stages, the first from the measured [m/s]
  double max_dw{0.0};         ///< the same of ω [rad/s]
  double min_clearance{1e9};  ///< of the axle to the points [m]
};

/// A unicycle that follows each command exactly (the exact arc over the period).
UnicycleLoop RunUnicycle(MpcLocalPlanner& planner, const std::vector<Eigen::Vector2d>& path,
                         const std::vector<Eigen::Vector2d>& points, Eigen::Vector2d p, double yaw,
                         double t_max) {
  UnicycleLoop out;
  double v = 0.0, w = 0.0;
  const MpcLocalResult* result = nullptr;
  double t_plan = 0.0;
  int step = 0;
  for (double t = 0.0; t < t_max; t = ++step * kControlPeriod) {
    if (step % 2 == 0) {
      const Eigen::Vector2d v_W = v * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
      result = &planner.Solve(MpcLocalInputs{.p = p,
                                             .v = v_W,
                                             .path = path,
                                             .obstacles = points,
                                             .time = t,
                                             .yaw = yaw,
                                             .yaw_rate = w});
      t_plan = t;
      if (!HasSolution(result->status)) ++out.failures;
      double v_previous = v, w_previous = w;
      for (const UnicycleCommand& c : result->commands) {
        out.min_v = std::min(out.min_v, c.v);
        out.max_v = std::max(out.max_v, c.v);
        out.max_abs_w = std::max(out.max_abs_w, std::fabs(c.w));
        out.max_dv = std::max(out.max_dv, std::fabs(c.v - v_previous));
        out.max_dw = std::max(out.max_dw, std::fabs(c.w - w_previous));
        v_previous = c.v;
        w_previous = c.w;
      }
    }
    const UnicycleCommand c = result->UnicycleAt(t - t_plan, planner.config().dt_ref);
    v = c.v;
    w = c.w;
    if (std::fabs(w) > 1e-9) {
      p += v / w *
           Eigen::Vector2d(std::sin(yaw + w * kControlPeriod) - std::sin(yaw),
                           std::cos(yaw) - std::cos(yaw + w * kControlPeriod));
    } else {
      p += v * kControlPeriod * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
    }
    yaw = WrapAngle(yaw + w * kControlPeriod);
    if (!points.empty()) {
      out.min_clearance = std::min(out.min_clearance, test::NearestDistance(p, points));
    }
    if ((p - path.back()).norm() < 0.2) {
      out.reached = true;
      break;
    }
  }
  return out;
}

void ExpectWithinLimits(const UnicycleLoop& out, const MpcLocalConfig& c) {
  constexpr double kTol = 1e-6;  // Ipopt's bounds hold to its tolerance
  EXPECT_GE(out.min_v, -c.max_vel_x_backwards - kTol);
  EXPECT_LE(out.max_v, c.max_vel_x + kTol);
  EXPECT_LE(out.max_abs_w, c.max_vel_theta + kTol);
  EXPECT_LE(out.max_dv, c.acc_lim_x * c.dt_ref + 1e-3);
  EXPECT_LE(out.max_dw, c.acc_lim_theta * c.dt_ref + 1e-3);
}

TEST(MpcLocalPlannerDiffDriveTest, ReachesAGoalAheadAndToTheSideWithinItsLimits) {
  const MpcLocalConfig config = TurtleBotConfig();
  MpcLocalPlanner planner(config);
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {4.0, 2.5}};
  const UnicycleLoop out = RunUnicycle(planner, path, {}, {0.0, 0.0}, 0.0, 60.0);
  EXPECT_TRUE(out.reached);
  EXPECT_EQ(out.failures, 0);
  ExpectWithinLimits(out, config);
  EXPECT_GT(out.max_abs_w, 0.1);  // it had to turn toward the goal
}

TEST(MpcLocalPlannerDiffDriveTest, AForwardOnlyRobotFacingAwayTurnsAround) {
  const MpcLocalConfig config = TurtleBotConfig();
  MpcLocalPlanner planner(config);
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {5.0, 0.0}};
  const UnicycleLoop out = RunUnicycle(planner, path, {}, {0.0, 0.0}, kPi - 0.2, 80.0);
  EXPECT_TRUE(out.reached);
  EXPECT_EQ(out.failures, 0);
  ExpectWithinLimits(out, config);
}

TEST(MpcLocalPlannerDiffDriveTest, PassesABlockInACorridorWithinItsLimits) {
  const MpcLocalConfig config = TurtleBotConfig();
  MpcLocalPlanner planner(config);
  const test::CorridorScene scene;
  const UnicycleLoop out = RunUnicycle(planner, scene.path, scene.points, scene.start, 0.0, 150.0);
  EXPECT_TRUE(out.reached);
  ExpectWithinLimits(out, config);
  EXPECT_GT(out.min_clearance, config.robot_radius);
}

TEST(MpcLocalPlannerDiffDriveTest, ThePredictionIsTheCommandsRolledOut) {
  MpcLocalPlanner planner(TurtleBotConfig());
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {3.0, 1.0}};
  const MpcLocalResult& r = planner.Solve(MpcLocalInputs{.p = {0.0, 0.0}, .path = path});
  ASSERT_TRUE(HasSolution(r.status)) << ToString(r.status);
  ASSERT_EQ(r.commands.size() + 1, r.positions.size());
  const double dt = planner.config().dt_ref;
  for (std::size_t k = 0; k < r.commands.size(); ++k) {
    const Eigen::Vector2d h(std::cos(r.yaws[k]), std::sin(r.yaws[k]));
    EXPECT_LT((r.positions[k + 1] - r.positions[k] - dt * r.commands[k].v * h).norm(), 1e-12);
    EXPECT_NEAR(r.yaws[k + 1] - r.yaws[k], dt * r.commands[k].w, 1e-12);
  }
  EXPECT_GT(r.positions.back().x(), 0.5);  // it drives toward the goal
}

TEST(MpcLocalPlannerDiffDriveTest, NonFiniteHeadingIsRejectedAndBrakes) {
  MpcLocalPlanner planner(TurtleBotConfig());
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {3.0, 0.0}};
  const MpcLocalResult& r = planner.Solve(
      MpcLocalInputs{.p = {0.0, 0.0}, .v = {0.3, 0.0}, .path = path, .yaw = std::nan("")});
  EXPECT_EQ(r.status, SolveStatus::kInvalidInput);
  EXPECT_LT(r.UnicycleAt(0.0, planner.config().dt_ref).v, 0.3);
  EXPECT_EQ(r.UnicycleAt(0.0, planner.config().dt_ref).w, 0.0);
}

TEST(MpcLocalPlannerDiffDriveTest, ValidateNamesTheDiffDriveKeys) {
  MpcLocalConfig c = TurtleBotConfig();
  EXPECT_TRUE(Validate(c).empty());
  c.robot_model = "bicycle";
  c.weight_yaw_rate = 0.0;
  const Violations v = Validate(c);
  EXPECT_TRUE(dgap::test::HasKey(v, "robot_model"));
  EXPECT_TRUE(dgap::test::HasKey(v, "weight_yaw_rate"));
  dgap::test::ExpectEveryFieldValidated(TurtleBotConfig(),
                                        [](const MpcLocalConfig& k) { return Validate(k); });
}

}  // namespace
}  // namespace dgap::baselines
