// SPDX-License-Identifier: MIT
#include "dgap/baselines/teb_planner.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "../require_field.hpp"
#include "dgap/baselines/local_geometry.hpp"
#include "teb_problem.hpp"

namespace dgap::baselines {
namespace {

template <typename T>
void Require(bool ok, const char* name, const char* rule, T value,
             std::vector<std::string>* errors) {
  detail::RequireField("teb", ok, name, rule, value, errors);
}

constexpr auto Positive = detail::PositiveFinite;
constexpr auto NonNegative = detail::NonNegativeFinite;

Eigen::Vector2d ClipBox(const Eigen::Vector2d& v, double limit) {
  return v.cwiseMax(-limit).cwiseMin(limit);
}

const TebConfig& Validated(const TebConfig& config) {
  const std::vector<std::string> errors = Validate(config);
  if (!errors.empty()) {
    std::string message = "invalid TEB config:";
    for (const std::string& e : errors) message += "\n  " + e;
    throw std::invalid_argument(message);
  }
  return config;
}

/// Poses searched for the one nearest the new start when pruning (teb_local_planner's
/// updateAndPruneTEB looks at a bounded prefix too).
constexpr int kPruneLookahead = 10;
/// Below this distance to the local goal the robot is there: no band, zero command [m].
constexpr double kArrived = 1e-3;
/// Resize passes per outer iteration (each pass splits or merges each interval at most once).
constexpr int kResizePasses = 3;

}  // namespace

std::vector<std::string> Validate(const TebConfig& c) {
  std::vector<std::string> e;
  Require(Positive(c.dt_ref), "dt_ref", "> 0", c.dt_ref, &e);
  Require(NonNegative(c.dt_hysteresis) && c.dt_hysteresis < c.dt_ref, "dt_hysteresis",
          "in [0, dt_ref)", c.dt_hysteresis, &e);
  Require(c.min_samples >= 3, "min_samples", ">= 3", c.min_samples, &e);
  Require(c.max_samples >= c.min_samples && c.max_samples <= 500, "max_samples",
          "in [min_samples, 500]", c.max_samples, &e);
  Require(Positive(c.max_global_plan_lookahead_dist), "max_global_plan_lookahead_dist", "> 0",
          c.max_global_plan_lookahead_dist, &e);
  Require(Positive(c.force_reinit_new_goal_dist), "force_reinit_new_goal_dist", "> 0",
          c.force_reinit_new_goal_dist, &e);
  Require(Positive(c.max_vel_x), "max_vel_x", "> 0", c.max_vel_x, &e);
  Require(Positive(c.acc_lim_x), "acc_lim_x", "> 0", c.acc_lim_x, &e);
  Require(NonNegative(c.robot_radius), "robot_radius", ">= 0", c.robot_radius, &e);
  Require(NonNegative(c.min_obstacle_dist), "min_obstacle_dist", ">= 0", c.min_obstacle_dist, &e);
  Require(NonNegative(c.penalty_epsilon) && c.penalty_epsilon < c.acc_lim_x, "penalty_epsilon",
          "in [0, acc_lim_x)", c.penalty_epsilon, &e);
  Require(c.obstacles_per_pose >= 0 && c.obstacles_per_pose <= 32, "obstacles_per_pose",
          "in [0, 32]", c.obstacles_per_pose, &e);
  Require(NonNegative(c.obstacle_spacing), "obstacle_spacing", ">= 0", c.obstacle_spacing, &e);
  Require(NonNegative(c.obstacle_cutoff_dist), "obstacle_cutoff_dist", ">= 0",
          c.obstacle_cutoff_dist, &e);
  Require(Positive(c.weight_optimaltime), "weight_optimaltime", "> 0", c.weight_optimaltime, &e);
  Require(NonNegative(c.weight_acc_lim_x), "weight_acc_lim_x", ">= 0", c.weight_acc_lim_x, &e);
  Require(NonNegative(c.weight_obstacle), "weight_obstacle", ">= 0", c.weight_obstacle, &e);
  Require(c.no_outer_iterations >= 1, "no_outer_iterations", ">= 1", c.no_outer_iterations, &e);
  Require(c.no_inner_iterations >= 0, "no_inner_iterations", ">= 0", c.no_inner_iterations, &e);
  Require(Positive(c.tol), "tol", "> 0", c.tol, &e);
  Require(Positive(c.max_cpu_time), "max_cpu_time", "> 0", c.max_cpu_time, &e);
  return e;
}

Eigen::Vector2d TebResult::VelocityAt(double elapsed, double max_vel) const {
  double t = 0.0;
  for (std::size_t i = 0; i < time_diffs.size(); ++i) {
    t += time_diffs[i];
    if (elapsed < t && time_diffs[i] > 0.0) {
      return ClipBox((poses[i + 1] - poses[i]) / time_diffs[i], max_vel);
    }
  }
  return Eigen::Vector2d::Zero();
}

TebPlanner::TebPlanner(const TebConfig& config)
    : config_(Validated(config)),
      problem_(std::make_unique<TebProblem>(config_)),
      backend_(std::make_unique<TebIpopt>(config_, problem_.get())) {
  const auto n = static_cast<std::size_t>(config_.max_samples);
  result_.poses.reserve(n);
  result_.time_diffs.reserve(n);
}

TebPlanner::~TebPlanner() = default;

void TebPlanner::Reset() noexcept {
  have_band_ = false;
  path_segment_ = 0;
}

bool TebPlanner::SetIpoptOption(std::string_view name, std::string_view value) {
  return backend_->SetOption(name, value);
}

bool TebPlanner::InputsAreValid(const TebInputs& in) const {
  if (!in.p.allFinite() || !in.v.allFinite() || in.path.empty()) return false;
  return std::all_of(in.path.begin(), in.path.end(),
                     [](const Eigen::Vector2d& q) { return q.allFinite(); });
}

const TebResult& TebPlanner::Plan(const TebInputs& in) noexcept {
  result_.iterations = 0;
  result_.reinitialised = false;
  result_.objective = 0.0;
  if (!InputsAreValid(in)) {
    have_band_ = false;
    FillFallback(in, SolveStatus::kInvalidInput);
    return result_;
  }
  TebProblem& pr = *problem_;
  const double s_robot = ProjectOntoPath(in.path, in.p, &path_segment_);
  const double length = PathLength(in.path);
  const double s_goal = std::min(s_robot + config_.max_global_plan_lookahead_dist, length);
  const Eigen::Vector2d goal = PointAtArcLength(in.path, s_goal);
  pr.final_goal = s_goal >= length - 1e-9;
  pr.v_start = ClipBox(in.v, config_.max_vel_x);

  if ((goal - in.p).norm() < kArrived) {
    result_.status = SolveStatus::kSolved;
    result_.poses.assign({in.p, goal});
    result_.time_diffs.assign({config_.dt_ref});
    have_band_ = false;
    return result_;
  }
  if (!have_band_ || (goal - goal_).norm() > config_.force_reinit_new_goal_dist) {
    InitBand(in, s_robot, s_goal);
    result_.reinitialised = true;
  } else {
    UpdateBand(in, goal);
  }
  goal_ = goal;

  SolveStatus status = SolveStatus::kSolved;
  for (int outer = 0; outer < config_.no_outer_iterations; ++outer) {
    ResizeBand();
    pr.Associate(in.obstacles);
    const TebSolveOutcome outcome = backend_->Solve();
    result_.iterations += outcome.iterations;
    result_.objective = outcome.objective;
    // Like g2o's fixed iteration count in the original, a used-up inner budget still
    // leaves a usable band: Ipopt's iterates keep the linear velocity rows satisfied.
    if (outcome.status != SolveStatus::kSolved) status = outcome.status;
    if (!TebBandUsable(status)) break;
  }
  if (!TebBandUsable(status)) {
    have_band_ = false;  // rebuild from the global path next time
    FillFallback(in, status);
    return result_;
  }
  have_band_ = true;
  result_.status = status;
  result_.poses.assign(pr.poses.begin(), pr.poses.end());
  result_.time_diffs.assign(pr.time_diffs.begin(), pr.time_diffs.end());
  return result_;
}

void TebPlanner::InitBand(const TebInputs& in, double s_robot, double s_goal) {
  TebProblem& pr = *problem_;
  // Straight pieces robot → path vertices ahead → local goal, then subdivided so that each
  // piece takes about dt_ref at full speed (at most max_samples poses).
  const double step_ref = config_.max_vel_x * config_.dt_ref;
  const Eigen::Vector2d goal = PointAtArcLength(in.path, s_goal);
  pr.poses.clear();
  pr.time_diffs.clear();
  pr.poses.push_back(in.p);
  // Corner points strictly between the robot's projection and the goal.
  double s = 0.0;
  int corners = 0;
  for (std::size_t i = 0; i + 1 < in.path.size(); ++i) {
    s += (in.path[i + 1] - in.path[i]).norm();
    if (s > s_robot + 1e-6 && s < s_goal - 1e-6) ++corners;
  }
  const double total = (goal - in.p).norm() + (s_goal - s_robot);  // a generous estimate
  const double step = std::max(step_ref, total / std::max(1, config_.max_samples - 2 - corners));
  auto append_to = [&](const Eigen::Vector2d& target) {
    const Eigen::Vector2d from = pr.poses.back();
    const double d = (target - from).norm();
    const int pieces = std::max(1, static_cast<int>(std::ceil(d / step)));
    for (int k = 1; k <= pieces; ++k) {
      if (static_cast<int>(pr.poses.size()) >= config_.max_samples - 1 && k < pieces) continue;
      pr.poses.push_back(from + (static_cast<double>(k) / pieces) * (target - from));
    }
  };
  s = 0.0;
  for (std::size_t i = 0; i + 1 < in.path.size(); ++i) {
    s += (in.path[i + 1] - in.path[i]).norm();
    if (s > s_robot + 1e-6 && s < s_goal - 1e-6) append_to(in.path[i + 1]);
  }
  append_to(goal);
  while (static_cast<int>(pr.poses.size()) < config_.min_samples) {
    pr.poses.insert(pr.poses.end() - 1, 0.5 * (pr.poses[pr.poses.size() - 2] + pr.poses.back()));
  }
  for (std::size_t i = 0; i + 1 < pr.poses.size(); ++i) {
    const double d = (pr.poses[i + 1] - pr.poses[i]).cwiseAbs().maxCoeff();
    pr.time_diffs.push_back(std::max(d / config_.max_vel_x, TebProblem::kMinTimeDiff * 2.0));
  }
}

void TebPlanner::UpdateBand(const TebInputs& in, const Eigen::Vector2d& goal) {
  TebProblem& pr = *problem_;
  // Drop the poses the robot has passed: those before the pose nearest to it.
  int nearest = 0;
  double best = (pr.poses[0] - in.p).norm();
  const int look = std::min(kPruneLookahead, static_cast<int>(pr.poses.size()) - 2);
  for (int i = 1; i <= look; ++i) {
    const double d = (pr.poses[i] - in.p).norm();
    if (d < best) {
      best = d;
      nearest = i;
    }
  }
  const int removable = static_cast<int>(pr.poses.size()) - config_.min_samples;
  nearest = std::min(nearest, std::max(removable, 0));
  if (nearest > 0) {
    pr.poses.erase(pr.poses.begin(), pr.poses.begin() + nearest);
    pr.time_diffs.erase(pr.time_diffs.begin(), pr.time_diffs.begin() + nearest);
  }
  pr.poses.front() = in.p;
  pr.poses.back() = goal;
  // The new first and last pieces may violate the speed limit: stretch their intervals.
  for (const int i : {0, pr.segments() - 1}) {
    const double d = (pr.poses[i + 1] - pr.poses[i]).cwiseAbs().maxCoeff();
    pr.time_diffs[i] = std::max(pr.time_diffs[i], d / config_.max_vel_x);
  }
}

void TebPlanner::ResizeBand() {
  TebProblem& pr = *problem_;
  const double upper = config_.dt_ref + config_.dt_hysteresis;
  const double lower = config_.dt_ref - config_.dt_hysteresis;
  for (int pass = 0; pass < kResizePasses; ++pass) {
    bool modified = false;
    for (int i = 0; i < pr.segments(); ++i) {
      const int poses = static_cast<int>(pr.poses.size());
      if (pr.time_diffs[i] > upper && poses < config_.max_samples) {
        const double half = 0.5 * pr.time_diffs[i];
        pr.poses.insert(pr.poses.begin() + i + 1, 0.5 * (pr.poses[i] + pr.poses[i + 1]));
        pr.time_diffs[i] = half;
        pr.time_diffs.insert(pr.time_diffs.begin() + i + 1, half);
        ++i;  // the second half is not split again in this pass
        modified = true;
      } else if (pr.time_diffs[i] < lower && poses > config_.min_samples) {
        if (i + 1 < pr.segments()) {  // merge with the next interval: drop pose i + 1
          pr.time_diffs[i] += pr.time_diffs[i + 1];
          pr.time_diffs.erase(pr.time_diffs.begin() + i + 1);
          pr.poses.erase(pr.poses.begin() + i + 1);
        } else if (i > 0) {  // the last interval: drop pose i, keep the goal
          pr.time_diffs[i - 1] += pr.time_diffs[i];
          pr.time_diffs.erase(pr.time_diffs.begin() + i);
          pr.poses.erase(pr.poses.begin() + i);
        }
        modified = true;
      }
    }
    if (!modified) break;
  }
}

void TebPlanner::FillFallback(const TebInputs& in, SolveStatus status) {
  result_.status = status;
  const Eigen::Vector2d p0 = in.p.allFinite() ? in.p : Eigen::Vector2d::Zero();
  const Eigen::Vector2d v0 =
      in.v.allFinite() ? ClipBox(in.v, config_.max_vel_x) : Eigen::Vector2d::Zero();
  // Brake along the current velocity at acc_lim_x in steps of dt_ref.
  const double speed = v0.norm();
  result_.poses.clear();
  result_.time_diffs.clear();
  result_.poses.push_back(p0);
  const int steps =
      std::max(1, static_cast<int>(std::ceil(speed / (config_.acc_lim_x * config_.dt_ref))));
  for (int k = 1; k <= steps && k < config_.max_samples; ++k) {
    const double braked = std::max(0.0, speed - config_.acc_lim_x * config_.dt_ref * k);
    const Eigen::Vector2d v =
        speed > 0.0 ? Eigen::Vector2d(v0 * (braked / speed)) : Eigen::Vector2d::Zero();
    result_.poses.push_back(result_.poses.back() + config_.dt_ref * v);
    result_.time_diffs.push_back(config_.dt_ref);
  }
}

}  // namespace dgap::baselines
