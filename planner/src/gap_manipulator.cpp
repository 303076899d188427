// SPDX-License-Identifier: MIT
#include "dgap/gap_manipulator.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "dgap/angles.hpp"

namespace dgap {
namespace {

double BearingOf(const Eigen::Vector2d& p) { return std::atan2(p.y(), p.x()); }
Eigen::Vector2d Polar(double range, double bearing) {
  return range * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
}

}  // namespace

bool ConvertRadialGap(const PlannerConfig& config, const ScanData& scan, Gap* gap) {
  if (!gap->radial) return false;
  const bool right_near = gap->right_type;
  GapPoint& near = right_near ? gap->right : gap->left;
  GapPoint& far = right_near ? gap->left : gap->right;
  if (near.v_R.norm() >= config.manipulation.rgc_max_pivot_speed) return false;
  // Right type: the opening lies counter-clockwise of the near end, so turn by +η.
  const double eta = right_near ? config.manipulation.rgc_angle : -config.manipulation.rgc_angle;
  const Eigen::Vector2d arm = Eigen::Rotation2Dd(eta) * (far.p_R - near.p_R);
  const Eigen::Vector2d pivot = near.p_R + arm;
  const int pivot_index = scan.IndexOf(BearingOf(pivot));
  const int n = scan.size();
  const int step = right_near ? 1 : n - 1;  // walk toward the pivot, wrapping on full circles
  double d_min = arm.norm();
  for (int i = far.index;; i = (i + step) % n) {
    if (!scan.Free(i)) d_min = std::min(d_min, (scan.Point(i) - near.p_R).norm());
    if (i == pivot_index) break;
    if (!scan.full_circle && ((right_near && i == n - 1) || (!right_near && i == 0))) break;
  }
  far.p_R = near.p_R + d_min * arm.normalized();
  far.range = far.p_R.norm();
  far.index = scan.IndexOf(BearingOf(far.p_R));
  far.v_R.setZero();
  return true;
}

ManipulatedGap ManipulateGap(const PlannerConfig& config, const Gap& gap,
                             const Eigen::Vector2d& waypoint_R) {
  ManipulatedGap m;
  m.v_left = gap.left.v_R;
  m.v_right = gap.right.v_R;
  m.p_left = m.p_left_end = gap.left.p_R;
  m.p_right = m.p_right_end = gap.right.p_R;
  const double r_infl = InflatedRadius(config);
  const double rho_l = gap.left.p_R.norm();
  const double rho_r = gap.right.p_R.norm();
  const double span = GapSpan(gap.left.p_R, gap.right.p_R);
  if (!(rho_l > r_infl && rho_r > r_infl)) {
    m.reject = RejectReason::kTooNarrow;
    return m;
  }
  const double a_l = std::asin(r_infl / rho_l);
  const double a_r = std::asin(r_infl / rho_r);
  const double inflated_span = span - a_l - a_r;
  if (!(inflated_span > 0.0)) {
    m.reject = RejectReason::kTooNarrow;
    return m;
  }
  // Each edge becomes tangent to the r_infl circle around its end.
  const double b_l = BearingOf(gap.left.p_R) - a_l;
  const double b_r = BearingOf(gap.right.p_R) + a_r;
  const double range_l = rho_l / std::cos(a_l);
  const double range_r = rho_r / std::cos(a_r);
  m.p_left = Polar(range_l, b_l);
  m.p_right = Polar(range_r, b_r);

  const double kappa = config.manipulation.goal_fraction;
  Eigen::Vector2d goal;
  if (inflated_span < kPi) {
    goal = kappa * m.p_left + (1.0 - kappa) * m.p_right;
    m.v_goal = kappa * m.v_left + (1.0 - kappa) * m.v_right;
    if (goal.norm() < 1e-9) goal = Polar(0.5 * (range_l + range_r), b_l - 0.5 * inflated_span);
  } else {
    // Wide gap: aim at the local waypoint's bearing, clamped into the gap.
    const double b_w = BearingOf(waypoint_R);
    double b_g = b_w;
    if (CcwAngle(b_r, b_w) > inflated_span) {
      b_g = CcwAngle(b_w, b_r) < CcwAngle(b_l, b_w) ? b_r : b_l;
    }
    const double f = std::clamp(CcwAngle(b_g, b_l) / inflated_span, 0.0, 1.0);
    goal = Polar(range_l + (range_r - range_l) * f, b_g);
    m.v_goal = m.v_left + (m.v_right - m.v_left) * f;
  }
  m.p_goal = goal + config.manipulation.goal_offset_factor * r_infl * goal.normalized();
  return m;
}

}  // namespace dgap
