// SPDX-License-Identifier: MIT
#pragma once

// Angle helpers shared by every planner stage. Angles in radians, counter-clockwise positive.

#include <cmath>
#include <numbers>

namespace dgap {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Wraps an angle into [−π, π).
inline double WrapAngle(double a) {
  a = std::fmod(a + kPi, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a - kPi;
}

/// Counter-clockwise angle swept from `from` to `to`, in [0, 2π).
inline double CcwAngle(double from, double to) {
  double d = std::fmod(to - from, kTwoPi);
  if (d < 0.0) d += kTwoPi;
  return d;
}

}  // namespace dgap
