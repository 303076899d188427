// SPDX-License-Identifier: MIT
// The TEB terms' hand-written Jacobians against central differences, at points where every
// penalty is active (and one where none is).
#include "../../../planner/src/baselines/teb_terms.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <vector>

namespace dgap::baselines::teb_terms {
namespace {

// A term as a function of one flat parameter vector x: residuals r, and the Jacobian dr/dx
// (rows × x.size(), row-major).
using Term = std::function<void(const std::vector<double>& x, double* r, double* jacobian)>;

void ExpectJacobianMatchesDifferences(const Term& term, std::vector<double> x, int rows) {
  const int n = static_cast<int>(x.size());
  std::vector<double> r(rows), analytic(static_cast<std::size_t>(rows * n));
  term(x, r.data(), analytic.data());
  constexpr double kStep = 1e-6;
  for (int c = 0; c < n; ++c) {
    std::vector<double> plus(rows), minus(rows);
    const double x0 = x[c];
    x[c] = x0 + kStep;
    term(x, plus.data(), nullptr);
    x[c] = x0 - kStep;
    term(x, minus.data(), nullptr);
    x[c] = x0;
    for (int i = 0; i < rows; ++i) {
      const double numeric = (plus[i] - minus[i]) / (2.0 * kStep);
      EXPECT_NEAR(analytic[i * n + c], numeric, 1e-5 * (1.0 + std::abs(numeric)))
          << "residual " << i << ", parameter " << c;
    }
  }
}

// Copies block Jacobians (rows × width each, row-major) into columns of one rows × n matrix.
void Place(const double* block, int rows, int width, int col, int n, double* out) {
  for (int i = 0; i < rows; ++i) {
    for (int c = 0; c < width; ++c) out[i * n + col + c] = block[i * width + c];
  }
}

TEST(TebTermsTest, SegmentJacobianMatchesDifferences) {
  const SegmentWeights w{1.0, std::sqrt(2.0), 0.9, std::sqrt(0.2)};
  // x = p1 (2), p2 (2), dt: fast in x (penalised), slow backwards in y, and one inside.
  for (const std::vector<double>& x0 : {std::vector<double>{0.0, 0.0, 0.5, -0.05, 0.3},
                                        std::vector<double>{0.0, 0.0, 0.1, -0.6, 0.4},
                                        std::vector<double>{1.0, 1.0, 1.1, 1.05, 0.3}}) {
    ExpectJacobianMatchesDifferences(
        [&](const std::vector<double>& x, double* r, double* j) {
          std::array<double, 10> j1{}, j2{};
          std::array<double, 5> jt{};
          Segment(w, &x[0], &x[2], x[4], r, j ? j1.data() : nullptr, j ? j2.data() : nullptr,
                  j ? jt.data() : nullptr);
          if (!j) return;
          Place(j1.data(), 5, 2, 0, 5, j);
          Place(j2.data(), 5, 2, 2, 5, j);
          Place(jt.data(), 5, 1, 4, 5, j);
        },
        x0, 5);
  }
}

TEST(TebTermsTest, AccelerationJacobianMatchesDifferences) {
  // x = p0, p1, p2, dt1, dt2: sharp speed-up in x, braking in y.
  ExpectJacobianMatchesDifferences(
      [&](const std::vector<double>& x, double* r, double* j) {
        std::array<double, 4> j0{}, j1{}, j2{};
        std::array<double, 2> jt1{}, jt2{};
        Acceleration(1.0, 0.5, &x[0], &x[2], &x[4], x[6], x[7], r, j ? j0.data() : nullptr,
                     j ? j1.data() : nullptr, j ? j2.data() : nullptr, j ? jt1.data() : nullptr,
                     j ? jt2.data() : nullptr);
        if (!j) return;
        Place(j0.data(), 2, 2, 0, 8, j);
        Place(j1.data(), 2, 2, 2, 8, j);
        Place(j2.data(), 2, 2, 4, 8, j);
        Place(jt1.data(), 2, 1, 6, 8, j);
        Place(jt2.data(), 2, 1, 7, 8, j);
      },
      {0.0, 0.0, 0.1, 0.3, 0.5, 0.35, 0.3, 0.25}, 2);
}

TEST(TebTermsTest, StartAndGoalAccelerationJacobiansMatchDifferences) {
  const double v_start[2] = {-0.8, 0.2};
  ExpectJacobianMatchesDifferences(
      [&](const std::vector<double>& x, double* r, double* j) {
        std::array<double, 4> j0{}, j1{};
        std::array<double, 2> jt{};
        StartAcceleration(1.0, 0.5, v_start, &x[0], &x[2], x[4], r, j ? j0.data() : nullptr,
                          j ? j1.data() : nullptr, j ? jt.data() : nullptr);
        if (!j) return;
        Place(j0.data(), 2, 2, 0, 5, j);
        Place(j1.data(), 2, 2, 2, 5, j);
        Place(jt.data(), 2, 1, 4, 5, j);
      },
      {0.0, 0.0, 0.25, -0.1, 0.3}, 2);
  ExpectJacobianMatchesDifferences(
      [&](const std::vector<double>& x, double* r, double* j) {
        std::array<double, 4> j1{}, j2{};
        std::array<double, 2> jt{};
        GoalAcceleration(1.0, 0.5, &x[0], &x[2], x[4], r, j ? j1.data() : nullptr,
                         j ? j2.data() : nullptr, j ? jt.data() : nullptr);
        if (!j) return;
        Place(j1.data(), 2, 2, 0, 5, j);
        Place(j2.data(), 2, 2, 2, 5, j);
        Place(jt.data(), 2, 1, 4, 5, j);
      },
      {0.0, 0.0, 0.2, -0.15, 0.3}, 2);
}

TEST(TebTermsTest, ObstacleJacobianMatchesDifferencesAndUnusedResidualsAreZero) {
  const double points[6] = {0.3, 0.1, -0.2, 0.4, 5.0, 5.0};  // third unused (count 2)
  double r[3] = {1.0, 1.0, 1.0};
  const double p[2] = {0.0, 0.0};
  Obstacles(2.0, 0.6, 3, 2, points, p, r, nullptr);
  EXPECT_GT(r[0], 0.0);
  EXPECT_GT(r[1], 0.0);
  EXPECT_EQ(r[2], 0.0);
  ExpectJacobianMatchesDifferences(
      [&](const std::vector<double>& x, double* res, double* j) {
        Obstacles(2.0, 0.6, 3, 2, points, x.data(), res, j);
      },
      {0.05, -0.02}, 3);
}

}  // namespace
}  // namespace dgap::baselines::teb_terms
