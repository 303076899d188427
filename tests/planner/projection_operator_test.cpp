// SPDX-License-Identifier: MIT
#include "dgap/projection_operator.hpp"
#include "support/config_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <span>
#include <vector>

namespace dgap {
namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Vector2d Polar(double r, double angle) { return {r * std::cos(angle), r * std::sin(angle)}; }

// `count` scan points at distances in [d_min, d_max], random bearings.
std::vector<Eigen::Vector2d> RandomPoints(int count, double d_min, double d_max,
                                          std::mt19937_64* rng) {
  std::uniform_real_distribution<double> dist(d_min, d_max), angle(-kPi, kPi);
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < count; ++i) points.push_back(Polar(dist(*rng), angle(*rng)));
  return points;
}

Eigen::Vector2d RandomCommand(double limit, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> u(-limit, limit);
  return {u(*rng), u(*rng)};
}

TEST(ProjectionOperatorTest, PsiIsOneAtUnityRadiusAndZeroAtZeroRadius) {
  const ProjectionConfig config;
  EXPECT_NEAR(ProjectionPsi(config.r_unity, config), 1.0, 1e-12);
  EXPECT_NEAR(ProjectionPsi(config.r_zero, config), 0.0, 1e-12);
  EXPECT_GT(ProjectionPsi(0.5 * config.r_unity, config), 1.0);
  EXPECT_LT(ProjectionPsi(2.0 * config.r_zero, config), 0.0);
}

TEST(ProjectionOperatorTest, NeverApproachesAnObstacleCloserThanUnityRadius) {
  const ProjectionConfig config;
  std::mt19937_64 rng(2025);
  int checked = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    auto points = RandomPoints(20, 0.05, 3.0, &rng);
    points.push_back(Polar(std::uniform_real_distribution<double>(0.02, config.r_unity)(rng),
                           std::uniform_real_distribution<double>(-kPi, kPi)(rng)));
    const Eigen::Vector2d v = RandomCommand(1.5, &rng);  // includes over-limit commands
    const SafetyFilterResult r = ApplyProjectionOperator(v, points, config);
    ASSERT_LT(r.distance, config.r_unity);
    EXPECT_LE(r.v_safe.dot(r.toward_nearest), 1e-12) << "trial " << trial;
    EXPECT_LE(r.v_safe.cwiseAbs().maxCoeff(), config.v_max + 1e-12);
    ++checked;
  }
  EXPECT_EQ(checked, 5000);
}

TEST(ProjectionOperatorTest, UnchangedWhenTheNearestObstacleIsBeyondZeroRadius) {
  const ProjectionConfig config;
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 1000; ++trial) {
    const auto points = RandomPoints(30, config.r_zero + 1e-6, 5.0, &rng);
    const Eigen::Vector2d v = RandomCommand(config.v_max, &rng);
    const SafetyFilterResult r = ApplyProjectionOperator(v, points, config);
    EXPECT_EQ(r.v_safe, v);
    EXPECT_FALSE(r.active);
    EXPECT_LT(r.psi, 0.0);
  }
}

TEST(ProjectionOperatorTest, UnchangedWhenMovingAway) {
  const ProjectionConfig config;
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 1000; ++trial) {
    const auto points = RandomPoints(30, 0.1, 3.0, &rng);
    const SafetyFilterResult probe = ApplyProjectionOperator({0, 0}, points, config);
    Eigen::Vector2d v = RandomCommand(config.v_max, &rng);
    if (v.dot(probe.toward_nearest) > 0.0) v = -v;
    const SafetyFilterResult r = ApplyProjectionOperator(v, points, config);
    EXPECT_EQ(r.v_safe, v);
    EXPECT_FALSE(r.active);
  }
}

TEST(ProjectionOperatorTest, RemovesPsiTimesTheApproachingComponentInBetween) {
  const ProjectionConfig config;
  const double d = 0.6;
  const std::vector<Eigen::Vector2d> points = {Polar(d, 0.3), Polar(2.0, -1.0)};
  const Eigen::Vector2d n = Polar(1.0, 0.3);
  const Eigen::Vector2d v(0.7, 0.2);
  const SafetyFilterResult r = ApplyProjectionOperator(v, points, config);
  ASSERT_TRUE(r.active);
  const double psi = ProjectionPsi(d, config);
  EXPECT_GT(psi, 0.0);
  EXPECT_LT(psi, 1.0);
  EXPECT_NEAR(r.v_safe.dot(n), (1.0 - psi) * v.dot(n), 1e-12);
  const Eigen::Vector2d tangent(-n.y(), n.x());
  EXPECT_NEAR(r.v_safe.dot(tangent), v.dot(tangent), 1e-12);
}

TEST(ProjectionOperatorTest, ClipsToTheSpeedLimitKeepingDirection) {
  const ProjectionConfig config;
  const SafetyFilterResult r =
      ApplyProjectionOperator({2.0, -1.0}, std::span<const Eigen::Vector2d>{}, config);
  EXPECT_TRUE(r.clipped);
  EXPECT_FALSE(r.active);
  EXPECT_NEAR((r.v_safe - Eigen::Vector2d(1.0, -0.5)).norm(), 0.0, 1e-12);
}

TEST(ProjectionOperatorTest, IgnoresNonFinitePointsAndZeroesNonFiniteCommands) {
  const ProjectionConfig config;
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Eigen::Vector2d> points = {{inf, 0.0}, {nan, nan}, {0.0, 0.0}};
  const SafetyFilterResult r = ApplyProjectionOperator({0.5, 0.0}, points, config);
  EXPECT_EQ(r.v_safe, Eigen::Vector2d(0.5, 0.0));
  EXPECT_FALSE(std::isfinite(r.distance));
  const SafetyFilterResult z = ApplyProjectionOperator({nan, 0.0}, points, config);
  EXPECT_EQ(z.v_safe, Eigen::Vector2d::Zero());
}

TEST(ProjectionOperatorTest, ScanViewMatchesCartesianPoints) {
  const ProjectionConfig config;
  std::vector<double> ranges(360);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> range(0.2, 4.0);
  for (double& r : ranges) r = range(rng);
  ranges[10] = std::numeric_limits<double>::infinity();
  ranges[11] = 10.0;  // at range_max: no return
  const ScanView scan{.angle_min = -kPi,
                      .angle_increment = 2 * kPi / 360,
                      .range_min = 0.05,
                      .range_max = 10.0,
                      .ranges = ranges};
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 360; ++i) {
    if (i == 10 || i == 11) continue;
    points.push_back(Polar(ranges[i], scan.angle_min + i * scan.angle_increment));
  }
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector2d v = RandomCommand(1.0, &rng);
    const SafetyFilterResult a = ApplyProjectionOperator(v, scan, config);
    const SafetyFilterResult b = ApplyProjectionOperator(v, points, config);
    EXPECT_NEAR((a.v_safe - b.v_safe).norm(), 0.0, 1e-12);
    EXPECT_EQ(a.active, b.active);
  }
  EXPECT_NEAR((RepulsionCommand(scan, config) - RepulsionCommand(points, config)).norm(), 0.0,
              1e-12);
}

// An agent ahead on +x at distance d approaching at `closing` m/s.
std::vector<MovingReturn> Agent(double d, double closing) {
  return {MovingReturn{{d, 0.0}, {-closing, 0.0}}};
}

TEST(ProjectionOperatorMovingTest, StandingStillBacksAwayAtTheClosingSpeedAtUnityRadius) {
  ProjectionConfig config;
  config.escape_horizon = 0.0;  // the Ψ law alone
  const auto agent = Agent(config.r_unity, 0.8);
  const std::vector<Eigen::Vector2d> points = {agent[0].p};
  const SafetyFilterResult r =
      ApplyProjectionOperator(Eigen::Vector2d::Zero(), points, agent, config);
  EXPECT_TRUE(r.moving_active);
  EXPECT_NEAR(r.moving_distance, config.r_unity, 1e-12);
  EXPECT_NEAR(r.v_safe.x(), -0.8, 1e-12);
  EXPECT_NEAR(r.v_safe.y(), 0.0, 1e-12);
}

TEST(ProjectionOperatorMovingTest, RelativeApproachIsScaledByPsiInBetween) {
  ProjectionConfig config;
  config.escape_horizon = 0.0;  // the Ψ law alone
  const double d = 0.6;
  const double psi = ProjectionPsi(d, config);
  const Eigen::Vector2d v(0.3, 0.4);  // toward the agent and sideways
  const auto agent = Agent(d, 0.5);
  const SafetyFilterResult r = ApplyProjectionOperator(v, {}, agent, config);
  // w·n = 0.3 + 0.5; the sideways part is untouched.
  EXPECT_NEAR(r.v_safe.x(), 0.3 - psi * 0.8, 1e-12);
  EXPECT_NEAR(r.v_safe.y(), 0.4, 1e-12);
}

TEST(ProjectionOperatorMovingTest, AStaticReturnGivesTheStaticLaw) {
  const ProjectionConfig config;
  const Eigen::Vector2d v(0.7, -0.2);
  const std::vector<Eigen::Vector2d> far_points = {{5.0, 5.0}};
  const std::vector<MovingReturn> still = {MovingReturn{{0.5, 0.1}, {0.0, 0.0}}};
  const std::vector<Eigen::Vector2d> as_point = {still[0].p};
  const SafetyFilterResult moving = ApplyProjectionOperator(v, far_points, still, config);
  const SafetyFilterResult fixed = ApplyProjectionOperator(v, as_point, config);
  EXPECT_NEAR((moving.v_safe - fixed.v_safe).norm(), 0.0, 1e-12);
}

TEST(ProjectionOperatorMovingTest, UnchangedForARecedingAgentOrBeyondZeroRadius) {
  ProjectionConfig config;
  config.escape_horizon = 0.0;  // the Ψ law alone; the escape looks beyond r_z
  const Eigen::Vector2d v(0.5, 0.0);
  // Walking away faster than the robot follows.
  const SafetyFilterResult receding = ApplyProjectionOperator(v, {}, Agent(0.5, -0.8), config);
  EXPECT_FALSE(receding.moving_active);
  EXPECT_EQ(receding.v_safe, v);
  const SafetyFilterResult far =
      ApplyProjectionOperator(v, {}, Agent(config.r_zero + 0.1, 1.0), config);
  EXPECT_FALSE(far.moving_active);
  EXPECT_EQ(far.v_safe, v);
}

TEST(ProjectionOperatorMovingTest, BackingAwayNeverApproachesAWallInsideUnityRadius) {
  // Agent ahead closing at 1 m/s, wall point right behind the robot: the static step has the
  // last word, so the robot does not back into the wall.
  const ProjectionConfig config;
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    const double angle = std::uniform_real_distribution<double>(-kPi, kPi)(rng);
    const std::vector<MovingReturn> agent = {MovingReturn{Polar(0.5, angle), Polar(-1.0, angle)}};
    const std::vector<Eigen::Vector2d> wall = {Polar(0.3, angle + kPi), agent[0].p};
    const SafetyFilterResult r =
        ApplyProjectionOperator(RandomCommand(1.0, &rng), wall, agent, config);
    ASSERT_NEAR(r.distance, 0.3, 1e-12);
    EXPECT_LE(r.v_safe.dot(r.toward_nearest), 1e-12) << "trial " << trial;
    EXPECT_LE(r.v_safe.cwiseAbs().maxCoeff(), config.v_max + 1e-12);
  }
}

// An agent 1.2 m ahead on +x, its visible face a 0.3 m arc, walking at the robot at 1 m/s.
std::vector<MovingReturn> FaceOfAgent(double lateral) {
  std::vector<MovingReturn> face;
  const Eigen::Vector2d centre(1.5, lateral);
  for (int k = -6; k <= 6; ++k) {
    face.push_back(MovingReturn{centre + Polar(0.3, kPi + k * 0.2), {-1.0, 0.0}});
  }
  return face;
}

TEST(ProjectionOperatorMovingTest, StepsOutOfTheWayOfAnAgentWalkingAtTheRobot) {
  const ProjectionConfig config;
  // The robot is slightly left of the agent's line: it steps left, sideways, while the face is
  // still beyond r_z (no Ψ step yet), and its relative path clears every return by r_u.
  const auto face = FaceOfAgent(-0.05);
  const SafetyFilterResult r = ApplyProjectionOperator(Eigen::Vector2d::Zero(), {}, face, config);
  EXPECT_TRUE(r.escape_active);
  EXPECT_FALSE(r.moving_active);
  EXPECT_GT(r.v_safe.y(), 0.3);
  const Eigen::Vector2d w = r.v_safe - face[0].v;
  for (const MovingReturn& m : face) {
    const double along = std::max(0.0, m.p.dot(w) / w.squaredNorm());
    EXPECT_GE((m.p - along * w).norm(), config.r_unity - 1e-9);
  }
  // Mirrored agent, mirrored escape.
  const SafetyFilterResult mirrored =
      ApplyProjectionOperator(Eigen::Vector2d::Zero(), {}, FaceOfAgent(0.05), config);
  EXPECT_NEAR(mirrored.v_safe.y(), -r.v_safe.y(), 1e-12);
  EXPECT_NEAR(mirrored.v_safe.x(), r.v_safe.x(), 1e-12);
}

TEST(ProjectionOperatorMovingTest, NoEscapeFromAnAgentThatPassesByOrWalksAway) {
  const ProjectionConfig config;
  // Passing 1 m to the side: no heading toward it is blocked.
  const SafetyFilterResult passing =
      ApplyProjectionOperator(Eigen::Vector2d::Zero(), {}, FaceOfAgent(1.0), config);
  EXPECT_FALSE(passing.escape_active);
  EXPECT_EQ(passing.v_safe, Eigen::Vector2d::Zero());
  // Walking away ahead of a robot that follows it.
  std::vector<MovingReturn> away = FaceOfAgent(0.0);
  for (MovingReturn& m : away) m.v = {0.5, 0.0};
  const SafetyFilterResult following =
      ApplyProjectionOperator(Eigen::Vector2d(0.8, 0.0), {}, away, config);
  EXPECT_FALSE(following.escape_active);
  // Switched off.
  ProjectionConfig off;
  off.escape_horizon = 0.0;
  EXPECT_FALSE(
      ApplyProjectionOperator(Eigen::Vector2d::Zero(), {}, FaceOfAgent(-0.05), off).escape_active);
}

TEST(ProjectionOperatorMovingTest, SwitchedOffItIsTheStaticFilter) {
  ProjectionConfig config;
  config.moving_returns = false;
  const Eigen::Vector2d v(0.0, 0.0);
  const auto agent = Agent(0.4, 1.0);
  const SafetyFilterResult r = ApplyProjectionOperator(v, {}, agent, config);
  EXPECT_FALSE(r.moving_active);
  EXPECT_EQ(r.v_safe, v);
}

TEST(RepulsionCommandTest, PushesAwayFromTheMeanInverseSquare) {
  const ProjectionConfig config;
  const std::vector<Eigen::Vector2d> ahead = {{0.5, 0.0}};
  EXPECT_NEAR((RepulsionCommand(ahead, config) - Eigen::Vector2d(-1.0, 0.0)).norm(), 0.0, 1e-12);
  // Symmetric points cancel; points beyond range are ignored.
  const std::vector<Eigen::Vector2d> sym = {{0.0, 0.7}, {0.0, -0.7}, {5.0, 0.0}};
  EXPECT_NEAR(RepulsionCommand(sym, config).norm(), 0.0, 1e-12);
  EXPECT_EQ(RepulsionCommand(std::vector<Eigen::Vector2d>{{5.0, 0.0}}, config),
            Eigen::Vector2d::Zero());
  // Very close points saturate at the speed limit.
  const std::vector<Eigen::Vector2d> close = {{0.05, 0.05}};
  const Eigen::Vector2d v = RepulsionCommand(close, config);
  EXPECT_NEAR(v.cwiseAbs().maxCoeff(), config.v_max, 1e-12);
  EXPECT_LT(v.x(), 0.0);
  EXPECT_LT(v.y(), 0.0);
}

TEST(ProjectionConfigTest, ValidateReportsEveryViolation) {
  EXPECT_TRUE(Validate(ProjectionConfig{}).empty());
  const ProjectionConfig bad{.r_unity = 1.0, .r_zero = 0.5, .v_max = 0.0};
  EXPECT_EQ(Validate(bad).size(), 2u);
  EXPECT_EQ(Validate(ProjectionConfig{.escape_horizon = -1.0}).size(), 1u);
}

TEST(ProjectionConfigTest, EveryVisitedKeyIsValidatedAndEachBadKeyIsOneViolation) {
  dgap::test::ExpectEveryFieldValidated(ProjectionConfig{}, [](const ProjectionConfig& c) { return Validate(c); });
}

}  // namespace
}  // namespace dgap
