// SPDX-License-Identifier: MIT
#include "dgap/tools/wilson.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace dgap::tools {

namespace {

constexpr double kZ95 = 1.959963984540054;  // the standard normal's 97.5 % quantile

}  // namespace

ShareInterval WilsonInterval95(int successes, int trials) {
  assert(successes >= 0 && successes <= trials);
  if (trials <= 0) return {};
  const double n = trials;
  const double p = successes / n;
  const double z2 = kZ95 * kZ95;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = kZ95 / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  ShareInterval interval{std::max(0.0, centre - half), std::min(1.0, centre + half)};
  if (successes == 0) interval.low = 0.0;  // exact at the ends (rounding would give ±1e-17)
  if (successes == trials) interval.high = 1.0;
  return interval;
}

}  // namespace dgap::tools
