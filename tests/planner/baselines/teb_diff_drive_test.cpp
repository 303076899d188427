// SPDX-License-Identifier: MIT
// The diff_drive TEB (planner/src/baselines/teb_diff_drive.cpp and the band's headings in
// teb_planner.cpp): the band obeys teb_local_planner's differential-drive edges and its
// commands stay within the robot's limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "dgap/angles.hpp"
#include "dgap/baselines/teb_planner.hpp"
#include "support/baseline_scenes.hpp"
#include "support/config_checks.hpp"

namespace dgap::baselines {
namespace {

constexpr double kControlPeriod = 0.1;  // [s], commands at 10 Hz, plans at 5 Hz

/// The TurtleBot2 preset's limits (forward only), as DefaultTebConfig sets them.
TebConfig TurtleBotConfig() {
  TebConfig c;
  c.robot_model = "diff_drive";
  c.solver = "ceres";
  c.robot_radius = 0.15;
  c.max_vel_x = 0.4;
  c.max_vel_x_backwards = 0.0;
  c.acc_lim_x = 1.0;
  c.max_vel_theta = 0.8;
  c.acc_lim_theta = 2.0;
  c.weight_kinematics_forward_drive = 1000.0;
  return c;
}

/// |(cos θ_i + cos θ_j)·Δy − (sin θ_i + sin θ_j)·Δx| over |Δp|: the sine of the angle between
/// the chord and the mean heading, 0 when both poses lie on a common arc.
double ArcError(const TebResult& r, std::size_t i) {
  const Eigen::Vector2d d = r.poses[i + 1] - r.poses[i];
  if (d.norm() < 1e-6) return 0.0;
  const double e = (std::cos(r.yaws[i]) + std::cos(r.yaws[i + 1])) * d.y() -
                   (std::sin(r.yaws[i]) + std::sin(r.yaws[i + 1])) * d.x();
  return std::fabs(e) / (2.0 * d.norm());
}

struct UnicycleLoop {
  bool reached{false};
  int plans{0};
  int unusable{0};
  double max_arc_error{0.0};  ///< over every band segment of every plan
  double min_forward{0.0};    ///< smallest Δp·h_i over every band segment [m]
  double min_v{0.0};          ///< smallest commanded v [m/s]
  double max_abs_w{0.0};      ///< largest commanded |ω| [rad/s]
  double min_clearance{1e9};  ///< of the axle to the points [m]
};

/// A unicycle that follows each command exactly (the exact arc over the period).
UnicycleLoop RunUnicycle(TebPlanner& planner, const std::vector<Eigen::Vector2d>& path,
                         const std::vector<Eigen::Vector2d>& points, Eigen::Vector2d p, double yaw,
                         double t_max) {
  UnicycleLoop out;
  double v = 0.0, w = 0.0;
  const TebResult* result = nullptr;
  double t_plan = 0.0;
  int step = 0;
  for (double t = 0.0; t < t_max; t = ++step * kControlPeriod) {
    if (step % 2 == 0) {
      const Eigen::Vector2d v_W = v * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
      result = &planner.Plan(TebInputs{
          .p = p, .v = v_W, .path = path, .obstacles = points, .yaw = yaw, .yaw_rate = w});
      t_plan = t;
      ++out.plans;
      if (!TebBandUsable(result->status)) ++out.unusable;
      EXPECT_EQ(result->yaws.size(), result->poses.size());
      for (std::size_t i = 0; i + 1 < result->poses.size(); ++i) {
        out.max_arc_error = std::max(out.max_arc_error, ArcError(*result, i));
        const Eigen::Vector2d h(std::cos(result->yaws[i]), std::sin(result->yaws[i]));
        out.min_forward =
            std::min(out.min_forward, (result->poses[i + 1] - result->poses[i]).dot(h));
      }
    }
    const UnicycleCommand c = result->UnicycleAt(t - t_plan, planner.config());
    EXPECT_TRUE(std::isfinite(c.v) && std::isfinite(c.w));
    v = c.v;
    w = c.w;
    out.min_v = std::min(out.min_v, v);
    out.max_abs_w = std::max(out.max_abs_w, std::fabs(w));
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

TEST(TebDiffDriveTest, TheBandSatisfiesTheNonHolonomicConstraint) {
  const TebConfig config = TurtleBotConfig();
  TebPlanner planner(config);
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {4.0, 2.0}, {8.0, 2.0}};
  const UnicycleLoop out = RunUnicycle(planner, path, {}, {0.0, 0.0}, 0.0, 80.0);
  EXPECT_TRUE(out.reached);
  EXPECT_EQ(out.unusable, 0);
  // A soft edge of weight 1000 against time optimality: every chord stays within two degrees
  // of the mean heading of its poses.
  EXPECT_LT(out.max_arc_error, 0.035);
}

TEST(TebDiffDriveTest, AForwardOnlyRobotFacingAwayTurnsInsteadOfReversing) {
  const TebConfig config = TurtleBotConfig();
  TebPlanner planner(config);
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {6.0, 0.0}};
  // Facing straight away from the goal: the band turns in place first.
  const UnicycleLoop out = RunUnicycle(planner, path, {}, {0.0, 0.0}, kPi - 0.1, 80.0);
  EXPECT_TRUE(out.reached);
  EXPECT_GE(out.min_v, 0.0);
  EXPECT_GT(out.min_forward, -0.01);  // the forward-drive penalty: no segment goes backward
  EXPECT_LE(out.max_abs_w, config.max_vel_theta);
  EXPECT_GT(out.max_abs_w, 0.5 * config.max_vel_theta);  // it did turn, near its limit
}

TEST(TebDiffDriveTest, CommandsKeepTheLimitsPastABlockInACorridor) {
  const TebConfig config = TurtleBotConfig();
  TebPlanner planner(config);
  const test::CorridorScene scene;
  const UnicycleLoop out = RunUnicycle(planner, scene.path, scene.points, scene.start, 0.0, 120.0);
  EXPECT_TRUE(out.reached);
  EXPECT_GE(out.min_v, 0.0);
  EXPECT_LE(out.max_abs_w, config.max_vel_theta);
  EXPECT_GT(out.min_clearance, config.robot_radius);
  EXPECT_LT(out.max_arc_error, 0.05);
}

TEST(TebDiffDriveTest, ABandSegmentsSpeedAndTurnRateStayNearTheLimits) {
  const TebConfig config = TurtleBotConfig();
  TebPlanner planner(config);
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {3.0, 0.0}, {3.0, 3.0}};
  const TebResult& r = planner.Plan(TebInputs{.p = {0.0, 0.0}, .path = path, .yaw = 0.0});
  ASSERT_TRUE(TebBandUsable(r.status)) << ToString(r.status);
  ASSERT_EQ(r.yaws.size(), r.poses.size());
  EXPECT_EQ(r.yaws.front(), 0.0);
  for (std::size_t i = 0; i < r.time_diffs.size(); ++i) {
    const double dt = r.time_diffs[i];
    const double w = WrapAngle(r.yaws[i + 1] - r.yaws[i]) / dt;
    // Soft limits: within penalty-sized excess of them.
    EXPECT_LE((r.poses[i + 1] - r.poses[i]).norm() / dt, config.max_vel_x + 0.05) << i;
    EXPECT_LE(std::fabs(w), config.max_vel_theta + 0.1) << i;
  }
}

TEST(TebDiffDriveTest, TheCommandIsSaturatedToTheLimits) {
  TebResult r;
  r.poses = {{0.0, 0.0}, {-1.0, 0.0}};
  r.yaws = {0.0, 2.0};
  r.time_diffs = {0.5};
  const TebConfig config = TurtleBotConfig();
  const UnicycleCommand c = r.UnicycleAt(0.0, config);
  EXPECT_EQ(c.v, 0.0);  // −2 m/s backward, no reverse allowed
  EXPECT_EQ(c.w, config.max_vel_theta);
  EXPECT_EQ(r.UnicycleAt(1.0, config).v, 0.0);  // past the band's end
  TebConfig reverse = config;
  reverse.max_vel_x_backwards = 0.3;
  EXPECT_EQ(r.UnicycleAt(0.0, reverse).v, -0.3);
}

TEST(TebDiffDriveTest, ValidateNamesTheDiffDriveKeys) {
  TebConfig c = TurtleBotConfig();
  EXPECT_TRUE(Validate(c).empty());
  c.solver = "banded";
  c.min_turning_radius = 0.5;
  const Violations v = Validate(c);
  EXPECT_TRUE(dgap::test::HasKey(v, "solver"));
  EXPECT_TRUE(dgap::test::HasKey(v, "min_turning_radius"));
  TebConfig model = TurtleBotConfig();
  model.robot_model = "car";
  EXPECT_TRUE(dgap::test::HasKey(Validate(model), "robot_model"));
  EXPECT_THROW(TebPlanner{model}, std::invalid_argument);
}

TEST(TebDiffDriveTest, EveryVisitedKeyIsValidatedForADiffDriveBand) {
  dgap::test::ExpectEveryFieldValidated(TurtleBotConfig(),
                                        [](const TebConfig& c) { return Validate(c); });
}

TEST(TebDiffDriveTest, NonFiniteHeadingIsRejectedWithoutSolving) {
  TebPlanner planner(TurtleBotConfig());
  const std::vector<Eigen::Vector2d> path{{0.0, 0.0}, {3.0, 0.0}};
  const TebResult& r = planner.Plan(TebInputs{.p = {0.0, 0.0}, .path = path, .yaw = std::nan("")});
  EXPECT_EQ(r.status, SolveStatus::kInvalidInput);
  const UnicycleCommand c = r.UnicycleAt(0.0, planner.config());
  EXPECT_EQ(c.v, 0.0);
  EXPECT_EQ(c.w, 0.0);
}

}  // namespace
}  // namespace dgap::baselines
