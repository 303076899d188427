// SPDX-License-Identifier: MIT
#include "dgap/projection_operator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "dgap/angles.hpp"
#include "dgap/types.hpp"
#include "require_field.hpp"

namespace dgap {
namespace {

// Points closer than this to the robot centre carry no direction and are skipped.
constexpr double kMinDistance = 1e-9;

template <typename F>
void ForEachPoint(std::span<const Eigen::Vector2d> points, F&& f) {
  for (const Eigen::Vector2d& p : points) {
    if (p.allFinite()) f(p);
  }
}

template <typename F>
void ForEachPoint(const ScanView& scan, F&& f) {
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (r < scan.range_min || !IsReturn(r, scan.range_max)) continue;
    const double bearing = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    f(Eigen::Vector2d(r * std::cos(bearing), r * std::sin(bearing)));
  }
}

// The headings of the relative velocity w (as bearings relative to w, [c − h, c + h]) that
// pass the return at p closer than r_u within the horizon, if any.
bool Blocked(const Eigen::Vector2d& p, double heading, double reach, const ProjectionConfig& config,
             double* c, double* h) {
  const double d = p.norm();
  if (d < kMinDistance || d > reach) return false;
  *c = WrapAngle(std::atan2(p.y(), p.x()) - heading);
  *h = d <= config.r_unity ? 0.5 * kPi : std::asin(config.r_unity / d);
  return true;
}

// The lateral escape from the agent of `nearest` (see ApplyProjectionOperator): updates *v.
void EscapeMoving(std::span<const MovingReturn> moving, const MovingReturn& nearest,
                  const ProjectionConfig& config, Eigen::Vector2d* v, SafetyFilterResult* out) {
  if (!(config.escape_horizon > 0.0) || nearest.v.dot(nearest.p) >= 0.0) return;
  const Eigen::Vector2d w = *v - nearest.v;
  const double speed = w.norm();
  if (speed < kMinDistance) return;
  const double heading = std::atan2(w.y(), w.x());
  const double reach = speed * config.escape_horizon + config.r_unity;
  auto of_agent = [&](const MovingReturn& m) {
    return m.p.allFinite() && (m.p - nearest.p).norm() <= config.escape_agent_width;
  };
  // Grow the blocked interval [lo, hi] around heading 0 until no return of the agent extends
  // it; each pass that changes it extends it by a whole interval, so the passes are bounded.
  double lo = 0.0;
  double hi = 0.0;
  bool blocked = false;
  for (std::size_t pass = 0; pass <= moving.size(); ++pass) {
    bool grew = false;
    for (const MovingReturn& m : moving) {
      double c = 0.0;
      double h = 0.0;
      if (!of_agent(m) || !Blocked(m.p, heading, reach, config, &c, &h)) continue;
      if (c - h > hi || c + h < lo || (!blocked && (c - h > 0.0 || c + h < 0.0))) continue;
      blocked = true;
      grew = grew || c - h < lo || c + h > hi;
      lo = std::min(lo, c - h);
      hi = std::max(hi, c + h);
    }
    if (!grew) break;
  }
  if (!blocked) return;
  // Rotate to the nearer edge (counter-clockwise on a tie), keeping the relative speed, at
  // most a right angle: an agent too close to pass in front of still leaves a sideways step
  // (its projection there would be the agent's own velocity, pinning the robot against
  // whatever is behind it).
  const double turn = std::clamp(hi <= -lo ? hi : lo, -0.5 * kPi, 0.5 * kPi);
  const double h = heading + turn;
  *v = nearest.v + speed * Eigen::Vector2d(std::cos(h), std::sin(h));
  out->escape_active = true;
}

// The relative-velocity step against the nearest moving return: updates *v, records what it
// did in *out.
void ProjectMoving(std::span<const MovingReturn> moving, const ProjectionConfig& config,
                   Eigen::Vector2d* v, SafetyFilterResult* out) {
  out->moving_distance = std::numeric_limits<double>::infinity();
  const MovingReturn* nearest = nullptr;
  for (const MovingReturn& m : moving) {
    if (!m.p.allFinite() || !m.v.allFinite()) continue;
    const double d = m.p.norm();
    if (d >= kMinDistance && d < out->moving_distance) {
      out->moving_distance = d;
      nearest = &m;
    }
  }
  if (nearest == nullptr) return;
  EscapeMoving(moving, *nearest, config, v, out);
  const Eigen::Vector2d n = nearest->p / out->moving_distance;
  const double psi = ProjectionPsi(out->moving_distance, config);
  const double approach = (*v - nearest->v).dot(n);
  if (psi < 0.0 || approach <= 0.0) return;
  *v -= psi * approach * n;
  out->moving_active = true;
}

template <typename Source>
SafetyFilterResult Project(const Eigen::Vector2d& v_cmd, const Source& source,
                           const ProjectionConfig& config) {
  SafetyFilterResult out;
  out.distance = std::numeric_limits<double>::infinity();
  Eigen::Vector2d nearest = Eigen::Vector2d::Zero();
  ForEachPoint(source, [&](const Eigen::Vector2d& p) {
    const double d = p.norm();
    if (d >= kMinDistance && d < out.distance) {
      out.distance = d;
      nearest = p;
    }
  });
  Eigen::Vector2d v = v_cmd.allFinite() ? v_cmd : Eigen::Vector2d::Zero();
  if (std::isfinite(out.distance)) {
    out.toward_nearest = nearest / out.distance;
    out.psi = ProjectionPsi(out.distance, config);
    const double approach = v.dot(out.toward_nearest);
    if (out.psi >= 0.0 && approach > 0.0) {
      v -= out.psi * approach * out.toward_nearest;
      out.active = true;
    }
  }
  out.v_safe = ClipSpeed(v, config.v_max);
  out.clipped = out.v_safe != v;
  return out;
}

template <typename Source>
Eigen::Vector2d Repel(const Source& source, const ProjectionConfig& config) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  ForEachPoint(source, [&](const Eigen::Vector2d& p) {
    const double d = p.norm();
    if (d < kMinDistance || d > config.repulsion_range) return;
    sum -= p / (d * d * d);  // −n/d² with n = p/d
    ++count;
  });
  if (count == 0) return Eigen::Vector2d::Zero();
  return ClipSpeed(config.repulsion_gain * sum / count, config.v_max);
}

using detail::Require;

}  // namespace

Violations Validate(const ProjectionConfig& c) {
  Violations errors;
  Require(std::isfinite(c.r_unity) && c.r_unity > 0.0, "r_unity", "> 0", c.r_unity, &errors);
  Require(std::isfinite(c.r_zero) && c.r_zero > c.r_unity, "r_zero", "> r_unity", c.r_zero,
          &errors);
  Require(std::isfinite(c.v_max) && c.v_max > 0.0, "v_max", "> 0", c.v_max, &errors);
  Require(std::isfinite(c.repulsion_range) && c.repulsion_range > 0.0, "repulsion_range", "> 0",
          c.repulsion_range, &errors);
  Require(std::isfinite(c.repulsion_gain) && c.repulsion_gain >= 0.0, "repulsion_gain", ">= 0",
          c.repulsion_gain, &errors);
  Require(std::isfinite(c.escape_horizon) && c.escape_horizon >= 0.0, "escape_horizon", ">= 0",
          c.escape_horizon, &errors);
  Require(std::isfinite(c.escape_agent_width) && c.escape_agent_width >= 0.0, "escape_agent_width",
          ">= 0", c.escape_agent_width, &errors);
  return errors;
}

double ProjectionPsi(double distance, const ProjectionConfig& config) {
  const double ratio = config.r_unity / config.r_zero;
  return (config.r_unity / distance - ratio) / (1.0 - ratio);
}

Eigen::Vector2d ClipSpeed(const Eigen::Vector2d& v, double v_max) {
  const double largest = v.cwiseAbs().maxCoeff();
  if (largest <= v_max) return v;
  return v * (v_max / largest);
}

SafetyFilterResult ApplyProjectionOperator(const Eigen::Vector2d& v_cmd_R,
                                           std::span<const Eigen::Vector2d> points_R,
                                           const ProjectionConfig& config) {
  return Project(v_cmd_R, points_R, config);
}

SafetyFilterResult ApplyProjectionOperator(const Eigen::Vector2d& v_cmd_R, const ScanView& scan,
                                           const ProjectionConfig& config) {
  return Project(v_cmd_R, scan, config);
}

SafetyFilterResult ApplyProjectionOperator(const Eigen::Vector2d& v_cmd_R,
                                           std::span<const Eigen::Vector2d> points_R,
                                           std::span<const MovingReturn> moving_R,
                                           const ProjectionConfig& config) {
  // Moving step first, so that the static step — and its guarantee of no approach toward a
  // return inside r_u — has the last word: backing away from an agent must not hit a wall.
  SafetyFilterResult moving_step;
  Eigen::Vector2d v = v_cmd_R.allFinite() ? v_cmd_R : Eigen::Vector2d::Zero();
  if (config.moving_returns) ProjectMoving(moving_R, config, &v, &moving_step);
  SafetyFilterResult out = Project(v, points_R, config);
  out.moving_active = moving_step.moving_active;
  out.moving_distance = moving_step.moving_distance;
  out.escape_active = moving_step.escape_active;
  return out;
}

Eigen::Vector2d RepulsionCommand(std::span<const Eigen::Vector2d> points_R,
                                 const ProjectionConfig& config) {
  return Repel(points_R, config);
}

Eigen::Vector2d RepulsionCommand(const ScanView& scan, const ProjectionConfig& config) {
  return Repel(scan, config);
}

}  // namespace dgap
