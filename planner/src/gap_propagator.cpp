// SPDX-License-Identifier: MIT
#include "dgap/gap_propagator.hpp"

#include <algorithm>
#include <cmath>

#include "dgap/angles.hpp"

namespace dgap {
namespace {

Eigen::Vector2d Unit(const Eigen::Vector2d& p) {
  const double n = p.norm();
  return n > 1e-12 ? Eigen::Vector2d(p / n) : Eigen::Vector2d(1.0, 0.0);
}

// The span α of the gap with ends l, r (GapSpan) and the unit vector of its bisector β_l − α/2,
// from one bearing per end.
struct Opening {
  double span;
  Eigen::Vector2d centre;
};

Opening OpeningOf(const Eigen::Vector2d& l, const Eigen::Vector2d& r) {
  const double b_l = std::atan2(l.y(), l.x());
  const double span = CcwAngle(std::atan2(r.y(), r.x()), b_l);
  const double c = b_l - 0.5 * span;
  return {span, {std::cos(c), std::sin(c)}};
}

struct Ends {
  Eigen::Vector2d l, r;
};

}  // namespace

GapLifespan PropagateGap(const PlannerConfig& config, const Gap& gap,
                         std::span<PredictedGap> track) {
  const double dt = config.propagation.integrate_stept;
  const double horizon = config.propagation.integrate_maxt;
  const double min_width = 2.0 * InflatedRadius(config);
  const int steps = HorizonSteps(config);
  auto at = [&](double t) {
    return Ends{gap.left.p_R + gap.left.v_R * t, gap.right.p_R + gap.right.v_R * t};
  };
  for (std::size_t k = 0; k < track.size(); ++k) {
    const double t = dt * static_cast<double>(k);
    const Ends e = at(t);
    track[k] = PredictedGap{t, e.l, e.r};
  }
  // The conditions are checked every check_step (dt in the paper) against the previous
  // check's centre bearing.
  const double h = config.propagation.check_step;
  const int checks = static_cast<int>(std::floor(steps * dt / h + 1e-9));
  Eigen::Vector2d centre_prev = OpeningOf(gap.left.p_R, gap.right.p_R).centre;
  for (int k = 1; k <= checks; ++k) {
    const double t = h * k;
    const Ends e = at(t);
    const Opening opening = OpeningOf(e.l, e.r);
    const double span = opening.span;
    const double dl = Unit(e.l).dot(centre_prev);
    const double dr = Unit(e.r).dot(centre_prev);
    if (span > kPi && dl > 0.0 && dr > 0.0) {
      // Closed by crossing: rewind to the last instant still open and wide enough.
      for (int j = k - 1; j >= 0; --j) {
        const double tau = h * j;
        const Ends b = at(tau);
        const double r_min = std::min(b.l.norm(), b.r.norm());
        if (GapSpan(b.l, b.r) < kPi && r_min * (Unit(b.l) - Unit(b.r)).norm() > min_width) {
          return {tau, GapEnd::kClosed};
        }
      }
      return {0.0, GapEnd::kClosed};
    }
    if (span < kPi && dl < 0.0 && dr < 0.0) return {t - h, GapEnd::kOverlapped};
    centre_prev = opening.centre;
  }
  return {horizon, GapEnd::kTimedOut};
}

}  // namespace dgap
