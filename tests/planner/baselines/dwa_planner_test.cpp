// SPDX-License-Identifier: MIT
#include "dgap/baselines/dwa_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "support/config_checks.hpp"
#include "support/violation_messages.hpp"

namespace dgap::baselines {
namespace {

/// Points every 5 cm along a→b (a scan's view of a wall).
std::vector<Eigen::Vector2d> Wall(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  std::vector<Eigen::Vector2d> points;
  const int n = static_cast<int>(std::ceil((b - a).norm() / 0.05));
  for (int i = 0; i <= n; ++i) points.push_back(a + (b - a) * (static_cast<double>(i) / n));
  return points;
}

/// Points on a circle of radius r around the robot.
std::vector<Eigen::Vector2d> Ring(double r) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 360; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 360.0;
    points.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return points;
}

struct Fixture {
  std::vector<Eigen::Vector2d> obstacles;
  std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {2.5, 0.0}};
  DwaInputs Inputs(const Eigen::Vector2d& v = Eigen::Vector2d::Zero()) const {
    DwaInputs in;
    in.v_F = v;
    in.obstacles_F = obstacles;
    in.path_F = path;
    in.goal_F = {5.0, 0.0};
    return in;
  }
};

double MinDistance(const std::vector<Eigen::Vector2d>& poses,
                   const std::vector<Eigen::Vector2d>& points) {
  double best = 1e9;
  for (const auto& p : poses) {
    for (const auto& q : points) best = std::min(best, (p - q).norm());
  }
  return best;
}

TEST(DwaPlannerTest, HeadsForTheGoalInFreeSpace) {
  DwaPlanner planner{DwaConfig{}};
  const Fixture f;
  const DwaResult& r = planner.Plan(f.Inputs());
  ASSERT_EQ(r.status, DwaStatus::kOk);
  EXPECT_GT(r.v_cmd.x(), 0.9);  // full speed towards +x: the window is ±1 m/s wide
  EXPECT_NEAR(r.v_cmd.y(), 0.0, 1e-9);
  EXPECT_EQ(r.rejected.collision, 0);
  ASSERT_GE(r.trajectory_F.size(), 2u);
  EXPECT_NEAR(r.trajectory_F.front().norm(), 0.0, 1e-12);
  EXPECT_TRUE(r.trajectory_F.back().isApprox(r.v_cmd * DwaConfig{}.sim_time));
}

TEST(DwaPlannerTest, NeverPicksARolloutThroughAWallAhead) {
  DwaConfig config;
  DwaPlanner planner{config};
  Fixture f;
  f.obstacles = Wall({0.8, -1.5}, {0.8, 1.5});  // the grid (±2.5 m) leads around it
  const DwaResult& r = planner.Plan(f.Inputs({0.5, 0.0}));
  ASSERT_EQ(r.status, DwaStatus::kOk);
  EXPECT_GT(r.rejected.collision, 0);  // the straight-ahead samples were there and rejected
  EXPECT_GT(MinDistance(r.trajectory_F, f.obstacles), config.robot_radius);
  EXPECT_LT(r.v_cmd.x() * config.sim_time, 0.8 - config.robot_radius);
}

TEST(DwaPlannerTest, StaysInsideTheDynamicWindow) {
  DwaConfig config;
  config.acc_lim_x = 0.5;
  config.acc_lim_y = 0.25;
  config.controller_frequency = 5.0;  // window ±0.1 m/s in x, ±0.05 m/s in y
  DwaPlanner planner{config};
  Fixture f;
  f.path = {{0.0, 0.0}, {2.0, 2.0}};  // asks for more y speed than the window allows
  Eigen::Vector2d v(0.3, 0.0);
  for (int k = 0; k < 10; ++k) {
    const DwaResult& r = planner.Plan(f.Inputs(v));
    ASSERT_EQ(r.status, DwaStatus::kOk);
    EXPECT_LE(std::abs(r.v_cmd.x() - v.x()), 0.1 + 1e-12);
    EXPECT_LE(std::abs(r.v_cmd.y() - v.y()), 0.05 + 1e-12);
    EXPECT_LE(r.v_cmd.cwiseAbs().maxCoeff(), 1.0);
    v = r.v_cmd;  // the robot tracks the command
  }
  EXPECT_GT(v.y(), 0.2);  // it did turn towards the path
}

TEST(DwaPlannerTest, ReportsNoValidTrajectoryWhenSurrounded) {
  DwaPlanner planner{DwaConfig{}};
  Fixture f;
  f.obstacles = Ring(0.3);
  DwaResult r;
  ASSERT_NO_THROW(r = planner.Plan(f.Inputs()));
  EXPECT_EQ(r.status, DwaStatus::kNoValidTrajectory);
  EXPECT_EQ(r.v_cmd, Eigen::Vector2d::Zero());
  EXPECT_TRUE(r.trajectory_F.empty());
  EXPECT_EQ(r.rejected.collision + r.rejected.speed + r.rejected.unreachable, r.samples);
  EXPECT_GT(r.rejected.unreachable, 0);  // the goal wavefront cannot leave the ring
}

TEST(DwaPlannerTest, StopsAtTheGoal) {
  DwaPlanner planner{DwaConfig{}};
  Fixture f;
  DwaInputs in = f.Inputs({0.4, 0.0});
  in.goal_F = {0.05, 0.0};
  EXPECT_EQ(planner.Plan(in).status, DwaStatus::kGoalReached);
  EXPECT_EQ(planner.Plan(in).v_cmd, Eigen::Vector2d::Zero());
}

TEST(DwaPlannerTest, OscillationLatchForbidsReversingUntilTheRobotMoved) {
  DwaPlanner planner{DwaConfig{}};
  Fixture ahead;
  Fixture behind;
  behind.path = {{0.0, 0.0}, {-2.5, 0.0}};
  DwaInputs back = behind.Inputs();
  back.goal_F = {-5.0, 0.0};
  EXPECT_GT(planner.Plan(ahead.Inputs()).v_cmd.x(), 0.0);
  EXPECT_LT(planner.Plan(back).v_cmd.x(), 0.0);  // first reversal: allowed, latches "−x only"
  const DwaResult& held = planner.Plan(ahead.Inputs());
  EXPECT_LE(held.v_cmd.x(), 0.0);
  EXPECT_GT(held.rejected.oscillation, 0);
  DwaInputs moved = ahead.Inputs();
  moved.p_odom = {-0.1, 0.0};  // farther than oscillation_reset_dist from the latch
  planner.Plan(moved);         // clears the latch after choosing
  EXPECT_GT(planner.Plan(moved).v_cmd.x(), 0.0);
}

// A wall ahead with an opening on the left: Euclidean goal distance would press the robot
// against the wall, the wavefront leads it to the opening.
TEST(DwaPlannerTest, GoalWavefrontLeadsAroundAWall) {
  DwaPlanner planner{DwaConfig{}};
  Fixture f;
  f.obstacles = Wall({0.8, -2.5}, {0.8, 0.6});
  f.path.clear();
  DwaInputs in = f.Inputs({0.5, 0.0});
  in.goal_F = {2.0, -1.0};
  const DwaResult& r = planner.Plan(in);
  ASSERT_EQ(r.status, DwaStatus::kOk);
  EXPECT_GT(r.v_cmd.y(), 0.5);  // up towards the opening, away from the goal's side
  EXPECT_GT(r.rejected.unreachable, 0);
}

TEST(DwaPlannerTest, ValidateNamesEveryViolation) {
  DwaConfig config;
  config.sim_time = -1.0;
  config.vx_samples = 0;
  config.inflation_radius = 0.1;
  const std::vector<std::string> errors = dgap::test::Messages(Validate(config));
  ASSERT_EQ(errors.size(), 3u);
  std::string all;
  for (const std::string& e : errors) all += e + "\n";
  for (const char* key : {"sim_time", "vx_samples", "inflation_radius"}) {
    EXPECT_NE(all.find(key), std::string::npos) << all;
  }
  EXPECT_THROW(DwaPlanner{config}, std::invalid_argument);
  EXPECT_TRUE(Validate(DwaConfig{}).empty());
}

/// A TurtleBot2-like differential-drive DWA.
DwaConfig DiffDrive() {
  DwaConfig c;
  c.max_vel_x = 0.4;
  c.min_vel_x = 0.0;
  c.max_vel_y = c.min_vel_y = 0.0;
  c.max_vel_trans = 0.4;
  c.acc_lim_x = 1.0;
  c.max_vel_theta = 0.8;
  c.acc_lim_theta = 2.0;
  c.robot_radius = 0.15;
  return c;
}

TEST(DwaPlannerTest, ADiffDriveRobotTurnsAlongAnArcTowardAGoalToItsLeft) {
  DwaPlanner planner{DiffDrive()};
  Fixture f;
  f.path = {{0.0, 0.0}, {0.0, 2.5}};
  DwaInputs in = f.Inputs({0.3, 0.0});  // heading +x at 0.3 m/s
  in.goal_F = {0.0, 5.0};
  const DwaResult& r = planner.Plan(in);
  ASSERT_EQ(r.status, DwaStatus::kOk);
  EXPECT_GT(r.yaw_rate_cmd, 0.0);                // turns left
  EXPECT_LE(r.yaw_rate_cmd, 2.0 / 5.0 + 1e-12);  // inside the ω window from rest: ±acc/f
  EXPECT_NEAR(r.v_cmd.y(), 0.0, 1e-12);          // v along the heading
  EXPECT_GE(r.v_cmd.x(), 0.0);
  EXPECT_LE(r.v_cmd.x(), 0.4 + 1e-12);
  // The rollout is the arc: it bends toward +y, never sideways at the start.
  ASSERT_GE(r.trajectory_F.size(), 3u);
  EXPECT_GT(r.trajectory_F.back().y(), 0.0);
  const Eigen::Vector2d first = r.trajectory_F[1];
  EXPECT_LT(std::abs(first.y()), first.x());
}

TEST(DwaPlannerTest, ADiffDriveRobotTurnsInPlaceTowardAGoalBehindIt) {
  DwaConfig c = DiffDrive();
  c.acc_lim_theta = 5.0;  // the window from rest reaches min_vel_theta
  DwaPlanner planner{c};
  Fixture f;
  f.path = {{0.0, 0.0}, {-2.5, 0.0}};
  DwaInputs in = f.Inputs();
  in.goal_F = {-5.0, 0.1};
  const DwaResult& r = planner.Plan(in);
  ASSERT_EQ(r.status, DwaStatus::kOk);
  EXPECT_NE(r.yaw_rate_cmd, 0.0);
  EXPECT_GE(std::abs(r.yaw_rate_cmd), c.min_vel_theta);
}

TEST(DwaConfigTest, EveryVisitedKeyIsValidatedAndEachBadKeyIsOneViolation) {
  dgap::test::ExpectEveryFieldValidated(DwaConfig{},
                                        [](const DwaConfig& c) { return Validate(c); });
}

}  // namespace
}  // namespace dgap::baselines
