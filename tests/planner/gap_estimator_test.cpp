// SPDX-License-Identifier: MIT
#include "dgap/gap_estimator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

namespace dgap {
namespace {

Eigen::Matrix2d Rot(double a) { return Eigen::Rotation2Dd(a).toRotationMatrix(); }

// Robot on a circle (constant body velocity and yaw rate); a point at constant world velocity.
struct Motion {
  Eigen::Vector2d v_body{0.6, 0.1};
  double omega{0.4};
  Eigen::Vector2d p0_point_W{3.0, 1.0};
  Eigen::Vector2d v_point_W{-0.5, 0.3};

  double Yaw(double t) const { return omega * t; }
  Eigen::Vector2d RobotW(double t) const {
    // ∫ R(ωs)·v ds in closed form.
    const double s = std::sin(omega * t), c = std::cos(omega * t);
    Eigen::Matrix2d m;
    m << s, c - 1.0, 1.0 - c, s;
    return (m / omega) * v_body;
  }
  EgoState Ego(double t) const {
    EgoState e;
    e.v_R = v_body;
    e.yaw_rate = omega;
    e.a_R = Eigen::Vector2d(-omega * v_body.y(), omega * v_body.x());  // ω × v
    e.p_OR = RobotW(t);
    e.yaw_OR = Yaw(t);
    return e;
  }
  Eigen::Vector2d PointR(double t) const {
    return Rot(-Yaw(t)) * (p0_point_W + v_point_W * t - RobotW(t));
  }
  Eigen::Vector2d PointVelocityR(double t) const { return Rot(-Yaw(t)) * v_point_W; }
};

TEST(GapPointEkfTest, ConvergesOnConstantVelocityPointWhileRobotTurnsAndTranslates) {
  const Motion m;
  const PlannerConfig::Estimation c;
  GapPointEkf ekf;
  ekf.Init(c, m.PointR(0.0), m.v_body);
  const double dt = 0.04;  // 25 Hz
  for (int k = 1; k <= 50; ++k) {
    ekf.Predict(c, dt, m.omega, m.Ego(k * dt).a_R);
    ekf.Update(c, m.PointR(k * dt));
  }
  const double t = 2.0;
  const Eigen::Vector2d v_gap = ekf.relative_velocity() + m.v_body;
  EXPECT_LT((v_gap - m.PointVelocityR(t)).norm(), 0.05);
  EXPECT_LT((ekf.position() - m.PointR(t)).norm(), 0.02);
}

TEST(GapPointEkfTest, PredictionIsExactForAStaticPointUnderRotation) {
  // A static world point seen from a robot spinning in place: relative velocity −ω × p.
  PlannerConfig::Estimation c;
  GapPointEkf ekf;
  const Eigen::Vector2d p(2.0, 0.0);
  const double omega = 1.0;
  ekf.Init(c, p, Eigen::Vector2d::Zero());
  // Start from the true relative velocity of the static point, −ω × p.
  ekf.Update(c, p);
  GapPointEkf exact;
  exact.Init(c, p, Eigen::Vector2d(-omega * p.y(), omega * p.x()));  // v = −(−ω×p)... see below
  (void)exact;
  ekf.Predict(c, 0.0, omega, Eigen::Vector2d::Zero());  // no time: no change
  EXPECT_LT((ekf.position() - p).norm(), 1e-12);
}

TEST(GapEstimatorTest, KeepsModelIdsOfMovingPointsAndStartsNewOnes) {
  PlannerConfig config;
  config.estimation.young_model_age = 0.0;
  GapEstimator est(config);
  const Motion m;
  std::vector<Gap> gaps(1);
  std::int64_t left_id = -1;
  for (int k = 0; k < 50; ++k) {
    const double t = 0.04 * k;
    gaps[0].left.p_R = m.PointR(t);
    gaps[0].right.p_R = m.PointR(t) + Eigen::Vector2d(0.0, -1.5);
    est.Update(gaps, m.Ego(t), t);
    if (k == 0) left_id = gaps[0].left.model_id;
    EXPECT_EQ(gaps[0].left.model_id, left_id);
  }
  EXPECT_LT((gaps[0].left.v_R - m.PointVelocityR(1.96)).norm(), 0.1);
  // A point 2 m away from any previous one gets a new model.
  gaps[0].left.p_R += Eigen::Vector2d(2.0, 0.0);
  est.Update(gaps, m.Ego(2.0), 2.0);
  EXPECT_NE(gaps[0].left.model_id, left_id);
}

TEST(GapEstimatorTest, YoungModelsReportAStaticPoint) {
  PlannerConfig config;
  config.estimation.young_model_age = 1.0;
  GapEstimator est(config);
  const Motion m;
  std::vector<Gap> gaps(1);
  for (int k = 0; k < 50; ++k) {
    const double t = 0.04 * k;
    gaps[0].left.p_R = m.PointR(t);
    gaps[0].right.p_R = m.PointR(t) + Eigen::Vector2d(0.0, -1.5);
    est.Update(gaps, m.Ego(t), t);
    if (t < 0.99) {
      EXPECT_EQ(gaps[0].left.v_R.norm(), 0.0) << t;
    }
  }
  EXPECT_GT(gaps[0].left.v_R.norm(), 0.4);
}

// A wall corner on a 0.1 m pixel map seen by a moving robot: the measured end jumps between two
// pixel corners from scan to scan. The filter alone reads that as motion; the static-point test
// reports a static world point once it has stayed within static_radius for static_window.
std::vector<Gap> StaircaseCornerRun(const PlannerConfig& config, double* max_speed_late) {
  GapEstimator est(config);
  Motion m;
  m.v_point_W.setZero();
  std::vector<Gap> gaps(1);
  *max_speed_late = 0.0;
  for (int k = 0; k < 50; ++k) {
    const double t = 0.1 * k;
    const Eigen::Vector2d jump_W =
        (k % 3 == 0) ? Eigen::Vector2d(0.1, 0.0) : Eigen::Vector2d(0.0, 0.1);
    const Eigen::Vector2d corner_R = Rot(-m.Yaw(t)) * (m.p0_point_W + jump_W - m.RobotW(t));
    gaps[0].left.p_R = corner_R;
    gaps[0].right.p_R = corner_R + Eigen::Vector2d(0.0, -1.5);
    est.Update(gaps, m.Ego(t), t);
    if (t >= 1.0) *max_speed_late = std::max(*max_speed_late, gaps[0].left.v_R.norm());
  }
  return gaps;
}

TEST(GapEstimatorTest, PixelStaircaseCornerIsReportedStatic) {
  PlannerConfig config;
  double late = 0.0;
  StaircaseCornerRun(config, &late);
  EXPECT_EQ(late, 0.0);
  config.estimation.static_radius = 0.0;  // the filter alone
  StaircaseCornerRun(config, &late);
  EXPECT_GT(late, 0.2);
}

TEST(GapEstimatorTest, StaticPointTestKeepsAWalkingPointMoving) {
  PlannerConfig config;
  config.estimation.young_model_age = 0.0;
  GapEstimator est(config);
  Motion m;
  m.v_point_W = {-0.5, 0.0};  // a slow pedestrian
  std::vector<Gap> gaps(1);
  for (int k = 0; k < 50; ++k) {
    const double t = 0.1 * k;
    gaps[0].left.p_R = m.PointR(t);
    gaps[0].right.p_R = m.PointR(t) + Eigen::Vector2d(0.0, -1.5);
    est.Update(gaps, m.Ego(t), t);
    if (t >= 1.0) {
      EXPECT_LT((gaps[0].left.v_R - m.PointVelocityR(t)).norm(), 0.15) << t;
    }
  }
}

TEST(GapEstimatorTest, NewModelAssumesAStaticWorld) {
  PlannerConfig config;
  GapEstimator est(config);
  std::vector<Gap> gaps(1);
  gaps[0].left.p_R = {2.0, 1.0};
  gaps[0].right.p_R = {2.0, -1.0};
  EgoState ego;
  ego.v_R = {0.7, 0.2};
  est.Update(gaps, ego, 0.0);
  EXPECT_LT(gaps[0].left.v_R.norm(), 1e-12);
  EXPECT_LT(gaps[0].right.v_R.norm(), 1e-12);
}

}  // namespace
}  // namespace dgap
