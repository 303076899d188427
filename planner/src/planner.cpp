// SPDX-License-Identifier: MIT
#include "dgap/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dgap/angles.hpp"
#include "dgap/gap_detector.hpp"
#include "dgap/trajectory_generator.hpp"

namespace dgap {

std::string_view ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kFollowingGap:
      return "following_gap";
    case PlanStatus::kGoToGoal:
      return "go_to_goal";
    case PlanStatus::kFollowingPath:
      return "following_path";
    case PlanStatus::kStandStill:
      return "stand_still";
    case PlanStatus::kNoTrajectory:
      return "no_trajectory";
    case PlanStatus::kNoScan:
      return "no_scan";
    case PlanStatus::kNoGlobalPath:
      return "no_global_path";
  }
  return "unknown";
}
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

bool Finite(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

bool FiniteEgo(const EgoState& e) {
  return Finite(e.v_R) && Finite(e.a_R) && Finite(e.p_OR) && std::isfinite(e.yaw_rate) &&
         std::isfinite(e.yaw_OR);
}

// Closest point of segment ab to the origin.
Eigen::Vector2d ClosestOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  if (l2 <= 0.0) return a;
  return a + std::clamp(-a.dot(ab) / l2, 0.0, 1.0) * ab;
}

}  // namespace

Planner::Planner(const PlannerConfig& config)
    : config_((ValidateOrThrow(config), config)),
      raw_estimator_(config),
      simplified_estimator_(config),
      scorer_(config),
      selector_(config) {
  const auto beams = static_cast<std::size_t>(config.scan.max_beams);
  const auto gaps = static_cast<std::size_t>(config.detection.max_gaps);
  const auto stride = static_cast<std::size_t>(HorizonSteps(config) + 1);
  ranges_.reserve(beams);
  directions_.reserve(beams);
  raw_gaps_.reserve(gaps);
  simplified_gaps_.reserve(gaps);
  gap_plans_.resize(gaps);
  predicted_.resize(gaps * stride);
  feasible_ids_.reserve(gaps);
  // Per gap a pursuit and a go-to-goal, plus the stand-still and the stall recovery's path.
  candidates_.resize(2 * gaps + 2);
  for (Candidate& c : candidates_)
    c.poses_R.reserve(static_cast<std::size_t>(MaxTrajectoryPoses(config)));
  result_.trajectory_R.reserve(static_cast<std::size_t>(MaxTrajectoryPoses(config)));
  result_.trajectory_O.reserve(static_cast<std::size_t>(MaxTrajectoryPoses(config)));
}

void Planner::UpdateDirections() {
  const int n = scan_.size();
  const bool same = static_cast<int>(directions_.size()) == n &&
                    directions_angle_min_ == scan_.angle_min &&
                    directions_increment_ == scan_.angle_increment;
  if (!same) {
    directions_.clear();
    scan_.directions = {};
    for (int i = 0; i < n; ++i) directions_.push_back(scan_.Direction(i));
    directions_angle_min_ = scan_.angle_min;
    directions_increment_ = scan_.angle_increment;
  }
  scan_.directions = directions_;
}

void Planner::Reset() {
  has_scan_ = false;
  raw_gaps_.clear();
  simplified_gaps_.clear();
  raw_estimator_.Reset();
  simplified_estimator_.Reset();
  selector_.Clear();
  num_candidates_ = 0;
  still_since_ = -1.0;
  stall_recovery_ = false;
}

std::span<const MovingReturn> Planner::moving_returns_R() const {
  if (!has_scan_) return {};
  return scorer_.moving();
}

ScanStatus Planner::UpdateScan(const ScanView& view, const EgoState& ego, double time) {
  const Clock::time_point t0 = Clock::now();
  timings_ = StageTimings{};
  ScanStatus status = ScanStatus::kOk;
  if (!FiniteEgo(ego) || !std::isfinite(time)) {
    status = ScanStatus::kInvalidEgo;
  } else if (view.ranges.empty()) {
    status = ScanStatus::kEmpty;
  } else if (!(std::isfinite(view.angle_increment) && view.angle_increment > 0.0 &&
               std::isfinite(view.angle_min) && std::isfinite(view.range_max) &&
               view.range_max > 0.0 && std::isfinite(view.range_min))) {
    status = ScanStatus::kInvalidGeometry;
  } else if (view.ranges.size() > ranges_.capacity()) {
    status = ScanStatus::kTooManyBeams;
  }
  if (status != ScanStatus::kOk) {
    has_scan_ = false;
    raw_gaps_.clear();
    simplified_gaps_.clear();
    raw_estimator_.Reset();
    simplified_estimator_.Reset();
    return status;
  }
  // Clean: no return → range_max; readings below range_min are kept as obstacles at range_min.
  ranges_.clear();
  repaired_ = 0;
  const double r_lo = std::clamp(view.range_min, 0.0, view.range_max);
  for (const double r : view.ranges) {
    double c = r;
    if (!std::isfinite(r) || r < 0.0 || r > view.range_max) {
      c = view.range_max;
    } else if (r < r_lo) {
      c = r_lo;
    }
    repaired_ += c != r;
    ranges_.push_back(c);
  }
  const int n = static_cast<int>(ranges_.size());
  scan_.angle_min = view.angle_min;
  scan_.angle_increment = view.angle_increment;
  scan_.range_max = view.range_max;
  scan_.full_circle =
      std::abs(view.angle_increment * n - kTwoPi) < config_.scan.full_circle_tolerance;
  scan_.ranges = ranges_;
  UpdateDirections();
  const Clock::time_point t1 = Clock::now();

  truncated_ = !DetectGaps(config_, scan_, &raw_gaps_);
  const Clock::time_point t2 = Clock::now();
  truncated_ |= !SimplifyGaps(config_, scan_, raw_gaps_, &simplified_gaps_);
  const Clock::time_point t3 = Clock::now();
  raw_estimator_.Update(raw_gaps_, ego, time);
  simplified_estimator_.Update(simplified_gaps_, ego, time);
  if (config_.gap_model == GapModel::kStatic) {
    // Potential gap: the association still gives each end an identity across scans (the
    // selector needs it), but no motion, so propagation, feasibility and the propagated scan
    // all see a static world.
    for (std::vector<Gap>* gaps : {&raw_gaps_, &simplified_gaps_}) {
      for (Gap& g : *gaps) {
        g.left.v_R.setZero();
        g.right.v_R.setZero();
      }
    }
  }
  // Split the returns into static and moving ones now, not at planning: the controller's
  // safety filter reads the moving ones at the scan rate.
  scorer_.SetScan(scan_, raw_gaps_);
  const Clock::time_point t4 = Clock::now();

  has_scan_ = true;
  scan_time_ = time;
  ego_ = ego;
  timings_.clean = Seconds(t0, t1);
  timings_.detect = Seconds(t1, t2);
  timings_.simplify = Seconds(t2, t3);
  timings_.estimate = Seconds(t3, t4);
  return repaired_ > 0 ? ScanStatus::kRepaired : ScanStatus::kOk;
}

bool Planner::Visible(const Eigen::Vector2d& p_R, Sight sight) const {
  const double d = p_R.norm();
  if (d < 2.0 * config_.robot.robot_radius) return true;
  const double margin = config_.trajectory.waypoint_visibility_factor * config_.robot.robot_radius;
  const double bearing = std::atan2(p_R.y(), p_R.x());
  if (!(scan_.RangeAt(bearing) - margin > d)) return false;
  const double w = config_.trajectory.sight_line_factor * config_.robot.robot_radius;
  if (sight == Sight::kRay || !(w > 0.0)) return true;
  // Static returns within w of the sight line, between the robot and the point (pedestrians
  // crossing it would make the waypoint flicker). Beyond the robot's radius (nearer is
  // contact) such a return lies within asin(w / radius) of the bearing.
  const Eigen::Vector2d u = p_R / d;
  const double window = std::asin(std::min(1.0, w / config_.robot.robot_radius));
  const int beams = static_cast<int>(std::ceil(window / scan_.angle_increment));
  const int center = scan_.IndexOf(bearing);
  for (int k = -beams; k <= beams; ++k) {
    const int i = scan_.Neighbour(center, k);
    if (i < 0 || scan_.Free(i) || scorer_.MovingBeam(i)) continue;
    const Eigen::Vector2d q = scan_.Point(i);
    const double s = q.dot(u);
    if (s > 0.0 && s < d && std::abs(u.x() * q.y() - u.y() * q.x()) < w) return false;
  }
  return true;
}

template <class Visit>
void Planner::MarchVisiblePath(std::span<const Eigen::Vector2d> path_O, const Transform2& X_RO,
                               Sight sight, Visit&& visit) const {
  // Closest point of the polyline, then march forward while the path stays visible; `visit`
  // gets every visible point and its arc length from the closest point.
  std::size_t seg = 0;
  Eigen::Vector2d closest = X_RO * path_O[0];
  for (std::size_t i = 0; i + 1 < path_O.size(); ++i) {
    const Eigen::Vector2d c = ClosestOnSegment(X_RO * path_O[i], X_RO * path_O[i + 1]);
    if (c.norm() < closest.norm()) {
      closest = c;
      seg = i;
    }
  }
  visit(closest, 0.0);
  if (!Visible(closest, sight)) return;
  const double step = config_.trajectory.waypoint_step;
  Eigen::Vector2d at = closest;
  double s = 0.0;
  for (std::size_t i = seg; i + 1 < path_O.size(); ++i) {
    const Eigen::Vector2d end = X_RO * path_O[i + 1];
    while ((end - at).norm() > step) {
      at += step * (end - at).normalized();
      s += step;
      if (!Visible(at, sight)) return;
      visit(at, s);
    }
    s += (end - at).norm();
    at = end;
    if (!Visible(at, sight)) return;
    visit(at, s);
  }
}

Eigen::Vector2d Planner::LocalWaypoint(std::span<const Eigen::Vector2d> path_O,
                                       const Transform2& X_RO) const {
  Eigen::Vector2d best = Eigen::Vector2d::Zero();
  MarchVisiblePath(path_O, X_RO, Sight::kSightLine,
                   [&](const Eigen::Vector2d& p, double) { best = p; });
  return best;
}

void Planner::GeneratePathFollowing(std::span<const Eigen::Vector2d> path_O, const Transform2& X_RO,
                                    std::vector<TrajectoryPose>* out) const {
  out->clear();
  PushBounded(out, TrajectoryPose{0.0, Eigen::Vector2d::Zero(), 0.0});
  const double v = config_.trajectory.stall_speed;
  const double dt = config_.propagation.integrate_stept;
  const double s_max = v * config_.propagation.integrate_maxt;
  Eigen::Vector2d last = Eigen::Vector2d::Zero();
  double s_last = 0.0;
  bool done = false;
  auto push = [&](const Eigen::Vector2d& p, double s) {
    const Eigen::Vector2d d = p - out->back().p;
    const double yaw = d.squaredNorm() > 0.0 ? std::atan2(d.y(), d.x()) : out->back().yaw;
    if (!PushBounded(out, TrajectoryPose{s / v, p, yaw})) done = true;
  };
  MarchVisiblePath(path_O, X_RO, Sight::kRay, [&](const Eigen::Vector2d& p, double s) {
    if (done || s > s_max) return;
    // A pose on every dt of arc length; the closest point itself is where the robot stands.
    if (s > 0.0 && std::floor(s / (v * dt)) > std::floor(s_last / (v * dt))) push(p, s);
    last = p;
    s_last = s;
  });
  if (!done && s_last > 0.0 && out->back().p != last) push(last, s_last);
}

SpeedLimit Planner::RobotSpeedLimit() const {
  // A unicycle's look-ahead point is limited on the norm (its speed along the heading).
  if (config_.robot.max_vel_theta > 0.0) {
    return SpeedLimit{SpeedLimitShape::kNorm, config_.robot.max_vel_x, 0.0};
  }
  // The robot's limit is per axis of the odometry frame (W), whose x axis lies at −yaw in R.
  return SpeedLimit{SpeedLimitShape::kBox, config_.robot.max_vel_x, -ego_.yaw_OR};
}

Candidate& Planner::NextCandidate(CandidateKind kind, int gap) {
  Candidate& c = candidates_[static_cast<std::size_t>(num_candidates_++)];
  c.kind = kind;
  c.gap = gap;
  c.score = TrajectoryScore{};
  c.reject = RejectReason::kNone;
  c.poses_R.clear();
  return c;
}

void Planner::PlanGaps(const Eigen::Vector2d& goal_R, bool goal_visible) {
  const Eigen::Vector2d waypoint = result_.local_waypoint_R;
  const std::size_t stride = static_cast<std::size_t>(HorizonSteps(config_) + 1);
  const std::size_t n = simplified_gaps_.size();
  Clock::time_point t = Clock::now();
  auto lap = [&t](double* acc) {
    const Clock::time_point now = Clock::now();
    *acc += Seconds(t, now);
    t = now;
  };
  for (std::size_t i = 0; i < n; ++i) {
    gap_plans_[i] = GapPlan{};
    gap_plans_[i].life =
        PropagateGap(config_, simplified_gaps_[i],
                     std::span<PredictedGap>(predicted_.data() + i * stride, stride));
  }
  lap(&timings_.propagate);
  for (std::size_t i = 0; i < n; ++i) {
    Gap g = simplified_gaps_[i];
    gap_plans_[i].converted = ConvertRadialGap(config_, scan_, &g);
    gap_plans_[i].manipulated = ManipulateGap(config_, g, waypoint);
  }
  lap(&timings_.manipulate);
  feasible_ids_.clear();
  const SpeedLimit limit = RobotSpeedLimit();
  for (std::size_t i = 0; i < n; ++i) {
    GapPlan& gp = gap_plans_[i];
    gp.feasibility = CheckFeasibility(config_, gp.manipulated, gp.life, &scan_, limit);
    if (gp.feasibility.reject == RejectReason::kNone) {
      feasible_ids_.push_back(
          GapId{simplified_gaps_[i].left.model_id, simplified_gaps_[i].right.model_id});
    }
  }
  lap(&timings_.feasibility);
  const double goal_bearing = std::atan2(goal_R.y(), goal_R.x());
  for (std::size_t i = 0; i < n; ++i) {
    const GapPlan& gp = gap_plans_[i];
    if (gp.feasibility.reject != RejectReason::kNone) continue;
    Candidate& c = NextCandidate(CandidateKind::kGap, static_cast<int>(i));
    GeneratePursuit(config_, gp.manipulated, gp.feasibility, gp.life.lifespan, &c.poses_R);
    const ManipulatedGap& m = gp.manipulated;
    const double b_r = std::atan2(m.p_right.y(), m.p_right.x());
    if (goal_visible && CcwAngle(b_r, goal_bearing) <= GapSpan(m.p_left, m.p_right)) {
      GenerateGoToGoal(config_, goal_R, limit.Along(goal_bearing),
                       &NextCandidate(CandidateKind::kGoToGoal, static_cast<int>(i)).poses_R);
    }
  }
  GenerateStandStill(config_, &NextCandidate(CandidateKind::kStandStill, -1).poses_R);
  lap(&timings_.generate);
  for (int k = 0; k < num_candidates_; ++k) {
    Candidate& c = candidates_[static_cast<std::size_t>(k)];
    c.score = scorer_.Score(c.poses_R, waypoint, 1);
    if (c.score.collision) c.reject = RejectReason::kCollision;
  }
  lap(&timings_.score);
}

const PlanResult& Planner::Plan(const PlanInputs& inputs) {
  timings_.propagate = timings_.manipulate = timings_.feasibility = 0.0;
  timings_.generate = timings_.score = timings_.select = 0.0;
  num_candidates_ = 0;
  result_.trajectory_R.clear();
  result_.trajectory_O.clear();
  result_.debug = PlanDebug{};
  result_.scan_time = scan_time_;
  result_.local_waypoint_R.setZero();
  result_.robot_in_contact = false;
  if (!has_scan_) {
    Emit(PlanStatus::kNoScan);
    return result_;
  }
  for (const double r : ranges_) {
    if (r < config_.robot.robot_radius) result_.robot_in_contact = true;
  }
  if (inputs.global_path_O.empty()) {
    selector_.Clear();
    Emit(PlanStatus::kNoGlobalPath);
    return result_;
  }
  const Transform2 X_OR = Transform2::FromPose(ego_.p_OR, ego_.yaw_OR);
  const Transform2 X_RO = X_OR.Inverse();
  result_.local_waypoint_R = LocalWaypoint(inputs.global_path_O, X_RO);
  const Eigen::Vector2d goal_R = X_RO * inputs.global_path_O.back();
  PlanGaps(goal_R, Visible(goal_R));
  if (still_since_ >= 0.0 && scan_time_ - still_since_ >= config_.trajectory.stall_time) {
    stall_recovery_ = true;
  }
  if (stall_recovery_) {
    Candidate& c = NextCandidate(CandidateKind::kGlobalPath, -1);
    GeneratePathFollowing(inputs.global_path_O, X_RO, &c.poses_R);
    c.score = scorer_.Score(c.poses_R, result_.local_waypoint_R, 1);
    if (c.score.collision) c.reject = RejectReason::kCollision;
  }

  const Clock::time_point t0 = Clock::now();
  const int best = PickCandidate();
  result_.debug.selected_candidate = best;
  const SwitchReason why =
      selector_.Decide(X_RO, scan_time_, feasible_ids_, scorer_, result_.local_waypoint_R);
  result_.debug.selection = why;
  if (why != SwitchReason::kKept) {
    if (best < 0) {
      selector_.Clear();
    } else {
      const Candidate& c = candidates_[static_cast<std::size_t>(best)];
      GapId id;
      if (c.gap >= 0) {
        const Gap& g = simplified_gaps_[static_cast<std::size_t>(c.gap)];
        id = GapId{g.left.model_id, g.right.model_id};
      }
      selector_.Adopt(c.kind, id, c.poses_R, X_OR, scan_time_);
    }
  }
  for (const TrajectoryPose& p : selector_.poses_O()) {
    result_.trajectory_O.push_back(p);
    result_.trajectory_R.push_back(
        TrajectoryPose{p.time, X_RO * p.p, WrapAngle(p.yaw - ego_.yaw_OR)});
  }
  timings_.select = Seconds(t0, Clock::now());
  if (!selector_.empty()) UpdateStall(selector_.kind());
  if (selector_.empty()) {
    Emit(PlanStatus::kNoTrajectory);
  } else if (selector_.kind() == CandidateKind::kStandStill) {
    Emit(PlanStatus::kStandStill);
  } else if (selector_.kind() == CandidateKind::kGlobalPath) {
    Emit(PlanStatus::kFollowingPath);
  } else {
    Emit(selector_.kind() == CandidateKind::kGoToGoal ? PlanStatus::kGoToGoal
                                                      : PlanStatus::kFollowingGap);
  }
  return result_;
}

void Planner::UpdateStall(CandidateKind selected) {
  switch (selected) {
    case CandidateKind::kStandStill:
      if (still_since_ < 0.0) still_since_ = scan_time_;
      return;
    case CandidateKind::kGlobalPath:
      return;  // recovering: stays armed until a gap or go-to-goal trajectory wins
    case CandidateKind::kGap:
    case CandidateKind::kGoToGoal:
      still_since_ = -1.0;
      stall_recovery_ = false;
      return;
  }
}

int Planner::PickCandidate() const {
  int best = -1;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int k = 0; k < num_candidates_; ++k) {
    const Candidate& c = candidates_[static_cast<std::size_t>(k)];
    if (c.reject == RejectReason::kNone && c.score.cost < best_cost) {
      best_cost = c.score.cost;
      best = k;
    }
  }
  return best;
}

void Planner::Emit(PlanStatus status) {
  result_.status = status;
  PlanDebug& d = result_.debug;
  d.raw_gaps = raw_gaps_;
  d.simplified_gaps = simplified_gaps_;
  const std::size_t n = has_scan_ ? simplified_gaps_.size() : 0;
  const std::size_t stride = static_cast<std::size_t>(HorizonSteps(config_) + 1);
  d.gaps = std::span<const GapPlan>(gap_plans_.data(), num_candidates_ > 0 ? n : 0);
  d.predicted =
      std::span<const PredictedGap>(predicted_.data(), num_candidates_ > 0 ? n * stride : 0);
  d.predicted_stride = static_cast<int>(stride);
  d.candidates =
      std::span<const Candidate>(candidates_.data(), static_cast<std::size_t>(num_candidates_));
  d.moving_returns = scorer_.moving_returns();
  d.repaired_ranges = repaired_;
  d.gaps_truncated = truncated_;
  d.timings = timings_;
}

}  // namespace dgap
