// SPDX-License-Identifier: MIT
#include "dgap/trajectory_scorer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dgap {

TrajectoryScorer::TrajectoryScorer(const PlannerConfig& config) : config_(config) {
  const auto beams = static_cast<std::size_t>(config.scan.max_beams);
  static_x_.reserve(beams);
  static_y_.reserve(beams);
  moving_.reserve(beams);
  keys_.reserve(static_cast<std::size_t>(2 * config.detection.max_gaps));
  owner_.resize(beams);
}

void TrajectoryScorer::SetScan(const ScanData& scan, std::span<const Gap> raw_gaps) {
  static_x_.clear();
  static_y_.clear();
  moving_.clear();
  keys_.clear();
  const int n = scan.size();
  // The beam on the gap's side of an end: the left end's free region lies clockwise of it.
  auto near_side = [&](const GapPoint& e, int toward_gap) {
    const int j = scan.Neighbour(e.index, toward_gap);
    return j < 0 || scan.Free(j) || scan.Range(j) > e.range;
  };
  for (const Gap& g : raw_gaps) {
    PushBounded(&keys_, Keyed{g.left.index, g.left.p_R, g.left.v_R, near_side(g.left, -1)});
    PushBounded(&keys_, Keyed{g.right.index, g.right.p_R, g.right.v_R, near_side(g.right, 1)});
  }
  // Insertion sort: few keys, and std::sort may allocate nothing but this is obviously so.
  for (std::size_t i = 1; i < keys_.size(); ++i) {
    for (std::size_t j = i; j > 0 && keys_[j - 1].index > keys_[j].index; --j) {
      std::swap(keys_[j - 1], keys_[j]);
    }
  }
  std::fill(owner_.begin(), owner_.begin() + n, -1);
  const double max_width = config_.scoring.agent_width_factor * InflatedRadius(config_);
  const double min_speed = config_.scoring.agent_min_speed;
  auto moving = [&](const Keyed& k) { return k.v.norm() >= min_speed; };
  const int m = static_cast<int>(keys_.size());
  for (int a = 0; a < m; ++a) {
    const Keyed& ka = keys_[static_cast<std::size_t>(a)];
    if (moving(ka)) owner_[static_cast<std::size_t>(ka.index)] = a;
    if (!scan.full_circle && a + 1 == m) break;
    const int b = (a + 1) % m;
    const Keyed& kb = keys_[static_cast<std::size_t>(b)];
    const bool agent =
        moving(ka) && moving(kb) && ka.v.dot(kb.v) > 0.0 && (ka.p - kb.p).norm() < max_width;
    // Two keys on one beam (adjacent gaps sharing an end) enclose no beam; walking from one to
    // the other would instead go once around the whole scan and make every wall move.
    if (!agent || m < 2 || ka.index == kb.index) continue;
    for (int i = (ka.index + 1) % n; i != kb.index; i = (i + 1) % n) {
      if (scan.Free(i)) continue;
      const Eigen::Vector2d p = scan.Point(i);
      owner_[static_cast<std::size_t>(i)] = (p - ka.p).norm() <= (p - kb.p).norm() ? a : b;
    }
  }
  for (int a = 0; a < m; ++a)
    ExtendAgent(scan, a, max_width, moving(keys_[static_cast<std::size_t>(a)]));
  for (int i = 0; i < n; ++i) {
    if (scan.Free(i)) continue;
    const int o = owner_[static_cast<std::size_t>(i)];
    if (o < 0) {
      const Eigen::Vector2d p = scan.Point(i);
      static_x_.push_back(p.x());
      static_y_.push_back(p.y());
    } else {
      moving_.push_back(MovingReturn{scan.Point(i), keys_[static_cast<std::size_t>(o)].v});
    }
  }
}

void TrajectoryScorer::ExtendAgent(const ScanData& scan, int key, double max_width, bool moving) {
  const Keyed& k = keys_[static_cast<std::size_t>(key)];
  if (!moving || !k.near) return;
  const int n = scan.size();
  const double r_infl = InflatedRadius(config_);
  // Beams walked from the key in each direction while the surface continues; a surface that
  // still continues beyond max_width is larger than an agent (a wall whose edge jitters):
  // nothing is moved then.
  int reach[2] = {0, 0};
  for (int side = 0; side < 2; ++side) {
    const int dir = side == 0 ? -1 : 1;
    Eigen::Vector2d prev = scan.Point(k.index);
    for (int step = 1; step < n; ++step) {
      const int i = scan.Neighbour(k.index, dir * step);
      if (i < 0 || scan.Free(i) || owner_[static_cast<std::size_t>(i)] >= 0) break;
      const Eigen::Vector2d p = scan.Point(i);
      if ((p - prev).norm() > r_infl) break;
      if ((p - k.p).norm() > max_width) return;
      reach[side] = step;
      prev = p;
    }
  }
  for (int side = 0; side < 2; ++side) {
    for (int step = 1; step <= reach[side]; ++step) {
      owner_[static_cast<std::size_t>(scan.Neighbour(k.index, side == 0 ? -step : step))] = key;
    }
  }
}

double TrajectoryScorer::Clearance(const Eigen::Vector2d& p_R, double t) const {
  // Minima over the static returns in two-wide lanes (the minimum does not depend on the order,
  // and no distance is NaN).
  constexpr double kInf = std::numeric_limits<double>::infinity();
  using Lanes = Eigen::Array2d;
  const double px = p_R.x(), py = p_R.y();
  const std::size_t n = static_x_.size();
  const double* xs = static_x_.data();
  const double* ys = static_y_.data();
  Lanes m0 = Lanes::Constant(kInf), m1 = Lanes::Constant(kInf);
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const Lanes dx0 = Eigen::Map<const Lanes>(xs + i) - px;
    const Lanes dy0 = Eigen::Map<const Lanes>(ys + i) - py;
    const Lanes dx1 = Eigen::Map<const Lanes>(xs + i + 2) - px;
    const Lanes dy1 = Eigen::Map<const Lanes>(ys + i + 2) - py;
    m0 = m0.min(dx0 * dx0 + dy0 * dy0);
    m1 = m1.min(dx1 * dx1 + dy1 * dy1);
  }
  double d2 = m0.min(m1).minCoeff();
  for (; i < n; ++i) {
    const double dx = xs[i] - px;
    const double dy = ys[i] - py;
    d2 = std::min(d2, dx * dx + dy * dy);
  }
  for (const MovingReturn& mv : moving_) {
    d2 = std::min(d2, (mv.p + mv.v * t - p_R).squaredNorm());
  }
  return std::sqrt(d2);
}

TrajectoryScore TrajectoryScorer::Score(std::span<const TrajectoryPose> poses,
                                        const Eigen::Vector2d& waypoint_R, int skip) const {
  TrajectoryScore s;
  s.min_clearance = std::numeric_limits<double>::infinity();
  if (poses.empty()) {
    s.cost = std::numeric_limits<double>::infinity();
    return s;
  }
  const double r_infl = InflatedRadius(config_);
  const auto& sc = config_.scoring;
  double sum = 0.0;
  int scored = 0;
  for (std::size_t i = static_cast<std::size_t>(std::max(0, skip)); i < poses.size(); ++i) {
    ++scored;
    const double d = Clearance(poses[i].p, poses[i].time);
    s.min_clearance = std::min(s.min_clearance, d);
    if (d < r_infl) {
      s.collision = true;
      s.cost = std::numeric_limits<double>::infinity();
      return s;
    }
    if (d <= sc.max_pose_to_scan_dist) sum += sc.Q * std::exp(-sc.pen_exp_weight * (d - r_infl));
    // Between poses (0.5 m apart at full speed) only collisions are checked, densely.
    // The segment leaving an unscored pose (the robot itself) is checked only beyond r_infl,
    // so a robot already touching something can still move away.
    if (i == 0) continue;
    const TrajectoryPose& a = poses[i - 1];
    const double length = (poses[i].p - a.p).norm();
    const double exempt = static_cast<int>(i) == skip ? r_infl : 0.0;
    const int checks = static_cast<int>(std::ceil(length / sc.collision_check_spacing));
    for (int k = 1; k < checks; ++k) {
      const double f = static_cast<double>(k) / checks;
      if (f * length < exempt) continue;
      const double dk =
          Clearance(a.p + f * (poses[i].p - a.p), a.time + f * (poses[i].time - a.time));
      s.min_clearance = std::min(s.min_clearance, dk);
      if (dk < r_infl) {
        s.collision = true;
        s.cost = std::numeric_limits<double>::infinity();
        return s;
      }
    }
  }
  s.cost = sc.Q_f * (poses.back().p - waypoint_R).norm() + (scored > 0 ? sum / scored : 0.0);
  return s;
}

}  // namespace dgap
