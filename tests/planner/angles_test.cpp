// SPDX-License-Identifier: MIT
#include "dgap/angles.hpp"

#include <gtest/gtest.h>

namespace dgap {
namespace {

TEST(AnglesTest, WrapAngleMapsIntoHalfOpenMinusPiToPi) {
  EXPECT_DOUBLE_EQ(WrapAngle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(WrapAngle(0.5), 0.5);
  EXPECT_NEAR(WrapAngle(kTwoPi + 0.25), 0.25, 1e-12);
  EXPECT_NEAR(WrapAngle(-kTwoPi - 0.25), -0.25, 1e-12);
  EXPECT_NEAR(WrapAngle(3.0 * kPi / 2.0), -kPi / 2.0, 1e-12);
  // π itself belongs to the lower end of the interval.
  EXPECT_DOUBLE_EQ(WrapAngle(kPi), -kPi);
  EXPECT_DOUBLE_EQ(WrapAngle(-kPi), -kPi);
  for (double a = -20.0; a < 20.0; a += 0.37) {
    const double w = WrapAngle(a);
    EXPECT_GE(w, -kPi);
    EXPECT_LT(w, kPi);
    EXPECT_NEAR(std::remainder(a - w, kTwoPi), 0.0, 1e-9) << a;
  }
}

TEST(AnglesTest, CcwAngleIsTheCounterClockwiseSweepInZeroToTwoPi) {
  EXPECT_DOUBLE_EQ(CcwAngle(0.0, 0.0), 0.0);
  EXPECT_NEAR(CcwAngle(0.0, kPi / 2.0), kPi / 2.0, 1e-12);
  // Clockwise a quarter turn is counter-clockwise three quarters.
  EXPECT_NEAR(CcwAngle(kPi / 2.0, 0.0), 3.0 * kPi / 2.0, 1e-12);
  // Across the ±π seam.
  EXPECT_NEAR(CcwAngle(3.0, -3.0), kTwoPi - 6.0, 1e-12);
  EXPECT_NEAR(CcwAngle(-3.0, 3.0), 6.0, 1e-12);
  for (double from = -7.0; from < 7.0; from += 0.9) {
    for (double to = -7.0; to < 7.0; to += 1.1) {
      const double d = CcwAngle(from, to);
      EXPECT_GE(d, 0.0);
      EXPECT_LT(d, kTwoPi);
      EXPECT_NEAR(std::remainder(from + d - to, kTwoPi), 0.0, 1e-9);
    }
  }
}

}  // namespace
}  // namespace dgap
