// SPDX-License-Identifier: MIT
#include "dgap/baselines/dwa_planner.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "../require_field.hpp"

namespace dgap::baselines {

namespace {

/// costmap_2d's highest inflated cost (one below "inscribed").
constexpr double kMaxInflatedCost = 252.0;
/// Slack on the speed limit so the corner sample (max_vel_x, max_vel_y) passes [m/s].
constexpr double kSpeedSlack = 1e-9;
/// Wavefront value of a cell no seed reaches.
constexpr int kUnreached = std::numeric_limits<int>::max();

/// Distance from p to the segment a→b [m].
double SegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                       const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

/// Closest approach of any obstacle to the rollout segment origin→end [m] (+inf without any).
double Clearance(std::span<const Eigen::Vector2d> obstacles, const Eigen::Vector2d& end) {
  double best = std::numeric_limits<double>::infinity();
  const Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : obstacles) {
    best = std::min(best, SegmentDistance(origin, end, p));
  }
  return best;
}

/// Chords along which an arc rollout's clearance is measured: the sagitta of one is
/// R·(1 − cos(φ/8)) for a turn φ of radius R, 7 mm for a TurtleBot's 1.36 rad over 1.7 s.
constexpr int kArcChords = 4;

/// Pose after time t on the arc from the origin at heading yaw with speed v and yaw rate w.
Eigen::Vector2d ArcPoint(double v, double w, double yaw, double t) {
  const double turn = w * t;
  const double half = 0.5 * turn;
  const double chord = std::abs(half) > 1e-12 ? v * t * std::sin(half) / half : v * t;
  return chord * Eigen::Vector2d(std::cos(yaw + half), std::sin(yaw + half));
}

/// ROS ObstacleCostFunction's footprint scale: 1 up to scaling_speed, then linear to
/// 1 + max_scaling_factor at max_vel_trans [-].
double FootprintScale(const DwaConfig& c, double speed) {
  if (speed <= c.scaling_speed) return 1.0;
  const double ratio = (speed - c.scaling_speed) / (c.max_vel_trans - c.scaling_speed);
  return 1.0 + c.max_scaling_factor * ratio;
}

/// costmap_2d inflation cost at distance d > robot_radius from the nearest obstacle [-].
double InflationCost(const DwaConfig& c, double d) {
  if (d > c.inflation_radius) return 0.0;
  return kMaxInflatedCost * std::exp(-c.cost_scaling_factor * (d - c.robot_radius));
}

using detail::Require;

}  // namespace

Violations Validate(const DwaConfig& c) {
  Violations e;
  auto positive = [&](const char* key, double v) { Require(v > 0.0, key, "> 0", v, &e); };
  auto non_negative = [&](const char* key, double v) { Require(v >= 0.0, key, ">= 0", v, &e); };
  auto finite = [&](const char* key, double v) { Require(std::isfinite(v), key, "finite", v, &e); };
  finite("max_vel_x", c.max_vel_x);
  finite("max_vel_y", c.max_vel_y);
  Require(c.min_vel_x <= c.max_vel_x, "min_vel_x", "<= max_vel_x", c.min_vel_x, &e);
  Require(c.min_vel_y <= c.max_vel_y, "min_vel_y", "<= max_vel_y", c.min_vel_y, &e);
  positive("max_vel_trans", c.max_vel_trans);
  non_negative("min_vel_trans", c.min_vel_trans);
  Require(c.min_vel_trans < c.max_vel_trans, "min_vel_trans", "< max_vel_trans", c.min_vel_trans,
          &e);
  positive("acc_lim_x", c.acc_lim_x);
  positive("acc_lim_y", c.acc_lim_y);
  positive("controller_frequency", c.controller_frequency);
  positive("sim_time", c.sim_time);
  positive("sim_granularity", c.sim_granularity);
  Require(c.vx_samples >= 1, "vx_samples", ">= 1", c.vx_samples, &e);
  Require(c.vy_samples >= 1, "vy_samples", ">= 1", c.vy_samples, &e);
  non_negative("max_vel_theta", c.max_vel_theta);
  non_negative("min_vel_theta", c.min_vel_theta);
  positive("acc_lim_theta", c.acc_lim_theta);
  Require(c.vth_samples >= 1, "vth_samples", ">= 1", c.vth_samples, &e);
  non_negative("path_distance_bias", c.path_distance_bias);
  non_negative("goal_distance_bias", c.goal_distance_bias);
  non_negative("occdist_scale", c.occdist_scale);
  non_negative("oscillation_reset_dist", c.oscillation_reset_dist);
  non_negative("scaling_speed", c.scaling_speed);
  Require(c.scaling_speed < c.max_vel_trans, "scaling_speed", "< max_vel_trans", c.scaling_speed,
          &e);
  non_negative("max_scaling_factor", c.max_scaling_factor);
  positive("robot_radius", c.robot_radius);
  Require(c.inflation_radius >= c.robot_radius, "inflation_radius", ">= robot_radius",
          c.inflation_radius, &e);
  non_negative("cost_scaling_factor", c.cost_scaling_factor);
  non_negative("xy_goal_tolerance", c.xy_goal_tolerance);
  positive("local_costmap_resolution", c.local_costmap_resolution);
  if (!(c.local_costmap_size >= 2.0 * c.local_costmap_resolution)) {
    Require(false, "local_costmap_size", ">= 2 cells", c.local_costmap_size, &e);
  } else {
    Require(LocalGridCells(c) <= 2000, "local_costmap_size", "<= 2000 cells per side",
            c.local_costmap_size, &e);
  }
  return e;
}

int LocalGridCells(const DwaConfig& c) {
  return static_cast<int>(std::ceil(c.local_costmap_size / c.local_costmap_resolution - 1e-9));
}

const char* ToString(DwaStatus status) {
  switch (status) {
    case DwaStatus::kOk:
      return "ok";
    case DwaStatus::kGoalReached:
      return "goal_reached";
    case DwaStatus::kNoValidTrajectory:
      return "no_valid_trajectory";
  }
  return "unknown";
}

DwaPlanner::DwaPlanner(const DwaConfig& config) : config_(config) {
  ThrowIfInvalid("DWA", Validate(config_));
  // Up to max(2, n) lattice values plus an inserted zero per axis.
  vx_.reserve(static_cast<std::size_t>(std::max(2, config_.vx_samples) + 1));
  vy_.reserve(static_cast<std::size_t>(std::max(2, config_.vy_samples) + 1));
  vth_.reserve(static_cast<std::size_t>(std::max(2, config_.vth_samples) + 1));
  cells_ = LocalGridCells(config_);
  const auto grid = static_cast<std::size_t>(cells_) * static_cast<std::size_t>(cells_);
  blocked_.resize(grid);
  path_cells_.resize(grid);
  goal_cells_.resize(grid);
  queue_.reserve(grid);
  const double reach = (config_.max_vel_trans + kSpeedSlack) * config_.sim_time;
  result_.trajectory_F.reserve(
      static_cast<std::size_t>(std::ceil(reach / config_.sim_granularity)) + 2);
}

void DwaPlanner::Reset() {
  latch_x_ = AxisLatch{};
  latch_y_ = AxisLatch{};
}

const DwaResult& DwaPlanner::Plan(const DwaInputs& in) {
  result_.status = DwaStatus::kNoValidTrajectory;
  result_.v_cmd.setZero();
  result_.yaw_rate_cmd = 0.0;
  result_.cost = result_.path_distance = result_.goal_distance = result_.obstacle_cost = 0.0;
  result_.samples = 0;
  result_.rejected = DwaRejections{};
  result_.trajectory_F.clear();
  if (in.goal_F.norm() <= config_.xy_goal_tolerance) {
    result_.status = DwaStatus::kGoalReached;
    return result_;
  }
  const Eigen::Vector2d local_goal = in.path_F.empty() ? in.goal_F : in.path_F.back();
  BlockObstacles(in.obstacles_F);
  std::fill(goal_cells_.begin(), goal_cells_.end(), kUnreached);
  goal_cells_[static_cast<std::size_t>(ClampedCellOf(local_goal))] = 0;
  Propagate(&goal_cells_);
  SeedPath(in.path_F, &path_cells_);
  has_path_field_ = std::find(path_cells_.begin(), path_cells_.end(), 0) != path_cells_.end();
  if (has_path_field_) Propagate(&path_cells_);
  if (config_.max_vel_theta > 0.0) {
    if (PlanArcs(in)) result_.status = DwaStatus::kOk;
    return result_;
  }
  SampleAxis(in.v_F.x(), config_.min_vel_x, config_.max_vel_x, config_.acc_lim_x,
             config_.vx_samples, &vx_);
  SampleAxis(in.v_F.y(), config_.min_vel_y, config_.max_vel_y, config_.acc_lim_y,
             config_.vy_samples, &vy_);

  Score best{std::numeric_limits<double>::infinity(), 0.0, 0.0, 0.0};
  Eigen::Vector2d v_best = Eigen::Vector2d::Zero();
  for (const double vx : vx_) {
    for (const double vy : vy_) {
      ++result_.samples;
      const Eigen::Vector2d v(vx, vy);
      Score score;
      if (ScoreSample(v, in, &score) && score.total < best.total) {
        best = score;
        v_best = v;
      }
    }
  }
  if (!std::isfinite(best.total)) return result_;
  result_.status = DwaStatus::kOk;
  result_.v_cmd = v_best;
  result_.cost = best.total;
  result_.path_distance = best.path;
  result_.goal_distance = best.goal;
  result_.obstacle_cost = best.obstacle;
  FillTrajectory(v_best);
  UpdateLatches(v_best, in.p_odom);
  return result_;
}

void DwaPlanner::SampleAxis(double v, double lo_limit, double hi_limit, double acc, int n,
                            std::vector<double>* out) const {
  const double reach = acc / config_.controller_frequency;
  double lo = std::max(lo_limit, v - reach);
  double hi = std::min(hi_limit, v + reach);
  if (lo > hi) lo = hi = std::clamp(v, lo_limit, hi_limit);  // outside the limits: nearest one
  out->clear();
  if (hi - lo <= 0.0) {
    out->push_back(lo);
    return;
  }
  const int count = std::max(2, n);
  const double step = (hi - lo) / static_cast<double>(count - 1);
  for (int i = 0; i < count; ++i) {
    const double value = i + 1 == count ? hi : lo + step * static_cast<double>(i);
    // Stopping on this axis stays an option when the window spans zero (ROS does the same).
    if (!out->empty() && out->back() < 0.0 && value > 0.0) out->push_back(0.0);
    out->push_back(value);
  }
  assert(out->size() <= out->capacity());
}

bool DwaPlanner::ScoreSample(const Eigen::Vector2d& v, const DwaInputs& in, Score* score) {
  const double speed = v.norm();
  if (speed > config_.max_vel_trans + kSpeedSlack || speed < config_.min_vel_trans) {
    ++result_.rejected.speed;
    return false;
  }
  if (Forbidden(v.x(), latch_x_) || Forbidden(v.y(), latch_y_)) {
    ++result_.rejected.oscillation;
    return false;
  }
  const Eigen::Vector2d end = v * config_.sim_time;
  const int cell = ReachableCell(end);
  return cell >= 0 && ScoreAt(cell, Clearance(in.obstacles_F, end), speed, score);
}

bool DwaPlanner::PlanArcs(const DwaInputs& in) {
  const Eigen::Vector2d h(std::cos(in.yaw_F), std::sin(in.yaw_F));
  SampleAxis(in.v_F.dot(h), config_.min_vel_x, config_.max_vel_x, config_.acc_lim_x,
             config_.vx_samples, &vx_);
  SampleAxis(in.yaw_rate, -config_.max_vel_theta, config_.max_vel_theta, config_.acc_lim_theta,
             config_.vth_samples, &vth_);
  Score best{std::numeric_limits<double>::infinity(), 0.0, 0.0, 0.0};
  double v_best = 0.0;
  double w_best = 0.0;
  for (const double v : vx_) {
    for (const double w : vth_) {
      ++result_.samples;
      Score score;
      if (ScoreArc(v, w, in, &score) && score.total < best.total) {
        best = score;
        v_best = v;
        w_best = w;
      }
    }
  }
  if (!std::isfinite(best.total)) return false;
  result_.v_cmd = v_best * h;
  result_.yaw_rate_cmd = w_best;
  result_.cost = best.total;
  result_.path_distance = best.path;
  result_.goal_distance = best.goal;
  result_.obstacle_cost = best.obstacle;
  FillArc(v_best, w_best, in.yaw_F);
  UpdateLatches(Eigen::Vector2d(v_best, w_best), in.p_odom);
  return true;
}

bool DwaPlanner::ScoreArc(double v, double w, const DwaInputs& in, Score* score) {
  const double speed = std::abs(v);
  const bool turning = std::abs(w) >= config_.min_vel_theta && config_.min_vel_theta > 0.0;
  if (speed > config_.max_vel_trans + kSpeedSlack || (speed < config_.min_vel_trans && !turning)) {
    ++result_.rejected.speed;
    return false;
  }
  if (Forbidden(v, latch_x_) || Forbidden(w, latch_y_)) {
    ++result_.rejected.oscillation;
    return false;
  }
  const int cell = ReachableCell(ArcPoint(v, w, in.yaw_F, config_.sim_time));
  if (cell < 0) return false;
  double clearance = std::numeric_limits<double>::infinity();
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  for (int k = 1; k <= kArcChords; ++k) {
    const Eigen::Vector2d b = ArcPoint(v, w, in.yaw_F, config_.sim_time * k / kArcChords);
    for (const Eigen::Vector2d& p : in.obstacles_F) {
      clearance = std::min(clearance, SegmentDistance(a, b, p));
    }
    a = b;
  }
  return ScoreAt(cell, clearance, speed, score);
}

int DwaPlanner::ReachableCell(const Eigen::Vector2d& end) {
  const int cell = CellOf(end);
  const auto c = static_cast<std::size_t>(cell);
  if (cell < 0 || blocked_[c] != 0 || goal_cells_[c] == kUnreached ||
      (has_path_field_ && path_cells_[c] == kUnreached)) {
    ++result_.rejected.unreachable;
    return -1;
  }
  return cell;
}

bool DwaPlanner::ScoreAt(int cell, double clearance, double speed, Score* score) {
  const auto c = static_cast<std::size_t>(cell);
  if (clearance <= config_.robot_radius * FootprintScale(config_, speed)) {
    ++result_.rejected.collision;
    return false;
  }
  score->obstacle = InflationCost(config_, clearance);
  const double resolution = config_.local_costmap_resolution;
  score->path = has_path_field_ ? resolution * path_cells_[c] : 0.0;
  score->goal = resolution * goal_cells_[c];
  score->total = config_.path_distance_bias * score->path +
                 config_.goal_distance_bias * score->goal + config_.occdist_scale * score->obstacle;
  return true;
}

DwaPlanner::Direction DwaPlanner::SignOf(double v) {
  if (v > 0.0) return Direction::kPositive;
  if (v < 0.0) return Direction::kNegative;
  return Direction::kNone;
}

bool DwaPlanner::Latch(double v, AxisLatch* latch) {
  const Direction d = SignOf(v);
  if (d == Direction::kNone) return false;
  const bool reversed = latch->last != Direction::kNone && latch->last != d;
  if (reversed) latch->only = d;
  latch->last = d;
  return reversed;
}

bool DwaPlanner::Forbidden(double v, const AxisLatch& latch) {
  return (latch.only == Direction::kPositive && v < 0.0) ||
         (latch.only == Direction::kNegative && v > 0.0);
}

void DwaPlanner::UpdateLatches(const Eigen::Vector2d& v, const Eigen::Vector2d& p_odom) {
  const bool x_set = Latch(v.x(), &latch_x_);
  const bool y_set = Latch(v.y(), &latch_y_);
  if (x_set || y_set) latch_position_ = p_odom;
  const bool latched = latch_x_.only != Direction::kNone || latch_y_.only != Direction::kNone;
  if (latched && (p_odom - latch_position_).norm() > config_.oscillation_reset_dist) Reset();
}

void DwaPlanner::FillTrajectory(const Eigen::Vector2d& v) {
  auto& poses = result_.trajectory_F;
  const double length = v.norm() * config_.sim_time;
  const auto wanted = static_cast<std::size_t>(std::ceil(length / config_.sim_granularity));
  const std::size_t steps = std::clamp<std::size_t>(wanted, 1, poses.capacity() - 1);
  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = config_.sim_time * static_cast<double>(k) / static_cast<double>(steps);
    poses.push_back(v * t);
  }
}

void DwaPlanner::FillArc(double v, double w, double yaw) {
  auto& poses = result_.trajectory_F;
  const double length = std::abs(v) * config_.sim_time;
  const auto wanted = static_cast<std::size_t>(std::ceil(length / config_.sim_granularity));
  const std::size_t steps = std::clamp<std::size_t>(wanted, 1, poses.capacity() - 1);
  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = config_.sim_time * static_cast<double>(k) / static_cast<double>(steps);
    poses.push_back(ArcPoint(v, w, yaw, t));
  }
}

int DwaPlanner::CellOf(const Eigen::Vector2d& p_F) const {
  const double half = 0.5 * config_.local_costmap_resolution * cells_;
  const double i = std::floor((p_F.x() + half) / config_.local_costmap_resolution);
  const double j = std::floor((p_F.y() + half) / config_.local_costmap_resolution);
  if (!(i >= 0.0 && j >= 0.0 && i < cells_ && j < cells_)) return -1;
  return static_cast<int>(j) * cells_ + static_cast<int>(i);
}

int DwaPlanner::ClampedCellOf(const Eigen::Vector2d& p_F) const {
  const double half = 0.5 * config_.local_costmap_resolution * cells_ - 1e-6;
  return CellOf(p_F.cwiseMax(-half).cwiseMin(half));
}

void DwaPlanner::BlockObstacles(std::span<const Eigen::Vector2d> obstacles_F) {
  std::fill(blocked_.begin(), blocked_.end(), static_cast<unsigned char>(0));
  const double res = config_.local_costmap_resolution;
  const double half = 0.5 * res * cells_;
  const double r = config_.robot_radius;
  auto index = [&](double x) { return static_cast<int>(std::floor((x + half) / res)); };
  for (const Eigen::Vector2d& p : obstacles_F) {
    const int i0 = std::max(0, index(p.x() - r)), i1 = std::min(cells_ - 1, index(p.x() + r));
    const int j0 = std::max(0, index(p.y() - r)), j1 = std::min(cells_ - 1, index(p.y() + r));
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const Eigen::Vector2d centre(-half + (i + 0.5) * res, -half + (j + 0.5) * res);
        if ((centre - p).squaredNorm() <= r * r) {
          blocked_[static_cast<std::size_t>(j * cells_ + i)] = 1;
        }
      }
    }
  }
}

void DwaPlanner::SeedPath(std::span<const Eigen::Vector2d> path_F, std::vector<int>* field) const {
  std::fill(field->begin(), field->end(), kUnreached);
  auto seed = [&](const Eigen::Vector2d& p) {
    const int cell = CellOf(p);
    if (cell >= 0 && blocked_[static_cast<std::size_t>(cell)] == 0) {
      (*field)[static_cast<std::size_t>(cell)] = 0;
    }
  };
  if (path_F.size() == 1) seed(path_F.front());
  const double step = 0.5 * config_.local_costmap_resolution;
  for (std::size_t k = 0; k + 1 < path_F.size(); ++k) {
    const Eigen::Vector2d d = path_F[k + 1] - path_F[k];
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / step)));
    for (int s = 0; s <= n; ++s) seed(path_F[k] + d * (static_cast<double>(s) / n));
  }
}

void DwaPlanner::Propagate(std::vector<int>* field) {
  std::vector<int>& f = *field;
  queue_.clear();
  for (int c = 0; c < cells_ * cells_; ++c) {
    if (f[static_cast<std::size_t>(c)] == 0) queue_.push_back(c);
  }
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const int c = queue_[head];
    const int i = c % cells_, j = c / cells_;
    const int next = f[static_cast<std::size_t>(c)] + 1;
    auto visit = [&](int n) {
      const auto k = static_cast<std::size_t>(n);
      if (blocked_[k] != 0 || f[k] != kUnreached) return;
      f[k] = next;
      queue_.push_back(n);
    };
    if (i > 0) visit(c - 1);
    if (i + 1 < cells_) visit(c + 1);
    if (j > 0) visit(c - cells_);
    if (j + 1 < cells_) visit(c + cells_);
  }
}

}  // namespace dgap::baselines
